#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/mesh/local_triangulation.h>

#include <Spectra/SymEigsShiftSolver.h>
#include <Spectra/Util/SimpleRandom.h>

#include <Eigen/SparseCholesky>

#include <Eigen/Geometry> // cross(): declared by Eigen/Core, defined here

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

Laplacian
cotangentLaplacian (const Surface& s)
{
  const int n = s.numVertices ();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve (static_cast<std::size_t> (s.numFaces ()) * 12);
  Laplacian out;
  out.mass = Eigen::VectorXd::Zero (n);
  for (int f = 0; f < s.numFaces (); ++f)
  {
    const int id[3] = {s.faces (f, 0), s.faces (f, 1), s.faces (f, 2)};
    const Eigen::Vector3d p[3] = {s.vertices.row (id[0]), s.vertices.row (id[1]), s.vertices.row (id[2])};
    const double area = 0.5 * (p[1] - p[0]).cross (p[2] - p[0]).norm ();
    for (int c = 0; c < 3; ++c)
    {
      out.mass[id[c]] += area / 3.0;
      // The angle at corner c weighs the opposite edge (c+1, c+2).
      const Eigen::Vector3d u = p[(c + 1) % 3] - p[c], v = p[(c + 2) % 3] - p[c];
      const double w = 0.5 * u.dot (v) / std::max (u.cross (v).norm (), 1e-300);
      const int i = id[(c + 1) % 3], j = id[(c + 2) % 3];
      t.emplace_back (i, j, -w);
      t.emplace_back (j, i, -w);
      t.emplace_back (i, i, w);
      t.emplace_back (j, j, w);
    }
  }
  const double floor = 1e-8 * std::max (out.mass.mean (), 1e-300);
  out.mass = out.mass.cwiseMax (floor);
  out.stiffness.resize (n, n);
  out.stiffness.setFromTriplets (t.begin (), t.end ());
  return out;
}

Laplacian
pointCloudLaplacian (const Surface& cloud)
{
  Laplacian l = cotangentLaplacian (localTriangulation (cloud));
  l.stiffness /= kLocalTriangulationMultiplicity;
  l.mass /= kLocalTriangulationMultiplicity;
  return l;
}

Laplacian
surfaceLaplacian (const Surface& surface)
{
  return surface.isPointCloud () ? pointCloudLaplacian (surface) : cotangentLaplacian (surface);
}

namespace {

/** Eigenpairs solved for at once; more are found band by band (smallestEigenpairs()). */
constexpr int kBandSize = 64;
/** Eigenpairs a band finds beyond those it keeps, so that its top end is not its least converged. */
constexpr int kBandMargin = 8;

/** y = (A - sigma I)^-1 x for Spectra's shift-and-invert mode, where A = M^-1/2 L M^-1/2 is the
 * standard symmetric form of L phi = lambda M phi (M is diagonal):
 * (A - sigma I)^-1 = M^1/2 (L - sigma M)^-1 M^1/2. A sparse LDL^T factorisation does (Spectra's
 * own operator factorises it with a general sparse LU, several times slower): without pivoting,
 * which a shift below the spectrum never needs and a shift inside it (a later band) needs only
 * where a pivot vanishes, which the solve reports. The standard form spares Lanczos the
 * mass-matrix products of the generalised one (15% of the solve).
 *
 * With \a known (orthonormal standard-form eigenvectors already found), the operator is
 * (I - U U^T) (A - sigma I)^-1: the known eigenpairs become eigenvalue 0 of it and are never
 * found again, so a later band finds only new ones. */
class ShiftInvertStandardForm
{
public:
  using Scalar = double;

  ShiftInvertStandardForm (const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass,
                           const Eigen::MatrixXd& known)
    : stiffness_ (stiffness), mass_ (mass), known_ (known), root_mass_ (mass.cwiseSqrt ()), scaled_ (mass.size ())
  {}

  Eigen::Index rows () const { return stiffness_.rows (); }
  Eigen::Index cols () const { return stiffness_.cols (); }

  void
  set_shift (double sigma)
  {
    // Through a sparse diagonal: the stiffness need not store every diagonal entry.
    Eigen::SparseMatrix<double> shift (rows (), cols ());
    shift.reserve (Eigen::VectorXi::Constant (rows (), 1));
    for (Eigen::Index i = 0; i < rows (); ++i)
      shift.insert (i, i) = sigma * mass_[i];
    solver_.compute (stiffness_ - shift);
    if (solver_.info () != Eigen::Success)
      throw std::runtime_error ("smallestEigenpairs: the shifted Laplacian could not be factorised");
  }

  /** Eigenvalues of L phi = lambda M phi below the shift: by Sylvester's law of inertia, the
   * negative pivots of the LDL^T factorisation of L - sigma M. */
  Eigen::Index
  eigenvaluesBelowShift () const
  {
    return (solver_.vectorD ().array () < 0.0).count ();
  }

  /** \a v with its components along the known eigenvectors removed. */
  void
  deflate (Eigen::Ref<Eigen::VectorXd> v) const
  {
    if (known_.cols () > 0)
      v.noalias () -= known_ * (known_.transpose () * v);
  }

  void
  perform_op (const double* x_in, double* y_out) const
  {
    // (A - sigma I)^-1 keeps each eigenvector's span, so it commutes with the deflation: one
    // projection, on the way out, gives the deflated operator (two cost 10% more of the band).
    scaled_ = root_mass_.cwiseProduct (Eigen::Map<const Eigen::VectorXd> (x_in, rows ()));
    Eigen::Map<Eigen::VectorXd> y (y_out, rows ());
    y = solver_.solve (scaled_);
    y.array () *= root_mass_.array ();
    deflate (y);
  }

private:
  const Eigen::SparseMatrix<double>& stiffness_;
  const Eigen::VectorXd& mass_;
  const Eigen::MatrixXd& known_;
  Eigen::VectorXd root_mass_;
  mutable Eigen::VectorXd scaled_; // Spectra calls perform_op from one thread
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

/** Eigenpairs in the standard form (orthonormal vectors), ascending. */
struct StandardEigenpairs
{
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};

/** The \a count eigenpairs nearest \a sigma that are not among \a known, by shift-invert Lanczos
 * on 2 count + 1 vectors (Spectra), and how many eigenvalues of the whole problem lie below sigma. */
StandardEigenpairs
nearestEigenpairs (const Laplacian& laplacian, const Eigen::MatrixXd& known, int count, double sigma,
                   Eigen::Index* below_shift = nullptr)
{
  const auto n = laplacian.stiffness.rows ();
  ShiftInvertStandardForm op (laplacian.stiffness, laplacian.mass, known);
  Spectra::SymEigsShiftSolver<ShiftInvertStandardForm> eigs (op, count, std::min<Eigen::Index> (n, 2 * count + 1), sigma);
  if (known.cols () > 0)
  {
    // Start outside the known span, so that the Lanczos basis never holds a known direction.
    // Spectra's own seeded generator, as its init() uses: the same start in every process.
    Spectra::SimpleRandom<double> random (0);
    Eigen::VectorXd start = random.random_vec (n);
    op.deflate (start);
    eigs.init (start.data ());
  }
  else
    eigs.init ();
  eigs.compute (Spectra::SortRule::LargestMagn, 1000, 1e-8, Spectra::SortRule::SmallestAlge);
  if (eigs.info () != Spectra::CompInfo::Successful)
    throw std::runtime_error ("smallestEigenpairs: Lanczos did not converge for " + std::to_string (count) +
                              " eigenpairs");
  if (below_shift)
    *below_shift = op.eigenvaluesBelowShift ();
  return {eigs.eigenvalues (), eigs.eigenvectors ()};
}

/** \a a followed by the first \a take of \a b. */
StandardEigenpairs
appended (const StandardEigenpairs& a, const StandardEigenpairs& b, Eigen::Index take)
{
  StandardEigenpairs out;
  out.values.resize (a.values.size () + take);
  out.values << a.values, b.values.head (take);
  out.vectors.resize (a.vectors.rows (), a.vectors.cols () + take);
  out.vectors << a.vectors, b.vectors.leftCols (take);
  return out;
}

/** The next \a count eigenpairs above \a found, or false where the band would leave a gap.
 *
 * The shift goes a third of the way up the band, guessed from Weyl's law (the k-th eigenvalue of
 * a surface grows about linearly in k): lambda_m (1 + count / (3 m)). Lanczos finds the eigenpairs
 * nearest the shift, so the band's lower end lies half as far from it as its upper end (halfway
 * up, a band of 68 missed eigenpairs just above the known ones on a FAUST body). The band asks
 * for a few more eigenpairs than it keeps; the ones it finds are the nearest the shift that are
 * not known, an unbroken run of the spectrum, and they start right above the known ones exactly
 * when as many of them lie below the shift as the factorisation's inertia counts beyond the
 * known ones. */
bool
nextBand (const Laplacian& laplacian, StandardEigenpairs& found, int count)
{
  const auto m = found.values.size ();
  const double top = found.values[m - 1];
  const double sigma = top * (1.0 + count / (3.0 * static_cast<double> (m)));
  const int asked = std::min<int> (count + kBandMargin, static_cast<int> (laplacian.stiffness.rows () - m - 1));
  if (asked < count || !(top > 0.0))
    return false;
  Eigen::Index below = 0;
  StandardEigenpairs band;
  try
  {
    band = nearestEigenpairs (laplacian, found.vectors, asked, sigma, &below);
  }
  catch (const std::runtime_error&)
  {
    return false; // a vanishing pivot at this shift, or no convergence: the caller solves at once
  }
  const Eigen::Index band_below = (band.values.array () < sigma).count ();
  if (band_below != below - m)
    return false;
  found = appended (found, band, count);
  return true;
}

} // namespace

Eigenpairs
smallestEigenpairs (const Laplacian& laplacian, int count)
{
  const auto n = laplacian.stiffness.rows ();
  if (count < 1 || count >= n)
    throw std::invalid_argument ("smallestEigenpairs: " + std::to_string (count) + " eigenpairs asked of a " +
                                 std::to_string (n) + "-vertex surface");
  // A small negative shift keeps L - sigma M positive definite despite the zero eigenvalue;
  // eigenvalues scale as 1 / area, so the shift does too.
  const double below_spectrum = -1e-3 / laplacian.mass.sum ();
  const Eigen::MatrixXd none;
  // Lanczos re-orthogonalises against all of its 2 count + 1 vectors at every step, so its cost
  // grows with count squared: 128 eigenpairs of a 5k shape took 0.24 s in one solve and 0.16 s
  // in two bands of 64 (the second deflated against the first).
  StandardEigenpairs found = nearestEigenpairs (laplacian, none, std::min (count, kBandSize), below_spectrum);
  while (found.values.size () < count)
  {
    const int band = std::min<int> (kBandSize, count - static_cast<int> (found.values.size ()));
    // Bands are for a few eigenpairs of a large surface; most of a small one's spectrum is one solve.
    if (n < 4 * count || !nextBand (laplacian, found, band))
    {
      found = nearestEigenpairs (laplacian, none, count, below_spectrum); // the bands missed some: one solve
      break;
    }
  }
  Eigenpairs out;
  out.values = std::move (found.values);
  // The generalised problem's eigenvectors (M-orthonormal) from the standard form's (orthonormal).
  out.vectors = found.vectors.array ().colwise () / laplacian.mass.cwiseSqrt ().array ();
  out.mass = laplacian.mass;
  return out;
}

Eigenpairs
leadingEigenpairs (const Eigenpairs& eig, int count)
{
  const Eigen::Index k = std::min<Eigen::Index> (std::max (count, 0), eig.values.size ());
  Eigenpairs out;
  out.values = eig.values.head (k);
  out.vectors = eig.vectors.leftCols (k);
  out.mass = eig.mass;
  return out;
}

} // namespace sgsoft
} // namespace pcl

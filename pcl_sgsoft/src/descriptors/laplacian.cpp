#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/mesh/local_triangulation.h>

#include <Spectra/SymEigsShiftSolver.h>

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

/** y = (A - sigma I)^-1 x for Spectra's shift-and-invert mode, where A = M^-1/2 L M^-1/2 is the
 * standard symmetric form of L phi = lambda M phi (M is diagonal):
 * (A - sigma I)^-1 = M^1/2 (L - sigma M)^-1 M^1/2. L - sigma M is symmetric positive definite for
 * the negative shifts used here, so a sparse LDL^T factorisation does (Spectra's own operator
 * factorises it with a general sparse LU, several times slower). The standard form spares
 * Lanczos the mass-matrix products of the generalised one (15% of the solve). */
class ShiftInvertStandardForm
{
public:
  using Scalar = double;

  ShiftInvertStandardForm (const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass)
    : stiffness_ (stiffness), mass_ (mass), root_mass_ (mass.cwiseSqrt ()), scaled_ (mass.size ())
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

  void
  perform_op (const double* x_in, double* y_out) const
  {
    scaled_ = root_mass_.cwiseProduct (Eigen::Map<const Eigen::VectorXd> (x_in, rows ()));
    Eigen::Map<Eigen::VectorXd> y (y_out, rows ());
    y = solver_.solve (scaled_);
    y.array () *= root_mass_.array ();
  }

  /** The generalised problem's eigenvectors (M-orthonormal) from the standard form's (orthonormal). */
  Eigen::MatrixXd
  generalisedVectors (const Eigen::MatrixXd& standard) const
  {
    return standard.array ().colwise () / root_mass_.array ();
  }

private:
  const Eigen::SparseMatrix<double>& stiffness_;
  const Eigen::VectorXd& mass_;
  Eigen::VectorXd root_mass_;
  mutable Eigen::VectorXd scaled_; // Spectra calls perform_op from one thread
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

} // namespace

Eigenpairs
smallestEigenpairs (const Laplacian& laplacian, int count)
{
  const auto n = laplacian.stiffness.rows ();
  if (count < 1 || count >= n)
    throw std::invalid_argument ("smallestEigenpairs: " + std::to_string (count) + " eigenpairs asked of a " +
                                 std::to_string (n) + "-vertex surface");
  ShiftInvertStandardForm op (laplacian.stiffness, laplacian.mass);
  // A small negative shift keeps L - sigma M positive definite despite the zero eigenvalue;
  // eigenvalues scale as 1 / area, so the shift does too.
  const double sigma = -1e-3 / laplacian.mass.sum ();
  Spectra::SymEigsShiftSolver<ShiftInvertStandardForm> eigs (op, count, std::min<Eigen::Index> (n, 2 * count + 1), sigma);
  eigs.init ();
  eigs.compute (Spectra::SortRule::LargestMagn, 1000, 1e-8, Spectra::SortRule::SmallestAlge);
  if (eigs.info () != Spectra::CompInfo::Successful)
    throw std::runtime_error ("smallestEigenpairs: Lanczos did not converge for " + std::to_string (count) +
                              " eigenpairs");
  Eigenpairs out;
  out.values = eigs.eigenvalues ();
  out.vectors = op.generalisedVectors (eigs.eigenvectors ());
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

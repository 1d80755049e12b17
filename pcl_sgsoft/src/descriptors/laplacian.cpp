#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/mesh/local_triangulation.h>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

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

/** y = (L - sigma M)^-1 x for Spectra's shift-and-invert mode. L - sigma M is symmetric positive
 * definite for the negative shifts used here, so a sparse LDL^T factorisation does (Spectra's
 * own operator factorises it with a general sparse LU, several times slower). */
class ShiftInvertLDLT
{
public:
  using Scalar = double;

  ShiftInvertLDLT (const Eigen::SparseMatrix<double>& stiffness, const Eigen::SparseMatrix<double>& mass)
    : stiffness_ (stiffness), mass_ (mass)
  {}

  Eigen::Index rows () const { return stiffness_.rows (); }
  Eigen::Index cols () const { return stiffness_.cols (); }

  void
  set_shift (double sigma)
  {
    solver_.compute (stiffness_ - sigma * mass_);
    if (solver_.info () != Eigen::Success)
      throw std::runtime_error ("smallestEigenpairs: the shifted Laplacian could not be factorised");
  }

  void
  perform_op (const double* x_in, double* y_out) const
  {
    Eigen::Map<Eigen::VectorXd> (y_out, rows ()) = solver_.solve (Eigen::Map<const Eigen::VectorXd> (x_in, rows ()));
  }

private:
  const Eigen::SparseMatrix<double>& stiffness_;
  const Eigen::SparseMatrix<double>& mass_;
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
  Eigen::SparseMatrix<double> mass (n, n);
  mass.reserve (Eigen::VectorXi::Constant (n, 1));
  for (Eigen::Index i = 0; i < n; ++i)
    mass.insert (i, i) = laplacian.mass[i];
  using ShiftInvert = ShiftInvertLDLT;
  using MassProduct = Spectra::SparseSymMatProd<double>;
  ShiftInvert op (laplacian.stiffness, mass);
  MassProduct bop (mass);
  // A small negative shift keeps L - sigma M positive definite despite the zero eigenvalue;
  // eigenvalues scale as 1 / area, so the shift does too.
  const double sigma = -1e-3 / laplacian.mass.sum ();
  Spectra::SymGEigsShiftSolver<ShiftInvert, MassProduct, Spectra::GEigsMode::ShiftInvert> eigs (
      op, bop, count, std::min<Eigen::Index> (n, 2 * count + 1), sigma);
  eigs.init ();
  eigs.compute (Spectra::SortRule::LargestMagn, 1000, 1e-8, Spectra::SortRule::SmallestAlge);
  if (eigs.info () != Spectra::CompInfo::Successful)
    throw std::runtime_error ("smallestEigenpairs: Lanczos did not converge for " + std::to_string (count) +
                              " eigenpairs");
  Eigenpairs out;
  out.values = eigs.eigenvalues ();
  out.vectors = eigs.eigenvectors ();
  out.mass = laplacian.mass;
  return out;
}

} // namespace sgsoft
} // namespace pcl

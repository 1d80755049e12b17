#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/registration/deformation_transfer.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {
namespace {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

Eigen::Vector3d
corner (const Surface& s, int f, int c)
{
  return s.vertices.row (s.faces (f, c)).transpose ();
}

/** The triangle's frame of Sumner and Popovic: its two edges and its normal scaled by the
 * inverse square root of its length, so that the frame is not degenerate. */
Eigen::Matrix3d
triangleFrame (const Surface& s, int f)
{
  const Eigen::Vector3d a = corner (s, f, 0), e1 = corner (s, f, 1) - a, e2 = corner (s, f, 2) - a;
  const Eigen::Vector3d n = e1.cross (e2);
  Eigen::Matrix3d frame;
  frame << e1, e2, n / std::sqrt (std::max (n.norm (), 1e-300));
  return frame;
}

/** Per source vertex, the area-weighted mean deformation gradient of its triangles. */
std::vector<Eigen::Matrix3d>
vertexGradients (const Surface& rest, const Surface& posed)
{
  std::vector<Eigen::Matrix3d> sum (static_cast<std::size_t> (rest.numVertices ()), Eigen::Matrix3d::Zero ());
  std::vector<double> weight (sum.size (), 0.0);
  const Eigen::VectorXd areas = faceAreas (rest);
  for (int f = 0; f < rest.numFaces (); ++f)
  {
    const Eigen::Matrix3d frame = triangleFrame (rest, f);
    if (std::abs (frame.determinant ()) < 1e-300)
      continue; // a degenerate rest triangle says nothing about the deformation
    const Eigen::Matrix3d gradient = triangleFrame (posed, f) * frame.inverse ();
    for (int c = 0; c < 3; ++c)
    {
      const auto v = static_cast<std::size_t> (rest.faces (f, c));
      sum[v] += areas[f] * gradient;
      weight[v] += areas[f];
    }
  }
  for (std::size_t v = 0; v < sum.size (); ++v)
    sum[v] = weight[v] > 0 ? Eigen::Matrix3d (sum[v] / weight[v]) : Eigen::Matrix3d::Identity ();
  return sum;
}

void
checkInputs (const Surface& source_rest, const Surface& source_posed, const Surface& target_rest,
             const std::vector<int>& target_to_source)
{
  if (source_rest.isPointCloud () || target_rest.isPointCloud ())
    throw std::invalid_argument ("transferDeformation: both shapes must be triangle meshes");
  if (source_posed.numVertices () != source_rest.numVertices () || source_posed.numFaces () != source_rest.numFaces () ||
      source_posed.faces != source_rest.faces)
    throw std::invalid_argument ("transferDeformation: the posed source must be the rest source's mesh, moved");
  if (static_cast<int> (target_to_source.size ()) != target_rest.numVertices ())
    throw std::invalid_argument ("transferDeformation: the map has " + std::to_string (target_to_source.size ()) +
                                 " entries for a target of " + std::to_string (target_rest.numVertices ()) + " vertices");
  for (int s : target_to_source)
    if (s < 0 || s >= source_rest.numVertices ())
      throw std::invalid_argument ("transferDeformation: the map names source vertex " + std::to_string (s) + " of " +
                                   std::to_string (source_rest.numVertices ()));
}

} // namespace

Vertices
transferDeformation (const Surface& source_rest, const Surface& source_posed, const Surface& target_rest,
                     const std::vector<int>& target_to_source)
{
  checkInputs (source_rest, source_posed, target_rest, target_to_source);
  const std::vector<Eigen::Matrix3d> source_gradients = vertexGradients (source_rest, source_posed);
  const int n = target_rest.numVertices ();
  const Eigen::VectorXd areas = faceAreas (target_rest);

  // Normal equations of sum_f a_f |sum_i grad(phi_i) x_i^T - P_f T_f^T|^2: the cotangent
  // stiffness (sum_f a_f grad(phi_i) . grad(phi_j)) and, per vertex, sum_f a_f grad(phi_i)^T W_f.
  const Laplacian laplacian = cotangentLaplacian (target_rest);
  Vertices rhs = Vertices::Zero (n, 3);
  for (int f = 0; f < target_rest.numFaces (); ++f)
  {
    const Eigen::Vector3d p[3] = {corner (target_rest, f, 0), corner (target_rest, f, 1), corner (target_rest, f, 2)};
    const Eigen::Vector3d cross = (p[1] - p[0]).cross (p[2] - p[0]);
    const double twice_area = cross.norm ();
    if (!(twice_area > 0))
      continue;
    const Eigen::Vector3d normal = cross / twice_area;
    Eigen::Vector3d grad[3];
    for (int c = 0; c < 3; ++c)
      grad[c] = normal.cross (p[(c + 2) % 3] - p[(c + 1) % 3]) / twice_area;
    Eigen::Matrix3d gradient = Eigen::Matrix3d::Zero ();
    for (int c = 0; c < 3; ++c)
      gradient += source_gradients[static_cast<std::size_t> (target_to_source[static_cast<std::size_t> (target_rest.faces (f, c))])];
    gradient /= 3.0;
    const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity () - normal * normal.transpose ();
    const Eigen::Matrix3d wanted = tangent * gradient.transpose (); // rows: directions, columns: coordinates
    for (int a = 0; a < 3; ++a)
      rhs.row (target_rest.faces (f, a)) += areas[f] * grad[a].transpose () * wanted;
  }
  // The system fixes the shape up to a translation: a tiny mass term makes it definite, and the
  // translation is set afterwards.
  const Eigen::VectorXd& mass = laplacian.mass;
  const double ridge = 1e-9 * laplacian.stiffness.diagonal ().sum () / std::max (1e-300, mass.sum ());
  Eigen::SparseMatrix<double> system = laplacian.stiffness;
  for (int i = 0; i < n; ++i)
    system.coeffRef (i, i) += ridge * mass[i];
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver (system);
  if (solver.info () != Eigen::Success)
    throw std::runtime_error ("transferDeformation: the target's system could not be factorised");
  Vertices out = solver.solve (rhs);

  // Translation: the target's centroid moves as the source's does on average.
  const Eigen::VectorXd source_mass = vertexAreas (source_rest);
  const Eigen::RowVector3d source_shift =
      (source_mass.transpose () * (source_posed.vertices - source_rest.vertices)) / std::max (1e-300, source_mass.sum ());
  const Eigen::RowVector3d centroid = (mass.transpose () * target_rest.vertices) / std::max (1e-300, mass.sum ());
  const Eigen::RowVector3d now = (mass.transpose () * out) / std::max (1e-300, mass.sum ());
  out.rowwise () += centroid + source_shift - now;
  return out;
}

} // namespace sgsoft
} // namespace pcl

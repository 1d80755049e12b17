#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/descriptors/orientation_descriptors.h>
#include <pcl_sgsoft/mesh/local_triangulation.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {

using RowMatrix3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

OrientationOptions
defaultOrientationPairs (int hks_scales, int wks_energies)
{
  OrientationOptions o;
  if (hks_scales < 1 || wks_energies < 1)
    return o;
  // Fractions of each family's range: coarse HKS (smooth, extremity-centred) against low and
  // middle WKS energies (bands of the first eigenfunctions), whose gradients point elsewhere.
  auto hks = [&] (double f) { return std::min (hks_scales - 1, static_cast<int> (std::lround (f * (hks_scales - 1)))); };
  auto wks = [&] (double f) {
    return hks_scales + std::min (wks_energies - 1, static_cast<int> (std::lround (f * (wks_energies - 1))));
  };
  o.pairs = {{hks (0.8), wks (0.0)}, {hks (0.8), wks (0.2)}, {hks (0.8), wks (0.4)}, {hks (0.5), wks (0.07)},
             {hks (0.5), wks (0.27)}, {hks (0.5), wks (0.53)}, {hks (0.25), wks (0.13)}, {hks (0.25), wks (0.67)},
             {wks (0.0), wks (0.27)}, {wks (0.13), wks (0.47)}, {hks (1.0), hks (0.4)}, {wks (0.33), wks (0.73)}};
  return o;
}

std::vector<RowMatrix3>
vertexGradients (const Surface& faces_source, const DescriptorMatrix& values, const RowMatrix3& normals)
{
  const int n = faces_source.numVertices ();
  std::vector<RowMatrix3> grad (static_cast<std::size_t> (values.cols ()), RowMatrix3::Zero (n, 3));
  Eigen::VectorXd weight = Eigen::VectorXd::Zero (n);
  for (int f = 0; f < faces_source.numFaces (); ++f)
  {
    const int v[3] = {faces_source.faces (f, 0), faces_source.faces (f, 1), faces_source.faces (f, 2)};
    const Eigen::Vector3d p0 = faces_source.vertices.row (v[0]).transpose ();
    const Eigen::Vector3d p1 = faces_source.vertices.row (v[1]).transpose ();
    const Eigen::Vector3d p2 = faces_source.vertices.row (v[2]).transpose ();
    const Eigen::Vector3d cross = (p1 - p0).cross (p2 - p0);
    const double twice_area = cross.norm ();
    if (!(twice_area > 0))
      continue;
    const Eigen::Vector3d nf = cross / twice_area;
    // grad of the linear interpolant: sum_i f_i (nf x e_i) / (2A), e_i the edge opposite vertex i
    // taken counter-clockwise about nf; the result does not depend on the face's orientation.
    const Eigen::Vector3d e[3] = {nf.cross (p2 - p1) / twice_area, nf.cross (p0 - p2) / twice_area,
                                  nf.cross (p1 - p0) / twice_area};
    const double area = 0.5 * twice_area;
    for (std::size_t c = 0; c < grad.size (); ++c)
    {
      Eigen::Vector3d g = Eigen::Vector3d::Zero ();
      for (int i = 0; i < 3; ++i)
        g += static_cast<double> (values (v[i], static_cast<Eigen::Index> (c))) * e[i];
      for (int i = 0; i < 3; ++i)
        grad[c].row (v[i]) += area * g.transpose ();
    }
    for (int i = 0; i < 3; ++i)
      weight[v[i]] += area;
  }
  for (auto& g : grad)
    for (int i = 0; i < n; ++i)
    {
      if (weight[i] > 0)
        g.row (i) /= weight[i];
      const Eigen::RowVector3d nz = normals.row (i);
      g.row (i) -= g.row (i).dot (nz) * nz; // tangent part
    }
  return grad;
}

DescriptorMatrix
orientationDescriptors (const Surface& surface, const DescriptorMatrix& spectral, const OrientationOptions& options)
{
  const int n = surface.numVertices ();
  if (spectral.rows () != n)
    throw std::invalid_argument ("orientation descriptors: " + std::to_string (spectral.rows ()) +
                                 " rows of spectral channels for " + std::to_string (n) + " vertices");
  DescriptorMatrix out (n, static_cast<Eigen::Index> (options.pairs.size ()));
  if (options.pairs.empty ())
    return out;
  // Only the channels the pairs use.
  std::vector<int> used;
  for (const auto& [a, b] : options.pairs)
    for (int c : {a, b})
    {
      if (c < 0 || c >= spectral.cols ())
        throw std::invalid_argument ("orientation pair names spectral channel " + std::to_string (c) + " of " +
                                     std::to_string (spectral.cols ()));
      if (std::find (used.begin (), used.end (), c) == used.end ())
        used.push_back (c);
    }
  DescriptorMatrix values (n, static_cast<Eigen::Index> (used.size ()));
  for (std::size_t k = 0; k < used.size (); ++k)
    values.col (static_cast<Eigen::Index> (k)) = spectral.col (used[k]);

  const bool cloud = surface.isPointCloud ();
  const RowMatrix3 normals = cloud ? pointCloudNormals (surface) : vertexNormals (surface);
  const auto grad = vertexGradients (cloud ? localTriangulation (surface) : surface, values, normals);

  // Typical gradient size per channel: gradients far below it (extrema, flat spots) have no
  // reliable direction, and the softening sends their products towards 0 instead of noise.
  std::vector<double> soft (used.size ());
  for (std::size_t k = 0; k < used.size (); ++k)
  {
    std::vector<double> len (static_cast<std::size_t> (n));
    for (int i = 0; i < n; ++i)
      len[static_cast<std::size_t> (i)] = grad[k].row (i).norm ();
    std::nth_element (len.begin (), len.begin () + n / 2, len.end ());
    soft[k] = 0.1 * len[static_cast<std::size_t> (n / 2)] + 1e-12;
  }
  auto slot = [&] (int c) { return static_cast<std::size_t> (std::find (used.begin (), used.end (), c) - used.begin ()); };
  for (std::size_t p = 0; p < options.pairs.size (); ++p)
  {
    const std::size_t a = slot (options.pairs[p].first), b = slot (options.pairs[p].second);
    for (int i = 0; i < n; ++i)
    {
      const Eigen::Vector3d ga = grad[a].row (i).transpose (), gb = grad[b].row (i).transpose ();
      const double denom = std::sqrt ((ga.squaredNorm () + soft[a] * soft[a]) * (gb.squaredNorm () + soft[b] * soft[b]));
      out (i, static_cast<Eigen::Index> (p)) =
          static_cast<float> (normals.row (i).dot (ga.cross (gb).transpose ()) / denom);
    }
  }
  return out;
}

} // namespace sgsoft
} // namespace pcl

#include <pcl_sgsoft/mesh/vertex_colours.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgsoft {

VertexColours
coordinateColours (const Surface& s)
{
  VertexColours c (s.numVertices (), 3);
  if (s.numVertices () == 0)
    return c;
  const Eigen::RowVector3d mean = s.vertices.colwise ().mean ();
  const Eigen::MatrixXd centred = s.vertices.rowwise () - mean;
  // Bounding box of the centred coordinates, per axis, so every channel spans its full range.
  const Eigen::RowVector3d lo = centred.colwise ().minCoeff (), hi = centred.colwise ().maxCoeff ();
  for (int i = 0; i < s.numVertices (); ++i)
    for (int k = 0; k < 3; ++k)
    {
      const double t = (centred (i, k) - lo[k]) / std::max (1e-12, hi[k] - lo[k]);
      c (i, k) = static_cast<unsigned char> (std::lround (255.0 * t));
    }
  return c;
}

VertexColours
heatColours (const std::vector<double>& values, double max_value)
{
  VertexColours c (static_cast<Eigen::Index> (values.size ()), 3);
  for (std::size_t i = 0; i < values.size (); ++i)
  {
    const double t = std::min (1.0, std::max (0.0, values[i] / std::max (1e-12, max_value)));
    // blue -> white -> red
    const double r = t < 0.5 ? 2.0 * t : 1.0, g = t < 0.5 ? 2.0 * t : 2.0 * (1.0 - t), b = t < 0.5 ? 1.0 : 2.0 * (1.0 - t);
    c (static_cast<Eigen::Index> (i), 0) = static_cast<unsigned char> (std::lround (40 + 215 * r));
    c (static_cast<Eigen::Index> (i), 1) = static_cast<unsigned char> (std::lround (40 + 215 * g));
    c (static_cast<Eigen::Index> (i), 2) = static_cast<unsigned char> (std::lround (40 + 215 * b));
  }
  return c;
}

} // namespace sgsoft
} // namespace pcl

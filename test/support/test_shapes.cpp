#include "test_shapes.h"

#include <pcl_sgsoft/mesh/cgal_conversions.h>

#include <CGAL/convex_hull_3.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;
using pcl::sgsoft::Surface;

namespace sgsoft_test {

namespace {

/** The hull renumbered so that vertex i is the spiral's point i, and its faces in a fixed order:
 * the hull's own vertex order changes from run to run, and with it every sample a test draws. */
Surface
inSpiralOrder (const Surface& hull, int n, double radius)
{
  if (hull.numVertices () != n)
    throw std::runtime_error ("test sphere: the hull lost points");
  std::vector<int> index (static_cast<std::size_t> (n));
  Surface out = hull;
  for (int v = 0; v < n; ++v)
  {
    // z = 1 - 2 (i + 0.5) / n names the point.
    const int i = static_cast<int> (std::lround ((1.0 - hull.vertices (v, 2) / radius) * n / 2.0 - 0.5));
    index[static_cast<std::size_t> (v)] = i;
    out.vertices.row (i) = hull.vertices.row (v);
  }
  std::vector<std::array<int, 3>> faces;
  for (int f = 0; f < hull.numFaces (); ++f)
  {
    std::array<int, 3> t{index[static_cast<std::size_t> (hull.faces (f, 0))], index[static_cast<std::size_t> (hull.faces (f, 1))],
                         index[static_cast<std::size_t> (hull.faces (f, 2))]};
    std::rotate (t.begin (), std::min_element (t.begin (), t.end ()), t.end ()); // same winding
    faces.push_back (t);
  }
  std::sort (faces.begin (), faces.end ());
  for (std::size_t f = 0; f < faces.size (); ++f)
    out.faces.row (static_cast<Eigen::Index> (f)) << faces[f][0], faces[f][1], faces[f][2];
  return out;
}

} // namespace

Surface
makeSphere (int n, double radius)
{
  std::vector<pcl::sgsoft::CgalKernel::Point_3> points;
  const double golden = M_PI * (3.0 - std::sqrt (5.0));
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt (1.0 - z * z);
    points.emplace_back (radius * r * std::cos (golden * i), radius * r * std::sin (golden * i), radius * z);
  }
  pcl::sgsoft::CgalMesh hull;
  CGAL::convex_hull_3 (points.begin (), points.end (), hull);
  return inSpiralOrder (pcl::sgsoft::fromCgalMesh (hull, "test sphere"), n, radius);
}

Surface
makeGrid (int nx, int ny, double h)
{
  Surface s;
  s.origin = "test grid";
  s.vertices.resize (nx * ny, 3);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s.vertices.row (j * nx + i) << i * h, j * h, 0.0;
  s.faces.resize (2 * (nx - 1) * (ny - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i)
    {
      const int a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      s.faces.row (f++) << a, b, d;
      s.faces.row (f++) << a, d, c;
    }
  s.original_index.resize (nx * ny);
  for (int i = 0; i < nx * ny; ++i)
    s.original_index[i] = i;
  return s;
}

std::string
freshDirectory (const std::string& name)
{
  const fs::path dir = fs::temp_directory_path () / ("sgsoft_test_" + std::to_string (::getpid ())) / name;
  fs::remove_all (dir);
  fs::create_directories (dir);
  return dir.string ();
}

std::string
writeText (const std::string& path, const std::string& text)
{
  std::ofstream (path) << text;
  return path;
}

} // namespace sgsoft_test

#include <Eigen/Geometry>

namespace sgsoft_test {

Surface
makeBumpyShape (int n)
{
  Surface s = makeSphere (n);
  for (int i = 0; i < s.numVertices (); ++i)
  {
    const Eigen::RowVector3d p = s.vertices.row (i);
    const double r = 1.0 + 0.12 * std::sin (3 * p.x () + 0.5) * std::cos (2 * p.y ()) + 0.06 * std::sin (5 * p.z () + 1 + p.x ());
    s.vertices.row (i) = r * Eigen::RowVector3d (p.x (), 0.7 * p.y (), 0.5 * p.z ());
  }
  return s;
}

Surface
rigidlyMoved (const Surface& s, double scale)
{
  const Eigen::Matrix3d r = (Eigen::AngleAxisd (0.9, Eigen::Vector3d (1, 2, 3).normalized ())).toRotationMatrix ();
  Surface out = s;
  out.vertices = (scale * (s.vertices * r.transpose ())).rowwise () + Eigen::RowVector3d (3, -1, 2);
  return out;
}

Surface
mirrored (const Surface& s)
{
  Surface out = s;
  out.vertices.col (0) *= -1.0;
  out.faces.col (1).swap (out.faces.col (2));
  return out;
}

double
relativeDifference (const pcl::sgsoft::DescriptorMatrix& a, const pcl::sgsoft::DescriptorMatrix& b)
{
  return (a - b).norm () / a.norm ();
}

} // namespace sgsoft_test

namespace sgsoft_test {

pcl::sgsoft::ModelConfig
smallModelConfig (int descriptor_dim, int layers)
{
  pcl::sgsoft::ModelConfig c;
  c.inputs.centres = 32;
  c.inputs.group_size = 16;
  c.inputs.spectral.eigenpairs = 24;
  c.vertex_width = 32;
  c.token_width = 32;
  c.layers = layers;
  c.heads = 2;
  c.ffn_width = 64;
  c.descriptor_dim = descriptor_dim;
  c.parts = 4;
  c.distance_quantiles = 8;
  // As the shipped models: with the handedness channels.
  c.inputs.orientation = pcl::sgsoft::defaultOrientationPairs (c.inputs.spectral.hks_scales, c.inputs.spectral.wks_energies);
  return c;
}

} // namespace sgsoft_test

#include "test_shapes.h"

#include <pcl_sgsoft/mesh/cgal_conversions.h>

#include <CGAL/convex_hull_3.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

namespace fs = std::filesystem;
using pcl::sgsoft::Surface;

namespace sgsoft_test {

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
  return pcl::sgsoft::fromCgalMesh (hull, "test sphere");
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

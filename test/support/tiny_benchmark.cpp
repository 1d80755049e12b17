#include "tiny_benchmark.h"
#include "test_shapes.h"

#include <pcl_sgsoft/mesh/surface_io.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>

namespace fs = std::filesystem;
using pcl::sgsoft::Surface;

namespace sgsoft_test {

void
writeTinyBenchmark (const std::string& dir, int shapes, int vertices)
{
  const Surface sphere = makeSphere (vertices);
  const int n = sphere.numVertices ();
  // Mirror partner of each canonical vertex: the vertex nearest its reflection in x.
  std::vector<int> mirror (n);
  for (int i = 0; i < n; ++i)
  {
    Eigen::RowVector3d m = sphere.vertices.row (i);
    m.x () = -m.x ();
    Eigen::Index j;
    (sphere.vertices.rowwise () - m).rowwise ().squaredNorm ().minCoeff (&j);
    mirror[i] = static_cast<int> (j);
  }
  fs::create_directories (fs::path (dir) / "vtx_5k" / "corres");
  std::mt19937 rng (42);
  for (int k = 0; k < shapes; ++k)
  {
    std::vector<int> perm (n); // canonical vertex i -> vertex perm[i] of this shape
    std::iota (perm.begin (), perm.end (), 0);
    if (k > 0)
      std::shuffle (perm.begin (), perm.end (), rng);
    Surface s = sphere;
    const double scale = 1.0 + 0.5 * k;
    for (int i = 0; i < n; ++i)
      s.vertices.row (perm[i]) = scale * sphere.vertices.row (i) + Eigen::RowVector3d (k, -k, 2.0 * k);
    for (int f = 0; f < s.numFaces (); ++f)
      for (int c = 0; c < 3; ++c)
        s.faces (f, c) = perm[sphere.faces (f, c)];
    const std::string name = "blob" + std::to_string (k);
    pcl::sgsoft::saveOff ((fs::path (dir) / "vtx_5k" / (name + ".off")).string (), s);
    std::ofstream gt (fs::path (dir) / "vtx_5k" / "corres" / (name + ".vts"));
    std::ofstream sym (fs::path (dir) / "vtx_5k" / "corres" / (name + ".sym.vts"));
    for (int i = 0; i < n; ++i)
    {
      gt << perm[i] + 1 << '\n';
      sym << perm[mirror[i]] + 1 << '\n';
    }
  }
}

} // namespace sgsoft_test

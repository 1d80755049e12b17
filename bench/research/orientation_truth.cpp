// orientation_truth DATA_DIR SHAPE...: the orientation score (map_orientation.h) of maps known to be
// right or mirrored, for inputs of each kind: a FAUST_r shape's mesh, its vertices as a bare cloud
// and its one-view scans from headings 0/90/180/270, each mapped onto the shape's own mesh by the
// truth (identity, the scanned vertex) and by the truth's mirror image (X.sym.vts). A score that does
// not separate these cannot decide left from right for that kind of input.
#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/registration/map_orientation.h>

#include <iomanip>
#include <iostream>
#include <limits>

using namespace pcl::sgsoft;

namespace {

/** The shape's left-right symmetry as a vertex map: each vertex takes the mirror partner of the
 * nearest vertex that has one (the .vts lines do not cover every vertex). */
std::vector<int>
symmetryMap (const Surface& x, const std::vector<int>& lines, const std::vector<int>& sym_lines)
{
  std::vector<int> partner (static_cast<std::size_t> (x.numVertices ()), -1);
  for (std::size_t k = 0; k < lines.size (); ++k)
    partner[static_cast<std::size_t> (lines[k])] = sym_lines[k];
  std::vector<int> out (partner.size ());
  for (int v = 0; v < x.numVertices (); ++v)
  {
    double best = std::numeric_limits<double>::infinity ();
    for (std::size_t k = 0; k < lines.size (); ++k)
    {
      const double d = (x.vertices.row (v) - x.vertices.row (lines[k])).squaredNorm ();
      if (d < best)
      {
        best = d;
        out[static_cast<std::size_t> (v)] = sym_lines[k];
      }
    }
  }
  return out;
}

std::vector<int>
composed (const std::vector<int>& first, const std::vector<int>& then)
{
  std::vector<int> out (first.size ());
  for (std::size_t i = 0; i < first.size (); ++i)
    out[i] = then[static_cast<std::size_t> (first[i])];
  return out;
}

} // namespace

int
main (int argc, char** argv)
{
  if (argc < 3)
  {
    std::cerr << "usage: orientation_truth DATA_DIR SHAPE...\n";
    return 1;
  }
  const std::string dir = std::string (argv[1]) + "/FAUST_r/vtx_5k/";
  std::cout << std::fixed << std::setprecision (3) << "shape  input  right  mirrored\n";
  for (int a = 2; a < argc; ++a)
  {
    const std::string name = argv[a];
    const Surface x = loadSurface (dir + name + ".off");
    const auto lines = readVts (dir + "corres/" + name + ".vts"), sym = readVts (dir + "corres/" + name + ".sym.vts");
    const std::vector<int> mirror = symmetryMap (x, lines, sym);
    std::vector<int> identity (static_cast<std::size_t> (x.numVertices ()));
    for (int v = 0; v < x.numVertices (); ++v)
      identity[static_cast<std::size_t> (v)] = v;
    auto row = [&] (const std::string& input, const Surface& s, const std::vector<int>& truth) {
      std::cout << name << "  " << input << "  " << mapOrientation (s, x, truth).score () << "  "
                << mapOrientation (s, x, composed (truth, mirror)).score () << "\n";
    };
    row ("mesh", x, identity);
    Surface cloud;
    cloud.vertices = x.vertices;
    cloud.origin = x.origin;
    row ("cloud", cloud, identity);
    for (double heading : {0.0, 90.0, 180.0, 270.0})
    {
      const VirtualScan scan = benchmarkScan (x, name, 1, heading);
      row ("scan" + std::to_string (static_cast<int> (heading)), scan.surface, scan.source_vertex);
    }
  }
}

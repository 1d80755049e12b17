// scan_files DATA OUTDIR VIEWS HEADING SHAPE...: the harness's partial-mode scans (benchmarkScan())
// of FAUST_r shapes written as PLY clouds with FAUST-style ground truth over the points each saw
// (SHAPE.vts; and the whole shapes' matching lines, SHAPE.full.vts), so that the apps can be run on
// exactly what the harness scores.
#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/mesh/surface_io.h>

#include <fstream>
#include <iostream>

using namespace pcl::sgsoft;

int
main (int argc, char** argv)
{
  if (argc < 6)
  {
    std::cerr << "usage: scan_files DATA OUTDIR VIEWS HEADING SHAPE...\n";
    return 2;
  }
  const std::string data = argv[1], out = argv[2];
  const int views = std::stoi (argv[3]);
  const double heading = std::stod (argv[4]);
  for (int a = 5; a < argc; ++a)
  {
    const std::string name = argv[a];
    const Surface shape = loadSurface (data + "/FAUST_r/vtx_5k/" + name + ".off");
    const std::vector<int> gt = readVts (data + "/FAUST_r/vtx_5k/corres/" + name + ".vts");
    const VirtualScan scan = benchmarkScan (shape, name, views, heading);
    std::vector<int> point_of (static_cast<std::size_t> (shape.numVertices ()), -1);
    for (std::size_t i = scan.source_vertex.size (); i-- > 0;)
      point_of[static_cast<std::size_t> (scan.source_vertex[i])] = static_cast<int> (i);
    savePly (out + "/" + name + ".ply", scan.surface);
    std::ofstream scan_vts (out + "/" + name + ".vts"), lines (out + "/" + name + ".lines");
    for (std::size_t k = 0; k < gt.size (); ++k)
      if (point_of[static_cast<std::size_t> (gt[k])] >= 0)
      {
        scan_vts << point_of[static_cast<std::size_t> (gt[k])] + 1 << "\n";
        lines << k << "\n";
      }
    std::cout << name << ": " << scan.surface.numVertices () << " points\n";
  }
  return 0;
}

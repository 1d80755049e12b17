// match_fpfh SRC TGT [--map OUT] [--radius R]: PCL FPFH matching of a pair, as a PCL user does it
// (normals, FPFHEstimationOMP at the radius tuned on the benchmark training split, nearest
// histograms), with the same loading and map format as sgsoft_match: the baseline whose whole
// process sgsoft_match is timed beside (scripts/bench_real_inputs.sh). A benchmark program: run
// by hand, not by ctest.
#include <pcl_sgsoft/eval/pcl_baselines.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <string>

using namespace pcl::sgsoft;

int
main (int argc, char** argv)
{
  if (argc < 3)
  {
    std::cerr << "usage: match_fpfh SRC TGT [--map OUT] [--radius R]\n";
    return 2;
  }
  std::string map_path;
  MethodOptions options;
  for (int i = 3; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if (a == "--map")
      map_path = argv[i + 1];
    else if (a == "--radius")
      options.radius = std::stod (argv[i + 1]);
  }
  try
  {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now ();
    ValidationOptions load;
    load.allow_components = true;
    const Surface source = loadSurface (argv[1], load), target = loadSurface (argv[2], load);
    const auto loaded = Clock::now ();
    const FpfhMethod fpfh (options);
    const DescriptorMatrix ds = fpfh.compute (source), dt = fpfh.compute (target);
    const auto described = Clock::now ();
    const auto nn = exactNearestNeighbours (ds, dt, DescriptorMetric::Euclidean);
    const auto matched = Clock::now ();
    auto sec = [] (auto a, auto b) { return std::chrono::duration<double> (b - a).count (); };
    std::cout << "fpfh " << argv[1] << " (" << source.numVertices () << ") -> " << argv[2] << " ("
              << target.numVertices () << "): load " << sec (start, loaded) << " s, descriptors "
              << sec (loaded, described) << " s, matching " << sec (described, matched) << " s\n";
    if (!map_path.empty ())
    {
      std::ofstream out (map_path);
      for (int t : nn.index)
        out << t << "\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "match_fpfh: " << e.what () << "\n";
    return 1;
  }
  return 0;
}

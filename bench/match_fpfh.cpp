// match_fpfh SRC TGT [--map OUT] [--radius R]: PCL FPFH matching of a pair, as a PCL user does it
// (normals, FPFHEstimationOMP at the radius tuned on the benchmark training split, nearest
// histograms), with the same loading and map format as sgsoft_match: the baseline whose whole
// process sgsoft_match is timed beside (scripts/bench_real_inputs.sh). A benchmark program: run
// by hand, not by ctest.
#include <pcl_sgsoft/eval/pcl_baselines.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <fstream>
#include <iostream>
#include <string>

using namespace pcl::sgsoft;

int
main (int argc, char** argv)
{
  CLI::App app{"PCL FPFH matching of a pair, with sgsoft_match's loading and map format.", "match_fpfh"};
  std::string source_path, target_path, map_path;
  MethodOptions options;
  app.add_option ("SRC", source_path, "Source shape")->required ();
  app.add_option ("TGT", target_path, "Target shape")->required ();
  app.add_option ("--map", map_path, "Write the map: one line per source vertex, its target vertex");
  app.add_option ("--radius", options.radius, "Support radius in units of sqrt(area) (0: the tuned default)")->capture_default_str ();
  CLI11_PARSE (app, argc, argv);
  try
  {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now ();
    ValidationOptions load;
    load.allow_components = true;
    const Surface source = loadSurface (source_path, load), target = loadSurface (target_path, load);
    const auto loaded = Clock::now ();
    const FpfhMethod fpfh (options);
    const DescriptorMatrix ds = fpfh.compute (source), dt = fpfh.compute (target);
    const auto described = Clock::now ();
    const auto nn = exactNearestNeighbours (ds, dt, DescriptorMetric::Euclidean);
    const auto matched = Clock::now ();
    auto sec = [] (auto a, auto b) { return std::chrono::duration<double> (b - a).count (); };
    std::cout << "fpfh " << source_path << " (" << source.numVertices () << ") -> " << target_path << " ("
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

// scan_benchmark [--data DIR] [--pairs N] [--views 1,2,4] [--work DIR]: single-view and partial
// scans as a benchmark. Each FAUST_r test shape is scanned by the virtual scanner (160 x 160
// rays per view, noise 0.002 sqrt(area), views around the body merged into one cloud) and the
// scan is matched to the full mesh of a test shape of the other subject (subjects 8 and 9),
// by SGSoft (both shipped models, sgsoft_match's pipeline with refinement) and by PCL FPFH and
// SHOT (nearest histograms at the tuned radii). The error is the mean geodesic error x100 on the
// full target over the ground-truth points the scan saw. A benchmark program: run by hand.
#include "../apps/app_support.h"

#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/eval/pcl_baselines.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>

using namespace pcl::sgsoft;

namespace {

std::string
shapeName (int id)
{
  char name[16];
  std::snprintf (name, sizeof name, "tr_reg_%03d", id);
  return name;
}

/** Ground truth of a scan: for each common point the scan saw, a return of its vertex and the
 * target's vertex of that point. */
void
scanGroundTruth (const VirtualScan& scan, const std::vector<int>& source_vts, const std::vector<int>& target_vts,
                 std::vector<int>& scan_gt, std::vector<int>& target_gt)
{
  std::map<int, int> return_of_vertex;
  for (std::size_t i = 0; i < scan.source_vertex.size (); ++i)
    return_of_vertex.emplace (scan.source_vertex[i], static_cast<int> (i));
  for (std::size_t k = 0; k < source_vts.size () && k < target_vts.size (); ++k)
  {
    const auto it = return_of_vertex.find (source_vts[k]);
    if (it == return_of_vertex.end ())
      continue;
    scan_gt.push_back (it->second);
    target_gt.push_back (target_vts[k]);
  }
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App app{"Single-view and partial scans of FAUST_r test shapes matched to full shapes of the other subject.",
               "scan_benchmark"};
  std::string data = "../shared/data", work = "build/scan_benchmark", split = "test";
  int pairs = 10;
  std::vector<int> view_counts{1, 2, 4};
  app.add_option ("--data", data, "Benchmark data folder")->capture_default_str ();
  app.add_option ("--pairs", pairs, "Scan-to-shape pairs (half from each subject)")->capture_default_str ()->check (CLI::Range (2, 20));
  app.add_option ("--split", split, "test: FAUST_r's test subjects (8 onto 9 and back); train: subjects 0-7 (for choosing options)")
      ->check (CLI::IsMember ({"test", "train"}))
      ->capture_default_str ();
  app.add_option ("--views", view_counts, "View counts")->delimiter (',')->capture_default_str ();
  app.add_option ("--work", work, "Folder for the scans (PLY)")->capture_default_str ();
  CLI11_PARSE (app, argc, argv);
  try
  {
    std::filesystem::create_directories (work);
    const std::string dir = data + "/FAUST_r/vtx_5k";
    registerPclBaselines ();
    // Each model is loaded once for the whole run.
    const sgsoft_apps::LazyModel human ("models/human.sgsoft"), zero_shot ("models/zero_shot.sgsoft");
    const std::vector<std::pair<std::string, const sgsoft_apps::LazyModel*>> models{{"human", &human}, {"zero_shot", &zero_shot}};
    std::map<std::string, std::map<int, std::vector<double>>> errors; // method -> views -> per pair
    std::map<int, std::vector<double>> seen;                          // views -> fraction of common points seen
    for (int p = 0; p < pairs; ++p)
    {
      // Subject 8 scanned onto subject 9, then 9 onto 8, poses spread over the ten of each.
      // With --split train: subjects 0-7 (shapes 000-079), each scanned onto the next subject.
      const int base = split == "train" ? 10 * (p % 8) : 0, next_subject = split == "train" ? 10 * ((p % 8 + 1) % 8) : 0;
      const int source_id = split == "train" ? base + p % 10 : p % 2 == 0 ? 80 + p / 2 : 90 + p / 2;
      const int target_id = split == "train" ? next_subject + (p + 3) % 10
                            : p % 2 == 0 ? 90 + (p / 2 + 3) % 10 : 80 + (p / 2 + 7) % 10;
      const std::string source_path = dir + "/" + shapeName (source_id) + ".off", target_path = dir + "/" + shapeName (target_id) + ".off";
      const Surface source = loadSurface (source_path), target = loadSurface (target_path);
      const std::vector<int> source_vts = readVts (dir + "/corres/" + shapeName (source_id) + ".vts"),
                             target_vts = readVts (dir + "/corres/" + shapeName (target_id) + ".vts");
      const DistanceMatrix distances = makeGeodesicSolver (target)->allPairs ();
      const double sqrt_area = std::sqrt (totalArea (target));
      for (int views : view_counts)
      {
        VirtualScanOptions scan_options;
        scan_options.seed = 1000 * static_cast<std::uint64_t> (p) + 1;
        const VirtualScan scan = virtualScanAroundTheBody (source, views, scan_options);
        const std::string scan_path = work + "/" + shapeName (source_id) + "_views" + std::to_string (views) + ".ply";
        savePly (scan_path, scan.surface);
        std::vector<int> scan_gt, target_gt;
        scanGroundTruth (scan, source_vts, target_vts, scan_gt, target_gt);
        seen[views].push_back (static_cast<double> (scan_gt.size ()) / static_cast<double> (source_vts.size ()));
        const auto score = [&] (const std::string& method, const std::vector<int>& map) {
          errors[method][views].push_back (100 * mean (geodesicErrors (distances, sqrt_area, map, scan_gt, target_gt)));
        };
        for (const auto& [name, model] : models)
        {
          const auto m = sgsoft_apps::matchFiles (scan_path, target_path, *model, DenseMapOptions (), sgsoft_apps::Directions::Forward);
          score ("SGSoft " + name, m.source_to_target);
        }
        for (const char* baseline : {"fpfh", "shot"})
        {
          const auto method = makeDescriptorMethod (baseline);
          score (baseline == std::string ("fpfh") ? "PCL FPFH" : "PCL SHOT",
                 exactNearestNeighbours (method->compute (scan.surface), method->compute (target), DescriptorMetric::Euclidean).index);
        }
        std::cout << shapeName (source_id) << " (" << views << " views, " << scan.surface.numVertices () << " points) -> "
                  << shapeName (target_id) << ":";
        for (const auto& [method, by_views] : errors)
          std::cout << " " << method << " " << std::fixed << std::setprecision (2) << by_views.at (views).back ();
        std::cout << std::endl;
      }
    }
    std::cout << "\n| method |";
    for (int views : view_counts)
      std::cout << " " << views << (views == 1 ? " view" : " views") << " |";
    std::cout << "\n|---|";
    for (std::size_t i = 0; i < view_counts.size (); ++i)
      std::cout << "---:|";
    std::cout << "\n";
    for (const auto& [method, by_views] : errors)
    {
      std::cout << "| " << method << " |";
      for (int views : view_counts)
        std::cout << " " << std::fixed << std::setprecision (2) << mean (by_views.at (views)) << " |";
      std::cout << "\n";
    }
    std::cout << "| common points seen |";
    for (int views : view_counts)
      std::cout << " " << std::setprecision (0) << 100 * mean (seen[views]) << "% |";
    std::cout << "\n(" << pairs << " pairs, mean geodesic error x100 over the points each scan saw)\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "scan_benchmark: " << e.what () << "\n";
    return 1;
  }
  return 0;
}

// sgsoft_eval: the benchmark harness. Runs one correspondence method on benchmark
// folders with ground truth and reports mean geodesic error, error curves,
// symmetric flips and time per pair.
//
//   sgsoft_eval --method NAME --dataset DIR [--dataset DIR ...] [--pairs N]
//               [--save-maps OUTDIR] [--report OUT.json] [--refine] ...   (--help lists them all)
#include "app_support.h"
#include <pcl_sgsoft/atomic_file.h>
#include "cli.h"

#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/pcl_baselines.h>
#include <pcl_sgsoft/eval/report.h>
#include <pcl_sgsoft/train/train_config.h>
#include <pcl_sgsoft/vis/line_plot.h>

#include <pcl/console/print.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

namespace {

std::vector<std::string>
splitCommas (const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in (s);
  std::string item;
  while (std::getline (in, item, ','))
    if (!item.empty ())
      out.push_back (item);
  return out;
}

/** The JSON report at \a report (OUT.json, any name), OUT.md and (when a display can be had) OUT.png beside it. */
void
writeReports (const std::string& report, const std::vector<DatasetResult>& results, bool can_plot)
{
  if (fs::path (report).has_parent_path ())
    fs::create_directories (fs::path (report).parent_path ());
  writeJsonReport (report, results);
  const fs::path base = fs::path (report).replace_extension ();
  writeFileAtomically (base.string () + ".md", [&] (std::ostream& out) {
    out << "Measured " << machineDescription () << "\n\n" << markdownTable (results);
  });
  if (can_plot)
    writeCurvePlot (base.string () + ".png", results);
  std::cerr << "report: " << report << ", " << base.string () << ".md"
            << (can_plot ? ", " + base.string () + ".png" : " (no display and no xvfb-run: no PNG)") << "\n";
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  CLI::App app{"The benchmark harness: runs one correspondence method on benchmark folders with ground truth and "
               "reports mean geodesic error, error curves, symmetric flips and time per pair.",
               "sgsoft_eval"};
  std::string method_name, report, maps, split = "test", classes;
  std::vector<std::string> datasets;
  EvaluationOptions options;
  options.cache_dir = SGSOFT_DEFAULT_CACHE_DIR;
  MethodOptions method_options;
  bool quiet = false;
  std::vector<int> zoomout;
  std::string methods;
  registerPclBaselines ();
  for (const auto& n : descriptorMethodNames ())
    methods += (methods.empty () ? "" : ", ") + n;
  app.add_option ("--method", method_name, "Method: " + methods)->required ();
  app.add_option ("--dataset", datasets, "Benchmark folder (repeatable)")->required ();
  app.add_option ("--pairs", options.max_pairs, "An evenly spaced subset of this many pairs (0: all)");
  app.add_option ("--save-maps", maps, "Write SRC__TGT.map files here (OUTDIR/<dataset>/ with several datasets)");
  app.add_option ("--report", report, "Write the JSON report to this path (OUT.json), with OUT.md (table) and OUT.png (error curves) beside it");
  app.add_option ("--cache", options.cache_dir, "Geodesic cache folder")->capture_default_str ();
  app.add_option ("--split", split, "test, or train (for choosing options; never for reported figures)")->capture_default_str ()
      ->check (CLI::IsMember ({"test", "train"}));
  app.add_option ("--classes", classes, "Only these shape classes, comma-separated (e.g. david,michael,victoria)");
  std::vector<std::string> sources;
  app.add_option ("--sources", sources,
                  "Only pairs with these source shapes, comma-separated; FIRST..LAST names a range "
                  "(e.g. tr_reg_070..tr_reg_079 with --split train: the held-out subject as validation)")
      ->delimiter (',');
  app.add_option ("--radius", method_options.radius, "Support radius of FPFH/SHOT in units of sqrt(area) (0: tuned)");
  app.add_option ("--model", method_options.model_path, "SGSoft model file (default: the shipped default model)");
  std::string second_model;
  app.add_option ("--second-model", second_model,
                  "SGSoft: also map each pair with this model file and keep whichever map keeps the anchors' geodesic "
                  "distances better (runs the anchor check on both maps)");
  app.add_option ("--threads", method_options.threads, "Threads")->capture_default_str ();
  app.add_option ("--random-rotation", options.random_rotation_seed, "Turn every shape by a random rotation from this seed");
  std::vector<int> partial_views;
  app.add_option ("--partial-views", partial_views,
                  "Partial mode: each source shape scanned by a virtual depth sensor from this many views around its "
                  "vertical (+y) axis and matched to the whole target; the error covers what the scan saw. A list "
                  "(1,2,4) runs each in turn")
      ->delimiter (',')
      ->check (CLI::Range (1, 16));
  app.add_option ("--scan-heading", options.scan_heading_degrees,
                  "Partial mode: turn every view by this many degrees about the vertical axis (0: the first view "
                  "looks at the front; 90, 180, 270 give other scans of the same shapes)")
      ->check (CLI::Range (-360.0, 360.0))
      ->capture_default_str ();
  app.add_option ("--working-resolution", options.working.vertices,
                  "Shapes with more vertices (a scan of several views) are described through a proxy of this many "
                  "and matched through it, as the apps do (0: describe every shape as it is)")
      ->capture_default_str ()
      ->check (CLI::NonNegativeNumber);
  app.add_flag ("--quiet", quiet, "No progress lines");
  const std::string group = "Map refinement (every report also gives the raw maps' figures)";
  bool raw = false;
  app.add_flag ("--raw", raw, "Plain nearest-neighbour maps: no ZoomOut refinement, no left-right decision")->group (group);
  app.add_option ("--zoomout", zoomout, "Basis sizes: first, last, step (default " + sgsoft_apps::zoomOutDefaults () + ")")->expected (3)->group (group);
  app.add_option ("--zoomout-samples", options.map.zoomout.samples, "Vertices per shape while the basis grows")->capture_default_str ()
      ->group (group);
  app.add_option ("--zoomout-descriptors", options.map.zoomout.descriptor_weight,
                  "Weight of the descriptors beside the spectral embedding (unit descriptors only)")->capture_default_str ()
      ->group (group);
  app.add_option ("--zoomout-probes", options.map.zoomout.final_probes,
                  "Last step: search each match among the target sample cells nearest to it (0 = all target vertices)")
      ->capture_default_str ()->check (CLI::NonNegativeNumber)->group (group);
  app.add_flag ("--zoomout-free", "Do not project the fitted maps onto the orthogonal matrices")->group (group);
  options.map.left_right = true; // as in the matching apps
  app.add_flag ("--left-right,!--no-left-right", options.map.left_right,
                "Test-time left-right decision, for methods that describe mirror images (the default; "
                "--no-left-right leaves it out)")
      ->group (group);
  app.add_option ("--min-orientation", options.map.min_orientation,
                  "Try the left-right alternatives only for maps whose orientation score is below this (1: always)")
      ->capture_default_str ()
      ->check (CLI::Range (-1.0, 1.0))
      ->group (group);
  app.add_flag ("--consistency,!--no-consistency", options.map.consistency.enabled,
                "Anchor check after the left-right decision: repair limbs whose geodesic distances to the rest "
                "disagree between the shapes")
      ->group (group);
  app.add_option ("--consistency-anchors", options.map.consistency.anchors, "Anchors of the check")
      ->capture_default_str ()->check (CLI::Range (4, 256))->group (group);
  app.add_option ("--consistency-threshold", options.map.consistency.max_anchor_distortion,
                  "Largest mean distortion of a consistent anchor (units of sqrt(area))")
      ->capture_default_str ()->check (CLI::PositiveNumber)->group (group);
  app.add_option ("--consistency-weight", options.map.consistency.distance_weight,
                  "Weight of the anchor distances beside the descriptors in the repair")
      ->capture_default_str ()->check (CLI::PositiveNumber)->group (group);
  app.add_option ("--consistency-repair-above", options.map.consistency.repair_above,
                  "Repair only maps whose mean anchor distortion is at least this")
      ->capture_default_str ()->group (group);
  app.add_option ("--consistency-margin", options.map.consistency.orientation_margin,
                  "Keep the least distorted map among those within this orientation score of the best")
      ->capture_default_str ()->group (group);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    // The error-curve PNG is rendered by VTK, which needs a display: without one, run again under
    // xvfb-run (before any work); where neither is to be had, the PNG is left out.
    const bool can_plot = report.empty () || sgsoft_apps::ensureDisplay (argc, argv);
    options.training_split = split == "train";
    options.map.refine = !raw;
    options.map.left_right = options.map.left_right && !raw; // --raw: the plain nearest-neighbour maps
    options.map.consistency.enabled = options.map.consistency.enabled && !raw;
    options.progress = !quiet;
    options.classes = splitCommas (classes);
    options.sources = expandShapeNames (sources);
    options.map.zoomout.orthogonal = app.count ("--zoomout-free") == 0;
    if (zoomout.size () == 3)
    {
      options.map.zoomout.initial_size = zoomout[0];
      options.map.zoomout.final_size = zoomout[1];
      options.map.zoomout.step = zoomout[2];
    }
#ifdef _OPENMP
    omp_set_num_threads (method_options.threads);
#endif
    const auto method = makeDescriptorMethod (method_name, method_options);
    if (!second_model.empty ())
    {
      if (method_name != "sgsoft" || raw)
        throw std::runtime_error ("--second-model: only with --method sgsoft and refined maps (not --raw)");
      MethodOptions second = method_options;
      second.model_path = second_model;
      options.second_method = makeDescriptorMethod (method_name, second);
    }
    std::vector<DatasetResult> results;
    for (const auto& dir : datasets)
    {
      const auto dataset = BenchmarkDataset::open (dir);
      // Whole shapes, or the source shapes scanned from each number of views in turn.
      const std::vector<int> runs = partial_views.empty () ? std::vector<int>{0} : partial_views;
      for (int views : runs)
      {
        EvaluationOptions o = options;
        o.partial_views = views;
        const std::string name = dataset.name + (views > 0 ? "_views" + std::to_string (views) : std::string ());
        if (!maps.empty ())
          o.save_maps_dir = datasets.size () > 1 || runs.size () > 1 ? (fs::path (maps) / name).string () : maps;
        results.push_back (evaluate (*method, dataset, o));
      }
    }
    std::cout << markdownTable (results);
    if (!report.empty ())
      writeReports (report, results, can_plot);
  });
}

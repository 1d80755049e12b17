// sgsoft_synth --out DIR [--makehuman DIR] [--count N] [--seed S] [--rest] [--remesh EDGE]
//              [--grid FILE.png] [--columns C] [--vts] [--bvh POSE.bvh]
// Generates random MakeHuman bodies (shape and pose; --bvh: the first frame of a BVH pose
// such as MakeHuman's poses/benchmark.bvh instead of random poses), each written as DIR/human_NNNN.off with
// its parameters (human_NNNN.json). Vertex i of every body is template vertex i; with
// --remesh (edge length in units of sqrt(area)) each body is isotropically remeshed and
// human_NNNN.anchors gives each vertex's template vertex (one 0-based index per line) and
// human_NNNN.labels its body part (skinning parts, see bodyPartScheme()).
// Each body's remeshing edge length is EDGE times a random factor in [0.9, 1.1], so no two
// bodies share a triangulation. --vts (with --remesh) writes ground truth in the FAUST
// convention: line k of every human_NNNN.vts (1-based) names corresponding vertices, over
// the template vertices that anchor a vertex of every body.
// sgsoft_synth --training-set CONFIG.json [--cache DIR] builds (or completes, after a kill)
// the synthetic training set a makehuman-source training configuration names, with the
// per-shape network inputs cached, exactly as sgsoft_train will read it.
// --grid renders all bodies into one PNG (needs a display; run under xvfb-run -a).
#include "app_support.h"
#include "cli.h"

#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/synth/augmentation.h>
#include <pcl_sgsoft/synth/human_generator.h>
#include <pcl_sgsoft/synth/human_template.h>
#include <pcl_sgsoft/train/train_config.h>
#include <pcl_sgsoft/vis/shape_scene.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

namespace {

nlohmann::json
describe (const HumanShape& s, const HumanPose& p)
{
  nlohmann::json j;
  j["shape"] = {{"gender", s.gender}, {"age", s.age}, {"muscle", s.muscle}, {"weight", s.weight},
                {"height", s.height}, {"proportions", s.proportions}, {"african", s.african},
                {"asian", s.asian}, {"caucasian", s.caucasian}, {"extra_targets", s.extra_targets}};
  for (const auto& [bone, a] : p.angles)
    j["pose_radians"][bone] = {a[0], a[1], a[2]};
  return j;
}

void
buildTrainingSet (const std::string& config_path, const std::string& cache)
{
  auto config = loadTrainConfig (config_path);
  if (!config.synthetic)
    throw std::invalid_argument (config_path + ": data.source is not \"makehuman\"");
  const std::string cache_dir = cache.empty () ? (config.data.cache_dir.empty () ? SGSOFT_DEFAULT_CACHE_DIR : config.data.cache_dir) : cache;
  const auto start = std::chrono::steady_clock::now ();
  const auto files = buildSyntheticSet (config.synthetic_set, &config.model.inputs, cache_dir);
  const double seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::recursive_directory_iterator (config.synthetic_set.directory))
    if (entry.is_regular_file ())
      bytes += entry.file_size ();
  std::cout << files.size () << " shapes (" << config.synthetic_set.bodies << " + " << config.synthetic_set.validation_bodies
            << " validation bodies x " << config.synthetic_set.variants << " variants) in " << config.synthetic_set.directory
            << ": " << bytes / 1e6 << " MB, " << seconds << " s (network inputs cached in " << cache_dir << ")\n";
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App app{"Generates random MakeHuman bodies (shape and pose), optionally remeshed with each vertex's template "
               "anchor, ground truth and body-part labels; or builds the synthetic training set a configuration names.",
               "sgsoft_synth"};
  std::string out, grid, makehuman = SGSOFT_DEFAULT_MAKEHUMAN_DIR, bvh, training_set, cache;
  int count = 16, columns = 8;
  unsigned long long seed = 1;
  bool rest = false, vts = false;
  double remesh = 0;
  auto* out_option = app.add_option ("--out", out, "Write DIR/human_NNNN.off and .json (and .anchors, .labels, .vts)");
  app.add_option ("--makehuman", makehuman, "MakeHuman data folder")->capture_default_str ();
  app.add_option ("--count", count, "Bodies")->capture_default_str ()->check (CLI::PositiveNumber);
  app.add_option ("--seed", seed, "Random seed")->capture_default_str ();
  app.add_flag ("--rest", rest, "Rest pose instead of random poses");
  app.add_option ("--remesh", remesh, "Isotropic remeshing edge length, in units of sqrt(area) (x a random 0.9-1.1)");
  app.add_option ("--grid", grid, "Render all bodies into one PNG (needs a display: xvfb-run -a)");
  app.add_option ("--columns", columns, "Columns of the grid")->capture_default_str ();
  app.add_flag ("--vts", vts, "With --remesh: FAUST-style ground truth over the template vertices every body keeps");
  app.add_option ("--bvh", bvh, "Pose every body with the first frame of this BVH file");
  auto* set_option = app.add_option ("--training-set", training_set,
                                     "Build (or complete) the synthetic training set of this configuration")
                         ->excludes (out_option);
  app.add_option ("--cache", cache, "With --training-set: cache folder for the network inputs")->needs (set_option);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    if (!training_set.empty ())
    {
      buildTrainingSet (training_set, cache);
      return;
    }
    if (out.empty ())
      throw std::invalid_argument ("--out DIR or --training-set CONFIG.json is needed");

  });
}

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
usage ()
{
  std::cerr << "usage: sgsoft_synth --out DIR [--makehuman DIR] [--count N] [--seed S] [--rest] [--remesh EDGE]\n"
               "                    [--grid FILE.png] [--columns C] [--vts] [--bvh POSE.bvh]\n"
               "       sgsoft_synth --training-set CONFIG.json [--cache DIR]\n";
}

} // namespace

int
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
  return 0;
}

int
main (int argc, char** argv)
{
  if (argc >= 3 && std::string (argv[1]) == "--training-set")
  {
    try
    {
      return buildTrainingSet (argv[2], argc >= 5 && std::string (argv[3]) == "--cache" ? argv[4] : "");
    }
    catch (const std::exception& e)
    {
      std::cerr << "sgsoft_synth: " << e.what () << "\n";
      return 1;
    }
  }
  std::string out, grid, makehuman = SGSOFT_DEFAULT_MAKEHUMAN_DIR;
  int count = 16, columns = 8;
  unsigned long long seed = 1;
  bool rest = false, vts = false;
  double remesh = 0;
  try
  {
    const auto args = sgsoft_apps::parseArguments (
        argc, argv, {{"--out", 1}, {"--makehuman", 1}, {"--count", 1}, {"--seed", 1}, {"--rest", 0}, {"--remesh", 1},
                     {"--grid", 1}, {"--vts", 0}, {"--columns", 1}, {"--bvh", 1}, {"--help", 0}});
    if (args.has ("--help") || !args.positional.empty ())
    {
      usage ();
      return args.has ("--help") ? 0 : 2;
    }
    out = args.get ("--out");
    makehuman = args.get ("--makehuman", makehuman);
    count = std::stoi (args.get ("--count", std::to_string (count)));
    seed = std::stoull (args.get ("--seed", std::to_string (seed)));
    rest = args.has ("--rest");
    remesh = std::stod (args.get ("--remesh", "0"));
    grid = args.get ("--grid");
    vts = args.has ("--vts");
    columns = std::stoi (args.get ("--columns", std::to_string (columns)));
    const std::string bvh = args.get ("--bvh");
    if (out.empty () || count < 1)
    {
      usage ();
      return 2;
    }
    fs::create_directories (out);
    const auto start = std::chrono::steady_clock::now ();
    auto assets = std::make_shared<const MakeHumanAssets> (makehuman);
    const HumanGenerator generator (assets);
    const Surface template_rest = generator.generate (HumanShape ());
    const VertexColours template_colours = coordinateColours (template_rest);
    const std::vector<int> body_parts = skinningPartLabels (*assets);
    std::vector<SceneShape> scene;
    std::vector<std::vector<int>> first_vertex_of_anchor; // per body: template vertex -> its first vertex (-1)
    std::vector<std::string> stems;
    std::mt19937_64 rng (seed);
    for (int k = 0; k < count; ++k)
    {
      const HumanShape shape = HumanGenerator::randomShape (rng);
      const HumanPose pose = !bvh.empty () ? readBvhPose (bvh) : rest ? HumanPose () : HumanGenerator::randomPose (rng);
      AnchoredSurface body = anchorToItself (generator.generate (shape, pose));
      if (remesh > 0)
        body = remeshIsotropic (body, remesh * std::uniform_real_distribution<double> (0.9, 1.1) (rng));
      char stem[64];
      std::snprintf (stem, sizeof stem, "human_%04d", k);
      const fs::path base = fs::path (out) / stem;
      saveOff (base.string () + ".off", body.surface);
      std::ofstream (base.string () + ".json") << describe (shape, pose).dump (1) << "\n";
      if (remesh > 0)
      {
        std::ofstream anchors (base.string () + ".anchors"), labels (base.string () + ".labels");
        for (int a : body.anchors)
        {
          anchors << a << "\n";
          labels << body_parts[static_cast<std::size_t> (a)] << "\n";
        }
      }
      stems.push_back (base.string ());
      first_vertex_of_anchor.emplace_back (static_cast<std::size_t> (template_rest.numVertices ()), -1);
      for (int i = body.surface.numVertices () - 1; i >= 0; --i)
        first_vertex_of_anchor.back ()[static_cast<std::size_t> (body.anchors[static_cast<std::size_t> (i)])] = i;
      if (!grid.empty ())
      {
        SceneShape s;
        s.surface = body.surface;
        s.colours.resize (body.surface.numVertices (), 3);
        for (int i = 0; i < body.surface.numVertices (); ++i)
          s.colours.row (i) = template_colours.row (body.anchors[static_cast<std::size_t> (i)]);
        scene.push_back (std::move (s));
      }
      std::cerr << "\r[" << (k + 1) << "/" << count << "] " << stem << ".off (" << body.surface.numVertices ()
                << " vertices)" << std::flush;
    }
    const double seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    std::cerr << "\n";
    std::cout << "generated " << count << " bodies in " << seconds << " s (" << count / seconds
              << " bodies/s, including loading the assets)\n";
    if (vts)
    {
      std::vector<int> common;
      for (int t = 0; t < template_rest.numVertices (); ++t)
      {
        bool everywhere = true;
        for (const auto& f : first_vertex_of_anchor)
          everywhere = everywhere && f[static_cast<std::size_t> (t)] >= 0;
        if (everywhere)
          common.push_back (t);
      }
      for (std::size_t b = 0; b < stems.size (); ++b)
      {
        std::ofstream gt (stems[b] + ".vts");
        for (int t : common)
          gt << first_vertex_of_anchor[b][static_cast<std::size_t> (t)] + 1 << "\n";
      }
      std::cout << "ground truth: " << common.size () << " common points in each .vts\n";
    }
    if (!grid.empty ())
    {
      layoutGrid (scene, columns);
      SceneOptions o;
      o.width = 220 * std::min (columns, count);
      o.height = 380 * ((count + columns - 1) / columns);
      renderScenePng (scene, {}, o, grid);
      std::cout << "grid: " << grid << "\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "sgsoft_synth: " << e.what () << "\n";
    return 1;
  }
  return 0;
}

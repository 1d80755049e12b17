// sgsoft_synth --out DIR [--makehuman DIR] [--count N] [--seed S] [--rest] [--variety wide|narrow] [--remesh EDGE]
//              [--points N] [--grid FILE.png] [--columns C] [--vts] [--bvh POSE.bvh]
// Generates random MakeHuman bodies (shape and pose; --bvh: the first frame of a BVH pose
// such as MakeHuman's poses/benchmark.bvh instead of random poses), each written as DIR/human_NNNN.off with
// its parameters (human_NNNN.json). Vertex i of every body is template vertex i; with
// --remesh (edge length in units of sqrt(area)) each body is isotropically remeshed and
// human_NNNN.anchors gives each vertex's template vertex (one 0-based index per line) and
// human_NNNN.labels its body part (skinning parts, see bodyPartScheme()).
// Each body's remeshing edge length is EDGE times a random factor in [0.9, 1.1], so no two
// bodies share a triangulation. --points N resamples each body (after any remeshing) into a
// point cloud of N points, written as human_NNNN.ply with its anchors and labels. --vts (with
// --remesh or --points) writes ground truth in the FAUST convention: line k of every
// human_NNNN.vts (1-based) names corresponding vertices, over the template vertices that anchor
// a vertex of every body, and human_NNNN.sym.vts the same points' mirror images (for flip rates).
// sgsoft_synth --training-set CONFIG.json [--cache DIR] builds (or completes, after a kill)
// the synthetic training set a makehuman-source training configuration names, with the
// per-shape network inputs cached, exactly as sgsoft_train will read it.
// --grid renders all bodies into one PNG (needs a display; run under xvfb-run -a).
#include "app_support.h"
#include "cli.h"

#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/synth/augmentation.h>
#include <pcl_sgsoft/synth/body_sampler.h>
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
#include <limits>
#include <random>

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


/** What the --out mode is asked for. */
struct BodyOptions
{
  std::string out, grid, makehuman, bvh, variety = "wide";
  int count = 16, columns = 8;
  unsigned long long seed = 1;
  bool rest = false, vts = false;
  double remesh = 0;
  int points = 0; ///< > 0: each body resampled into a point cloud of this many points
};

/** The generated bodies, for the ground truth and the grid picture. */
struct GeneratedBodies
{
  std::vector<SceneShape> scene;
  std::vector<std::vector<int>> first_vertex_of_anchor; ///< per body: template vertex -> its first vertex (-1)
  std::vector<std::string> stems;
};

/** One body's files: OFF, JSON parameters, and with remeshing its anchors and part labels. */
void
writeBody (const fs::path& base, const AnchoredSurface& body, const HumanShape& shape, const HumanPose& pose,
           bool remeshed, const std::vector<int>& body_parts)
{
  if (body.surface.isPointCloud ())
    savePly (base.string () + ".ply", body.surface);
  else
    saveOff (base.string () + ".off", body.surface);
  writeFileAtomically (base.string () + ".json", [&] (std::ostream& out) { out << describe (shape, pose).dump (1) << "\n"; });
  if (!remeshed)
    return;
  writeFileAtomically (base.string () + ".anchors", [&] (std::ostream& out) {
    for (int a : body.anchors)
      out << a << "\n";
  });
  writeFileAtomically (base.string () + ".labels", [&] (std::ostream& out) {
    for (int a : body.anchors)
      out << body_parts[static_cast<std::size_t> (a)] << "\n";
  });
}

/** The template vertices that anchor a vertex of every body, ascending. */
std::vector<int>
commonAnchors (const GeneratedBodies& bodies, int template_vertices)
{
  std::vector<int> common;
  for (int t = 0; t < template_vertices; ++t)
  {
    bool everywhere = true;
    for (const auto& f : bodies.first_vertex_of_anchor)
      everywhere = everywhere && f[static_cast<std::size_t> (t)] >= 0;
    if (everywhere)
      common.push_back (t);
  }
  return common;
}

/** For each of \a common, the one of \a common nearest (on the rest template) to its mirror
 * vertex: the mirror vertex itself where every body keeps it. */
std::vector<int>
mirroredCommonAnchors (const Surface& template_rest, const std::vector<int>& common)
{
  const std::vector<int> mirror = mirrorSymmetry (template_rest);
  std::vector<int> out;
  out.reserve (common.size ());
  for (int t : common)
  {
    const Eigen::RowVector3d m = template_rest.vertices.row (mirror[static_cast<std::size_t> (t)]);
    int best = common.front ();
    double best_distance = std::numeric_limits<double>::infinity ();
    for (int c : common)
    {
      const double d = (template_rest.vertices.row (c) - m).squaredNorm ();
      if (d < best_distance)
        best_distance = d, best = c;
    }
    out.push_back (best);
  }
  return out;
}

/** FAUST-style ground truth: line k of every body's .vts names the vertex of the k-th template
 * vertex that anchors a vertex of every body, and line k of its .sym.vts the vertex of that
 * template vertex's mirror image (the left-right swapped correspondence, for flip rates). */
void
writeCommonGroundTruth (const GeneratedBodies& bodies, const Surface& template_rest)
{
  const std::vector<int> common = commonAnchors (bodies, template_rest.numVertices ());
  if (common.empty ())
    throw std::runtime_error ("no template vertex anchors a vertex of every body: no ground truth to write");
  const std::vector<int> mirrored = mirroredCommonAnchors (template_rest, common);
  auto write = [&] (const std::string& path, std::size_t body, const std::vector<int>& anchors) {
    writeFileAtomically (path, [&] (std::ostream& gt) {
      for (int t : anchors)
        gt << bodies.first_vertex_of_anchor[body][static_cast<std::size_t> (t)] + 1 << "\n";
    });
  };
  for (std::size_t b = 0; b < bodies.stems.size (); ++b)
  {
    write (bodies.stems[b] + ".vts", b, common);
    write (bodies.stems[b] + ".sym.vts", b, mirrored);
  }
  std::cout << "ground truth: " << common.size () << " common points in each .vts (and .sym.vts)\n";
}

/** Records a generated body for the ground truth and (with --grid) the picture. */
void
recordBody (GeneratedBodies& bodies, const std::string& stem, const AnchoredSurface& body, int template_vertices,
            const VertexColours* template_colours)
{
  bodies.stems.push_back (stem);
  bodies.first_vertex_of_anchor.emplace_back (static_cast<std::size_t> (template_vertices), -1);
  for (int i = body.surface.numVertices () - 1; i >= 0; --i)
    bodies.first_vertex_of_anchor.back ()[static_cast<std::size_t> (body.anchors[static_cast<std::size_t> (i)])] = i;
  if (!template_colours)
    return;
  SceneShape s;
  s.surface = body.surface;
  s.colours.resize (body.surface.numVertices (), 3);
  for (int i = 0; i < body.surface.numVertices (); ++i)
    s.colours.row (i) = template_colours->row (body.anchors[static_cast<std::size_t> (i)]);
  bodies.scene.push_back (std::move (s));
}

void
generateBodies (const BodyOptions& o)
{
  fs::create_directories (o.out);
  const auto start = std::chrono::steady_clock::now ();
  auto assets = std::make_shared<const MakeHumanAssets> (o.makehuman);
  const HumanGenerator generator (assets);
  const Surface template_rest = generator.generate (HumanShape ());
  const VertexColours template_colours = coordinateColours (template_rest);
  const std::vector<int> body_parts = skinningPartLabels (*assets);
  GeneratedBodies bodies;
  const BodySampler sampler (bodyVarietyFromName (o.variety), o.makehuman);
  std::mt19937_64 rng (o.seed);
  for (int k = 0; k < o.count; ++k)
  {
    const HumanShape shape = sampler.shape (rng);
    const HumanPose pose = !o.bvh.empty () ? readBvhPose (o.bvh) : o.rest ? HumanPose () : sampler.pose (rng);
    AnchoredSurface body = anchorToItself (generator.generate (shape, pose));
    if (o.remesh > 0)
      body = remeshIsotropic (body, o.remesh * std::uniform_real_distribution<double> (0.9, 1.1) (rng));
    if (o.points > 0)
    {
      // A generator of its own, so that the same seed gives the same bodies with or without --points.
      std::mt19937_64 sampling (o.seed * 1000003ULL + static_cast<unsigned long long> (k));
      body = resampleToPointCloud (body, o.points, sampling);
    }
    char stem[64];
    std::snprintf (stem, sizeof stem, "human_%04d", k);
    const fs::path base = fs::path (o.out) / stem;
    writeBody (base, body, shape, pose, o.remesh > 0 || o.points > 0, body_parts);
    recordBody (bodies, base.string (), body, template_rest.numVertices (), o.grid.empty () ? nullptr : &template_colours);
    std::cerr << "\r[" << (k + 1) << "/" << o.count << "] " << stem << (o.points > 0 ? ".ply (" : ".off (")
              << body.surface.numVertices () << (o.points > 0 ? " points)" : " vertices)") << std::flush;
  }
  const double seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
  std::cerr << "\n";
  std::cout << "generated " << o.count << " bodies in " << seconds << " s (" << o.count / seconds
            << " bodies/s, including loading the assets)\n";
  if (o.vts)
    writeCommonGroundTruth (bodies, template_rest);
  if (!o.grid.empty ())
  {
    layoutGrid (bodies.scene, o.columns);
    SceneOptions scene;
    scene.width = 220 * std::min (o.columns, o.count);
    scene.height = 380 * ((o.count + o.columns - 1) / o.columns);
    renderScenePng (bodies.scene, {}, scene, o.grid);
    std::cout << "grid: " << o.grid << "\n";
  }
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App app{"Generates random MakeHuman bodies (shape and pose), optionally remeshed with each vertex's template "
               "anchor, ground truth and body-part labels; or builds the synthetic training set a configuration names.",
               "sgsoft_synth"};
  BodyOptions o;
  o.makehuman = SGSOFT_DEFAULT_MAKEHUMAN_DIR;
  std::string training_set, cache;
  auto* out_option = app.add_option ("--out", o.out, "Write DIR/human_NNNN.off and .json (and .anchors, .labels, .vts)");
  app.add_option ("--makehuman", o.makehuman, "MakeHuman data folder")->capture_default_str ();
  app.add_option ("--count", o.count, "Bodies")->capture_default_str ()->check (CLI::PositiveNumber);
  app.add_option ("--seed", o.seed, "Random seed")->capture_default_str ();
  app.add_flag ("--rest", o.rest, "Rest pose instead of random poses");
  app.add_option ("--variety", o.variety,
                  "Distribution of shapes and poses: wide (full slider ranges; standing, walking, sitting, crouching, "
                  "bending, arms crossed, dance-like and BVH poses) or narrow (the shipped models' training bodies)")
      ->check (CLI::IsMember ({"wide", "narrow"}))
      ->capture_default_str ();
  app.add_option ("--remesh", o.remesh, "Isotropic remeshing edge length, in units of sqrt(area) (x a random 0.9-1.1)");
  app.add_option ("--grid", o.grid, "Render all bodies into one PNG (needs a display: xvfb-run -a)");
  app.add_option ("--columns", o.columns, "Columns of the grid")->capture_default_str ()->check (CLI::PositiveNumber);
  app.add_option ("--points", o.points,
                  "Resample each body (after --remesh) into a point cloud of this many points, written as "
                  "human_NNNN.ply with its anchors and labels")
      ->check (CLI::PositiveNumber);
  app.add_flag ("--vts", o.vts,
                "With --remesh or --points: FAUST-style ground truth over the template vertices every body keeps "
                "(.vts, and .sym.vts for the mirror images; sgsoft_eval --dataset DIR reads them)");
  app.add_option ("--bvh", o.bvh, "Pose every body with the first frame of this BVH file");
  auto* set_option = app.add_option ("--training-set", training_set,
                                     "Build (or complete) the synthetic training set of this configuration")
                         ->excludes (out_option);
  app.add_option ("--cache", cache, "With --training-set: cache folder for the network inputs")->needs (set_option);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    if (!training_set.empty ())
      return buildTrainingSet (training_set, cache);
    if (o.out.empty ())
      throw std::invalid_argument ("--out DIR or --training-set CONFIG.json is needed");
    generateBodies (o);
  });
}

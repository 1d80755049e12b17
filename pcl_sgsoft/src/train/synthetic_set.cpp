#include <pcl_sgsoft/train/synthetic_set.h>
#include <pcl_sgsoft/atomic_file.h>

#include <pcl_sgsoft/eval/distance_cache.h>
#include <pcl_sgsoft/geodesics/geodesic_solver.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/synth/augmentation.h>
#include <pcl_sgsoft/synth/body_sampler.h>
#include <pcl_sgsoft/synth/human_template.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>
#include <pcl_sgsoft/train/input_cache.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>

namespace fs = std::filesystem;

namespace pcl {
namespace sgsoft {
namespace {

constexpr int kVariantKinds = 16;

/** Kinds saved as point clouds (PLY). */
bool
isCloudKind (int k)
{
  const int kind = k % kVariantKinds;
  return kind == 2 || kind == 5 || kind >= 14;
}

/** Isotropic Gaussian noise of \a sigma (absolute units) on every point, as a scanner adds. */
AnchoredSurface
withPointNoise (AnchoredSurface in, double sigma, std::mt19937_64& rng)
{
  std::normal_distribution<double> g (0.0, sigma);
  for (int i = 0; i < in.surface.numVertices (); ++i)
    in.surface.vertices.row (i) += Eigen::RowVector3d (g (rng), g (rng), g (rng));
  return in;
}

/** A set's bodies come from one distribution: the folder records it (sets built before it was
 * recorded are narrow) and refuses to be completed with another. */
void
checkSetVariety (const fs::path& dir, const std::string& variety)
{
  const fs::path record = dir / "body_variety";
  std::string recorded = "narrow";
  if (fs::exists (record))
    std::ifstream (record) >> recorded;
  else if (fs::exists (dir / "template.lookup") && variety != "narrow")
    recorded = "narrow (built before the variety was recorded)";
  else
  {
    // A new set: it records the variety it is built with.
    writeFileAtomically (record.string (), [&] (std::ostream& out) { out << variety << "\n"; });
    recorded = variety;
  }
  if (recorded != variety)
    throw std::runtime_error (dir.string () + ": this synthetic set holds " + recorded + " bodies, the configuration asks for " +
                              variety + " ones (use another set_dir)");
}

/** A virtual scan of \a body as an anchored cloud. */
AnchoredSurface
scanOf (const AnchoredSurface& body, std::mt19937_64& rng, const TrainingScanOptions& options = TrainingScanOptions ())
{
  const VirtualScan scan = randomTrainingScan (body.surface, rng, options);
  AnchoredSurface out;
  out.surface = scan.surface;
  for (int v : scan.source_vertex)
    out.anchors.push_back (body.anchors[static_cast<std::size_t> (v)]);
  return out;
}

AnchoredSurface
makeVariant (const AnchoredSurface& body, int k, std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> u (0.0, 1.0);
  const double scale = std::sqrt (totalArea (body.surface));
  auto remeshed = [&] (double lo, double hi) { return remeshIsotropic (body, lo + (hi - lo) * u (rng)); };
  auto decimated = [&] () { return decimate (body, static_cast<int> (4000 + 2500 * u (rng))); };
  auto cloudOf = [&] (const AnchoredSurface& mesh) {
    return withPointNoise (resampleToPointCloud (mesh, static_cast<int> (4000 + 2000 * u (rng)), rng),
                           0.008 * u (rng) * scale, rng);
  };
  switch (k % kVariantKinds)
  {
  case 0: return remeshed (0.015, 0.02);
  case 1: return decimated ();
  case 2: return cloudOf (body);
  case 3: return jitterVertices (cutByPlane (remeshed (0.015, 0.02), 0.6 + 0.3 * u (rng), rng), 0.006 * u (rng), rng);
  case 4: return jitterVertices (decimated (), 0.006 * u (rng), rng);
  case 5: return cloudOf (cutByPlane (body, 0.6 + 0.3 * u (rng), rng));
  case 6: return cutGeodesicBall (remeshed (0.015, 0.02), 0.08 + 0.08 * u (rng), rng);
  case 7: return remeshed (0.02, 0.025);
  case 8: return decimate (remeshed (0.011, 0.013), static_cast<int> (3500 + 2500 * u (rng)));
  case 9: return rotateAndScale (remeshed (0.015, 0.02), 0.1, rng);
  // Stretched triangles and uneven density (added after the first ten kinds, so sets built with
  // variants <= 10 keep their files).
  case 10:
  case 11:
  {
    // Named draws: the order of evaluation of function arguments is unspecified.
    const double edge = 0.015 + 0.007 * u (rng), stretch = 1.8 + 1.7 * u (rng), variation = 0.3 + 0.4 * u (rng);
    return remeshAnisotropic (body, edge, stretch, variation, rng);
  }
  // Density growing across the body with near-equilateral triangles, as in FAUST_a (added after
  // the first twelve kinds). Area ratio between the two ends 3-40, log-uniform. Between the first
  // and last tenths of the vertices along the best direction that gave 2.0-10.6 on the first five
  // bodies; the FAUST_a meshes measure 3.1-5.5 the same way (bench/triangulation_probe).
  case 12:
  case 13:
  {
    const double edge = 0.013 + 0.007 * u (rng), ratio = std::exp (std::log (3.0) + (std::log (40.0) - std::log (3.0)) * u (rng));
    return remeshGraded (body, edge, ratio, rng);
  }
  // What a depth sensor sees (added after the first fourteen kinds): one or two views.
  default: return scanOf (body, rng);
  }
}

void
writeAnchors (const std::string& path, const std::vector<int>& anchors)
{
  writeFileAtomically (path, [&] (std::ostream& out) {
    for (int a : anchors)
      out << a << "\n";
  });
}

std::vector<int>
readAnchors (const std::string& path)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open anchors");
  std::vector<int> a;
  for (int v; in >> v;)
    a.push_back (v);
  return a;
}

AnchoredShape
loadAnchoredShape (const SyntheticShapeFile& f, const ShapeInputOptions& input_options, const std::string& cache_dir)
{
  AnchoredShape s;
  s.name = f.name;
  const Surface surface = loadSurface (f.mesh_path);
  s.inputs = cachedShapeInputs (f.mesh_path, surface, input_options, cache_dir);
  s.anchor = readAnchors (f.anchors_path);
  if (static_cast<int> (s.anchor.size ()) != surface.numVertices ())
    throw std::runtime_error (f.anchors_path + ": " + std::to_string (s.anchor.size ()) + " anchors for " +
                              std::to_string (surface.numVertices ()) + " vertices (delete the shape to rebuild it)");
  return s;
}

} // namespace

std::string
variantKind (int k)
{
  static const char* kinds[kVariantKinds] = {
      "isotropic remeshing", "decimation", "noisy point cloud", "remeshing + plane cut + jitter", "decimation + jitter",
      "noisy partial point cloud (plane cut)", "remeshing + geodesic-ball cut", "coarse remeshing",
      "fine remeshing + decimation", "remeshing + rotation and anisotropic scaling",
      "anisotropic remeshing (stretched triangles, uneven density)", "anisotropic remeshing (stretched triangles, uneven density)",
      "graded remeshing (density growing across the body)", "graded remeshing (density growing across the body)",
      "virtual scan (one or two sensors)", "virtual scan (one or two sensors)"};
  return kinds[k % kVariantKinds];
}

std::vector<SyntheticShapeFile>
buildSyntheticSet (const SyntheticSetOptions& o, const ShapeInputOptions* input_options, const std::string& cache_dir)
{
  const fs::path dir (o.directory);
  fs::create_directories (dir / "shapes");
  auto assets = std::make_shared<const MakeHumanAssets> (o.makehuman_dir);
  const HumanGenerator generator (assets);
  const BodySampler sampler (bodyVarietyFromName (o.body_variety), o.makehuman_dir);
  checkSetVariety (dir, o.body_variety);
  if (!fs::exists (dir / "template.lookup"))
  {
    std::cerr << "template: MakeHuman rest body decimated to " << o.template_vertices << " vertices ...\n";
    saveHumanTemplate (dir.string (), buildHumanTemplate (generator, o.template_vertices));
  }
  const HumanTemplate tmpl = loadHumanTemplate (dir.string ());

  std::vector<SyntheticShapeFile> files;
  const int total_bodies = o.bodies + o.validation_bodies;
  const auto start = std::chrono::steady_clock::now ();
  int made = 0;
  for (int b = 0; b < total_bodies; ++b)
  {
    // Each body has its own seed, so any body can be (re)built without the others.
    std::mt19937_64 rng (o.seed * 1000003ull + static_cast<std::uint64_t> (b));
    const HumanShape shape = sampler.shape (rng);
    const HumanPose pose = sampler.pose (rng);
    bool have_body = false;
    AnchoredSurface body;
    for (int k = 0; k < o.variants + o.scan_variants; ++k)
    {
      // Variants, then the further scans (their own names and seeds, after every variant's).
      const bool further_scan = k >= o.variants;
      char name[64];
      std::snprintf (name, sizeof name, further_scan ? "body%04d_s%02d" : "body%04d_v%02d", b,
                     further_scan ? k - o.variants : k);
      const bool cloud = further_scan || isCloudKind (k);
      SyntheticShapeFile f;
      f.name = name;
      f.mesh_path = (dir / "shapes" / (std::string (name) + (cloud ? ".ply" : ".off"))).string ();
      f.anchors_path = (dir / "shapes" / (std::string (name) + ".anchors")).string ();
      f.validation = b >= o.bodies;
      // A variant that the pipeline cannot use (a cut that leaves pieces hanging on single
      // vertices, say) is drawn again with the next seed, at most three times.
      for (int attempt = 0; !fs::exists (f.anchors_path); ++attempt)
      {
        if (!have_body)
        {
          body = anchorToItself (generator.generate (shape, pose));
          have_body = true;
        }
        // Seeded by (set seed, body, variant, attempt) only, so a resumed build makes the same files.
        const std::uint64_t slot = further_scan ? 1000ull + static_cast<std::uint64_t> (k - o.variants)
                                                : static_cast<std::uint64_t> (k);
        std::mt19937_64 variant_rng (((o.seed * 1000003ull + static_cast<std::uint64_t> (b)) * 1000033ull + slot) * 31ull +
                                     static_cast<std::uint64_t> (attempt));
        try
        {
          AnchoredSurface v = further_scan ? scanOf (body, variant_rng, o.scans) : makeVariant (body, k, variant_rng);
          for (int& a : v.anchors) // body vertex -> template vertex
            a = tmpl.template_of_body[static_cast<std::size_t> (a)];
          if (cloud)
            savePly (f.mesh_path, v.surface);
          else
            saveOff (f.mesh_path, v.surface);
          Surface check = loadSurface (f.mesh_path);
          makeGeodesicSolver (check); // the variant must be usable, not only writable
          writeAnchors (f.anchors_path, v.anchors);
          ++made;
        }
        catch (const std::exception& e)
        {
          fs::remove (f.mesh_path);
          if (attempt >= 2)
            throw std::runtime_error (f.name + ": no usable variant in 3 tries (" + e.what () + ")");
          std::cerr << "\n  " << f.name << ": redrawn (" << e.what () << ")\n";
        }
      }
      if (input_options)
        cachedShapeInputs (f.mesh_path, loadSurface (f.mesh_path), *input_options, cache_dir);
      files.push_back (f);
    }
    const double elapsed = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    const double eta = elapsed / (b + 1) * (total_bodies - b - 1);
    std::cerr << "\r  synthetic set: body " << b + 1 << "/" << total_bodies << " (" << files.size () << " shapes, "
              << made << " new)  " << std::fixed << std::setprecision (0) << elapsed << " s, ETA " << eta << " s   "
              << std::defaultfloat << std::flush;
  }
  std::cerr << "\n";
  return files;
}

void
loadSyntheticSet (const SyntheticSetOptions& o, const ShapeInputOptions& input_options, const RegisteredSetOptions& common,
                  TrainingTemplate& t, std::vector<AnchoredShape>& shapes, std::vector<AnchoredShape>* validation,
                  bool with_training_shapes)
{
  const auto files = buildSyntheticSet (o, &input_options, common.cache_dir);
  const HumanTemplate h = loadHumanTemplate (o.directory);
  const std::string template_path = (fs::path (o.directory) / "template.off").string ();
  t.name = "MakeHuman template";
  t.surface = loadSurface (template_path);
  if (t.surface.numVertices () != static_cast<int> (h.body_vertex.size ()))
    throw std::runtime_error (template_path + ": the loader changed the template's vertices; rebuild the set");
  std::cerr << "template: all-pairs geodesics, field ...\n";
  t.geodesics = GeodesicDistanceCache (common.cache_dir).allPairs (template_path, t.surface);
  t.sqrt_area = std::sqrt (totalArea (t.surface));
  t.symmetry = h.symmetry;
  t.parts = h.parts;
  t.field = buildCorrespondenceField (t.surface, *t.geodesics, t.parts.labels, common.field);
  t.inputs = cachedShapeInputs (template_path, t.surface, input_options, common.cache_dir);
  shapes.clear ();
  if (validation)
    validation->clear ();
  for (const auto& f : files)
    if (f.validation ? validation != nullptr : with_training_shapes)
      (f.validation ? *validation : shapes).push_back (loadAnchoredShape (f, input_options, common.cache_dir));
}

std::vector<AnchoredShape>
loadSyntheticShapesOnto (const std::vector<SyntheticShapeFile>& files, const ShapeInputOptions& input_options,
                         const std::string& cache_dir, const std::vector<int>& template_map)
{
  std::vector<AnchoredShape> out;
  for (const auto& f : files)
  {
    if (f.validation)
      continue;
    AnchoredShape s = loadAnchoredShape (f, input_options, cache_dir);
    for (int& a : s.anchor)
      if (a >= 0)
      {
        if (a >= static_cast<int> (template_map.size ()))
          throw std::runtime_error (f.anchors_path + ": anchor " + std::to_string (a) + " is beyond the template map's " +
                                    std::to_string (template_map.size ()) + " entries");
        a = template_map[static_cast<std::size_t> (a)];
      }
    out.push_back (std::move (s));
  }
  return out;
}

} // namespace sgsoft
} // namespace pcl

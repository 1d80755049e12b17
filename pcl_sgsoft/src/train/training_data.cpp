#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/eval/distance_cache.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/synth/augmentation.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>
#include <pcl_sgsoft/train/input_cache.h>
#include <pcl_sgsoft/train/training_data.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace pcl {
namespace sgsoft {
namespace {

/** Where a variant of a training shape is cached, named \a label and keyed by the shape file and
 * \a tag (what made it), so a rerun reuses it. */
fs::path
variantBase (const std::string& mesh_path, const std::string& label, const std::string& tag, const std::string& cache_dir,
             std::uint64_t& key)
{
  key = hashFile (mesh_path);
  for (char c : tag)
    key = (key ^ static_cast<unsigned char> (c)) * 1099511628211ull;
  std::ostringstream name;
  name << fs::path (mesh_path).stem ().string () << '-' << label << '-' << std::hex << key;
  const fs::path base = fs::path (cache_dir.empty () ? fs::temp_directory_path ().string () : cache_dir) / "variants" / name.str ();
  fs::create_directories (base.parent_path ());
  return base;
}

/** A cached variant's anchors, or false when it is not cached yet. */
bool
readCachedAnchors (const std::string& shape, const std::string& anchors, std::vector<int>& original_vertex)
{
  original_vertex.clear ();
  if (!fs::exists (shape) || !fs::exists (anchors))
    return false;
  std::ifstream in (anchors);
  for (int a; in >> a;)
    original_vertex.push_back (a);
  return true;
}

/** Stores a variant: the anchors first, since a variant counts as cached only once its shape exists too. */
void
writeVariant (const std::string& shape, const std::string& anchors, const Surface& surface, const std::vector<int>& original_vertex)
{
  writeFileAtomically (anchors, [&] (std::ostream& out) {
    for (int a : original_vertex)
      out << a << "\n";
  });
  if (surface.isPointCloud ())
    savePly (shape, surface);
  else
    saveOff (shape, surface);
}

/** Variant \a k of a training shape: another triangulation, each vertex anchored to the
 * original vertex it was traced to. Kept as OFF + anchors in the cache. */
std::string
cachedVariant (const std::string& mesh_path, const Surface& surface, int k, const RegisteredSetOptions& o,
               std::vector<int>& original_vertex)
{
  std::uint64_t key = 0;
  const std::string tag = "variant-v1," + std::to_string (k) + "," + std::to_string (o.remesh_edge_min) + "," +
                          std::to_string (o.remesh_edge_max) + "," + std::to_string (o.decimate_keep_min) + "," +
                          std::to_string (o.decimate_keep_max);
  const fs::path base = variantBase (mesh_path, "v" + std::to_string (k), tag, o.cache_dir, key);
  const std::string off = base.string () + ".off", anchors = base.string () + ".anchors";
  if (readCachedAnchors (off, anchors, original_vertex))
    return off;
  std::mt19937_64 rng (key);
  std::uniform_real_distribution<double> u (0.0, 1.0);
  const AnchoredSurface start = anchorToItself (surface);
  // The first draw of each kind is the one earlier versions made, so cached variants stay valid.
  auto edge = [&] () { return o.remesh_edge_min + (o.remesh_edge_max - o.remesh_edge_min) * u (rng); };
  AnchoredSurface v;
  if (k % 3 == 0)
    v = remeshIsotropic (start, edge ());
  else if (k % 3 == 1)
    v = decimate (start, static_cast<int> (surface.numVertices () *
                                           (o.decimate_keep_min + (o.decimate_keep_max - o.decimate_keep_min) * u (rng))));
  else
  {
    const double e = edge (), stretch = 1.8 + 1.7 * u (rng), variation = 0.3 + 0.4 * u (rng);
    v = remeshAnisotropic (start, e, stretch, variation, rng);
  }
  writeVariant (off, anchors, v.surface, v.anchors);
  original_vertex = v.anchors;
  return off;
}

/** Scan \a k of a training shape (randomTrainingScan()): a point cloud, each point anchored to the
 * mesh vertex it came from. Kept as PLY + anchors in the cache. */
std::string
cachedScan (const std::string& mesh_path, const Surface& surface, int k, const RegisteredSetOptions& o,
            std::vector<int>& original_vertex)
{
  std::uint64_t key = 0;
  // Scans drawn without all-round sensors keep their first key (and their cached files).
  const std::string tag =
      "scan-v1," + std::to_string (k) + (o.scans.all_round > 0 ? ",all-round " + std::to_string (o.scans.all_round) : "");
  const fs::path base = variantBase (mesh_path, "scan" + std::to_string (k), tag, o.cache_dir, key);
  const std::string ply = base.string () + ".ply", anchors = base.string () + ".anchors";
  if (readCachedAnchors (ply, anchors, original_vertex))
    return ply;
  std::mt19937_64 rng (key);
  const VirtualScan scan = randomTrainingScan (surface, rng, o.scans);
  writeVariant (ply, anchors, scan.surface, scan.source_vertex);
  original_vertex = scan.source_vertex;
  return ply;
}

const BenchmarkShape&
findShape (const BenchmarkDataset& ds, const std::string& name)
{
  for (const auto& s : ds.shapes)
    if (s.name == name)
      return s;
  throw std::runtime_error (ds.root + ": no shape named " + name);
}

/** Test shapes of the benchmarks: FAUST subjects 8-9 (tr_reg_080..099, in any remeshing) and all of TOSCA. */
bool
isEvaluationOnly (const BenchmarkDataset& ds, const BenchmarkShape& shape)
{
  const bool faust_test = shape.name.rfind ("tr_reg_", 0) == 0 && !shape.training;
  return faust_test || ds.name.rfind ("TOSCA", 0) == 0;
}

} // namespace

void
loadRegisteredSet (const RegisteredSetOptions& o, const ShapeInputOptions& input_options, TrainingTemplate& tmpl,
                   std::vector<AnchoredShape>& shapes, const std::vector<std::string>& validation_names,
                   std::vector<AnchoredShape>* validation)
{
  const auto ds = BenchmarkDataset::open (o.dataset);
  const auto& t = findShape (ds, o.template_shape);
  for (const auto* names : {&o.shapes, &validation_names})
    for (const auto& name : *names)
      if (isEvaluationOnly (ds, findShape (ds, name)))
        throw std::runtime_error (name + " is a test shape: training never uses test shapes");
  if (isEvaluationOnly (ds, t))
    throw std::runtime_error (t.name + " is a test shape and cannot be the template");
  if (t.sym_gt_path.empty ())
    throw std::runtime_error (t.mesh_path + ": the template needs a .sym.vts file for its symmetry map");
  const auto start = std::chrono::steady_clock::now ();
  tmpl.name = t.name;
  tmpl.surface = loadSurface (t.mesh_path);
  std::cerr << "template " << t.name << ": geodesics, symmetry, parts, field ...\n";
  tmpl.geodesics = GeodesicDistanceCache (o.cache_dir).allPairs (t.mesh_path, tmpl.surface);
  tmpl.sqrt_area = std::sqrt (totalArea (tmpl.surface));
  const auto gt = readVts (t.gt_path), sym_gt = readVts (t.sym_gt_path);
  tmpl.symmetry = symmetryFromGroundTruth (*tmpl.geodesics, gt, sym_gt);
  tmpl.parts = symmetricGeodesicParts (*tmpl.geodesics, tmpl.symmetry, o.parts, o.midline_radius * tmpl.sqrt_area);
  tmpl.field = buildCorrespondenceField (tmpl.surface, *tmpl.geodesics, tmpl.parts.labels, o.field);
  tmpl.inputs = cachedShapeInputs (t.mesh_path, tmpl.surface, input_options, o.cache_dir);

  const auto anchorShapes = [&] (const std::vector<std::string>& names, std::vector<AnchoredShape>& out) {
    out.clear ();
    for (std::size_t i = 0; i < names.size (); ++i)
    {
      const auto& info = findShape (ds, names[i]);
      AnchoredShape s;
      s.name = info.name;
      const Surface surface = loadSurface (info.mesh_path);
      s.inputs = cachedShapeInputs (info.mesh_path, surface, input_options, o.cache_dir);
      // Line k of both .vts files names corresponding vertices.
      const auto shape_gt = readVts (info.gt_path);
      s.anchor.assign (static_cast<std::size_t> (surface.numVertices ()), -1);
      for (std::size_t k = 0; k < shape_gt.size () && k < gt.size (); ++k)
        if (shape_gt[k] >= 0 && shape_gt[k] < surface.numVertices ())
          s.anchor[static_cast<std::size_t> (shape_gt[k])] = gt[k];
      const std::vector<int> original_anchor = s.anchor;
      out.push_back (std::move (s));
      // Remeshed variants for training only; scans for validation too, so that it covers them.
      const int variants = &out == &shapes ? o.remeshed_variants : 0;
      for (int k = 0; k < variants + o.scan_variants; ++k)
      {
        AnchoredShape v;
        std::vector<int> original_vertex;
        const bool scan = k >= variants;
        const std::string path = scan ? cachedScan (info.mesh_path, surface, k - variants, o, original_vertex)
                                      : cachedVariant (info.mesh_path, surface, k, o, original_vertex);
        const Surface variant = loadSurface (path);
        if (static_cast<int> (original_vertex.size ()) != variant.numVertices ())
          throw std::runtime_error (path + ": anchors file does not match the shape (delete the cached variant)");
        v.name = info.name + (scan ? "-scan" + std::to_string (k - variants) : "-v" + std::to_string (k));
        v.inputs = cachedShapeInputs (path, variant, input_options, o.cache_dir);
        v.anchor.resize (original_vertex.size ());
        for (std::size_t i = 0; i < original_vertex.size (); ++i)
          v.anchor[i] = original_anchor[static_cast<std::size_t> (original_vertex[i])];
        out.push_back (std::move (v));
      }
      const double elapsed = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
      std::cerr << "\r  shape inputs " << i + 1 << "/" << names.size () << "  (" << std::fixed << std::setprecision (0)
                << elapsed << " s)" << std::defaultfloat << std::flush;
    }
    std::cerr << "\n";
  };
  anchorShapes (o.shapes, shapes);
  if (validation)
    anchorShapes (validation_names, *validation);
}

} // namespace sgsoft
} // namespace pcl

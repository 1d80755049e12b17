#include "../stopwatch.h"
#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/eval/distance_cache.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/mesh/working_proxy.h>
#include <pcl_sgsoft/registration/lifted_map.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace pcl {
namespace sgsoft {
namespace {


/** What the harness keeps per shape: the surface, its descriptors and their cost. */
struct ShapeData
{
  Surface surface;
  DescribedShape shape; // points at surface; its descriptors lifted from the proxy's when there is one
  /** Set above the working resolution (EvaluationOptions::working): the method saw this proxy, as
   * the apps' does, and maps are made between the proxies, then carried to every vertex. */
  std::shared_ptr<WorkingProxy> proxy;
  DescribedShape proxy_shape; // the proxy as the matcher sees it (with proxy)
  std::shared_ptr<WorkingProxy> own_proxy; // the shape as its own proxy, made when a proxied shape meets it
  std::function<DescriptorMatrix ()> mirrored;
  DescriptorMatrix mirrored_descriptors; // computed on first need
  double descriptor_seconds = 0.0;
  std::vector<int> gt, sym_gt;
};

/** The ground-truth lines a pair is scored on: those whose source vertex is there (a scanned
 * source has -1 on the lines of points its scan did not see). */
struct PairLines
{
  std::vector<int> source, target;
};

PairLines
seenLines (const ShapeData& src, const ShapeData& tgt)
{
  PairLines lines;
  for (std::size_t k = 0; k < src.gt.size () && k < tgt.gt.size (); ++k)
    if (src.gt[k] >= 0)
    {
      lines.source.push_back (src.gt[k]);
      lines.target.push_back (tgt.gt[k]);
    }
  return lines;
}

/** Error against the mirrored ground truth, and whether it beats the direct one, over the lines
 * the mirrored ground truth covers (all of them, except for derived ones: see BenchmarkShape). */
void
scoreFlip (const DistanceMatrix& distances, double sqrt_area, const std::vector<int>& map, const ShapeData& src,
           const ShapeData& tgt, PairResult& r)
{
  std::vector<int> source_gt, source_sym, target_gt;
  for (std::size_t k = 0; k < src.sym_gt.size () && k < src.gt.size (); ++k)
    if (src.sym_gt[k] >= 0 && src.gt[k] >= 0)
    {
      source_gt.push_back (src.gt[k]);
      source_sym.push_back (src.sym_gt[k]);
      target_gt.push_back (tgt.gt[k]);
    }
  if (source_gt.empty ())
    return;
  r.sym_mean_error = mean (geodesicErrors (distances, sqrt_area, map, source_sym, target_gt));
  r.flipped = r.sym_mean_error < mean (geodesicErrors (distances, sqrt_area, map, source_gt, target_gt));
}

int
basisSizeFor (const DenseMapOptions& o)
{
  return o.refine ? o.zoomout.final_size : 0;
}

/** The surface turned by a uniformly random rotation (a random unit quaternion). */
Surface
randomlyRotated (const Surface& s, std::uint64_t seed)
{
  std::mt19937_64 rng (seed);
  std::normal_distribution<double> normal;
  const Eigen::Quaterniond q = Eigen::Quaterniond (normal (rng), normal (rng), normal (rng), normal (rng)).normalized ();
  Surface out = s;
  out.vertices = s.vertices * q.toRotationMatrix ().transpose ();
  return out;
}

std::string
formatEta (double seconds)
{
  std::ostringstream s;
  const long t = std::lround (seconds);
  s << t / 60 << "m" << std::setw (2) << std::setfill ('0') << t % 60 << "s";
  return s.str ();
}

} // namespace

VirtualScan
benchmarkScan (const Surface& shape, const std::string& name, int views, double heading_degrees)
{
  VirtualScanOptions o;
  o.seed = std::hash<std::string> () (name);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd (heading_degrees * M_PI / 180.0, Eigen::Vector3d::UnitY ()).toRotationMatrix ();
  std::vector<Eigen::Vector3d> directions = aroundTheBody (views);
  for (Eigen::Vector3d& d : directions)
    d = turn * d;
  return virtualScanFrom (shape, directions, o);
}

void
writeMap (const std::string& path, const std::vector<int>& map)
{
  writeFileAtomically (path, [&] (std::ostream& out) {
    for (int t : map)
      out << t << '\n';
  });
}

std::vector<int>
readMap (const std::string& path)
{
  const auto values = readIntegerFile (path, "map file");
  for (std::size_t i = 0; i < values.size (); ++i)
    if (values[i] < -1 || values[i] > std::numeric_limits<int>::max ())
      throw std::runtime_error (path + ": line " + std::to_string (i + 1) + " holds " + std::to_string (values[i]) +
                                ", not a vertex index (or -1 for an unmatched vertex)");
  return std::vector<int> (values.begin (), values.end ());
}

namespace {

/** The pairs \a options select, in a stable order. */
std::vector<ShapePair>
selectedPairs (const BenchmarkDataset& dataset, const EvaluationOptions& options)
{
  std::vector<ShapePair> pairs = options.training_split ? dataset.trainingPairs () : dataset.testPairs ();
  // Keeps the pairs whose source shape has its \a field among \a wanted (all when none are wanted).
  const auto keepSourcesWith = [&] (const std::vector<std::string>& wanted, std::string BenchmarkShape::*field) {
    if (wanted.empty ())
      return;
    const auto unwanted = [&] (const ShapePair& p) {
      const std::string& value = dataset.shapes[static_cast<std::size_t> (p.source)].*field;
      return std::find (wanted.begin (), wanted.end (), value) == wanted.end ();
    };
    pairs.erase (std::remove_if (pairs.begin (), pairs.end (), unwanted), pairs.end ());
  };
  for (const auto& name : options.sources)
    if (std::none_of (dataset.shapes.begin (), dataset.shapes.end (), [&] (const BenchmarkShape& s) { return s.name == name; }))
      throw std::runtime_error (dataset.root + ": no shape named " + name + " (--sources)");
  keepSourcesWith (options.classes, &BenchmarkShape::shape_class);
  keepSourcesWith (options.sources, &BenchmarkShape::name);
  pairs = evenlySpacedPairs (pairs, options.max_pairs);
  if (pairs.empty ())
    throw std::runtime_error (dataset.root + ": no pairs to evaluate with these options");
  return pairs;
}

/** Pair indices with pairs sharing a target together, so each all-pairs matrix is loaded once. */
std::vector<std::size_t>
orderByTarget (const std::vector<ShapePair>& pairs)
{
  std::vector<std::size_t> order (pairs.size ());
  for (std::size_t i = 0; i < order.size (); ++i)
    order[i] = i;
  std::stable_sort (order.begin (), order.end (),
                    [&] (std::size_t a, std::size_t b) { return pairs[a].target < pairs[b].target; });
  return order;
}

/** The partial mode's scan of shape \a name (benchmarkScan()), as one cloud, with its ground truth
 * carried over: line k names the scan point of the shape's vertex gt[k] (its first return), or -1. */
void
replaceByScan (ShapeData& d, int views, double heading_degrees, const std::string& name)
{
  VirtualScan scan = benchmarkScan (d.surface, name, views, heading_degrees);
  const std::vector<int>& source_vertex = scan.source_vertex;
  std::vector<int> point_of (static_cast<std::size_t> (d.surface.numVertices ()), -1);
  for (std::size_t i = source_vertex.size (); i-- > 0;)
    point_of[static_cast<std::size_t> (source_vertex[i])] = static_cast<int> (i);
  auto carried = [&] (std::vector<int>& gt) {
    for (int& v : gt)
      v = v >= 0 && v < static_cast<int> (point_of.size ()) ? point_of[static_cast<std::size_t> (v)] : -1;
  };
  carried (d.gt);
  carried (d.sym_gt);
  d.surface = std::move (scan.surface);
}

/** Each shape loaded and described once, on first use: whole, and (in the partial mode, for
 * its role as a source) scanned. */
class ShapeStore
{
public:
  ShapeStore (const DescriptorMethod& method, const BenchmarkDataset& dataset, const EvaluationOptions& options)
    : method_ (method), dataset_ (dataset), options_ (options)
  {}

  /** The shape as a target (always whole). */
  ShapeData&
  operator[] (int index)
  {
    return stored (shapes_, index, false);
  }

  /** The shape as a source: scanned in the partial mode, else whole. */
  ShapeData&
  source (int index)
  {
    return options_.partial_views > 0 ? stored (scans_, index, true) : stored (shapes_, index, false);
  }

private:
  ShapeData&
  stored (std::map<int, ShapeData>& shapes, int index, bool scanned)
  {
    auto it = shapes.find (index);
    if (it != shapes.end ())
      return it->second;
    ShapeData& d = shapes.emplace (index, load (dataset_.shapes[static_cast<std::size_t> (index)], scanned)).first->second;
    d.shape.surface = &d.surface; // the map's nodes do not move
    if (d.proxy)
      d.proxy_shape.surface = &d.proxy->surface;
    return d;
  }

  ShapeData
  load (const BenchmarkShape& info, bool scanned) const
  {
    ShapeData d;
    d.surface = loadSurface (info.mesh_path);
    d.gt = readVts (info.gt_path);
    d.sym_gt = info.sym_gt_path.empty () ? info.derived_sym_gt : readVts (info.sym_gt_path);
    if (scanned)
      replaceByScan (d, options_.partial_views, options_.scan_heading_degrees, info.name);
    if (options_.random_rotation_seed != 0)
      d.surface = randomlyRotated (d.surface, options_.random_rotation_seed ^ std::hash<std::string> () (info.name));
    const auto start = Clock::now ();
    if (needsWorkingProxy (d.surface, options_.working))
      d.proxy = std::make_shared<WorkingProxy> (buildWorkingProxy (d.surface, options_.working));
    const Surface& described = d.proxy ? d.proxy->surface : d.surface;
    ShapeDescription description = method_.describe (described, basisSizeFor (options_.map));
    if (description.descriptors.rows () != described.numVertices ())
      throw std::runtime_error (method_.name () + " returned " + std::to_string (description.descriptors.rows ()) +
                                " descriptors for " + info.mesh_path + " with " +
                                std::to_string (described.numVertices ()) + " vertices");
    DescribedShape& level = d.proxy ? d.proxy_shape : d.shape;
    level.descriptors = std::move (description.descriptors);
    level.basis = std::move (description.basis);
    if (d.proxy)
      d.shape.descriptors = liftRows (*d.proxy, d.proxy_shape.descriptors, method_.metric () == DescriptorMetric::Cosine);
    d.mirrored = std::move (description.mirrored);
    d.descriptor_seconds = secondsSince (start);
    return d;
  }

  const DescriptorMethod& method_;
  const BenchmarkDataset& dataset_;
  const EvaluationOptions& options_;
  std::map<int, ShapeData> shapes_, scans_;
};

/** The mirrored descriptors of \a src, computed once however many pairs ask. */
MirroredDescriptors
cachedMirror (ShapeData& src)
{
  if (!src.mirrored)
    return {};
  return [&src] {
    if (src.mirrored_descriptors.rows () == 0)
      src.mirrored_descriptors = src.mirrored ();
    return src.mirrored_descriptors;
  };
}

/** The shape as the matcher sees it in a pair: its proxy when either shape has one. */
const DescribedShape&
matchingLevel (const ShapeData& d, bool through_proxies)
{
  return through_proxies && d.proxy ? d.proxy_shape : d.shape;
}

/** \a d seen through its proxy, or through itself as its own proxy. */
LiftedShape
lifted (ShapeData& d)
{
  if (!d.proxy && !d.own_proxy)
    d.own_proxy = std::make_shared<WorkingProxy> (identityProxy (d.surface));
  return {d.proxy ? d.proxy.get () : d.own_proxy.get (), d.shape.descriptors, &d.surface};
}

/** The dense map of a pair, as the apps make it: between the proxies when either shape has one,
 * then every map carried to every vertex (a refined or decided map followed by position, the raw
 * map by a descriptor search from coarse to fine). */
DenseMap
pairMap (ShapeData& src, ShapeData& tgt, const DenseMapOptions& o)
{
  const bool through_proxies = src.proxy || tgt.proxy;
  DenseMap map = denseMap (matchingLevel (src, through_proxies), matchingLevel (tgt, through_proxies), o, cachedMirror (src));
  if (!through_proxies)
    return map;
  const LiftedShape a = lifted (src), b = lifted (tgt);
  const auto follow = [&] (const std::vector<int>& m) { return liftedDenseMap (a, b, m, o); };
  map.source_to_target = follow (map.source_to_target);
  map.raw = liftedMap (a, b, map.raw).index;
  for (auto& other : map.others)
    other = follow (other);
  if (map.repaired)
    map.unrepaired = follow (map.unrepaired);
  for (auto& w : map.weighed)
    w.map = follow (w.map);
  return map;
}

/** PairResult::facing_away of \a map over \a lines, with the target's vertex normals. */
double
facingAway (const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& normals, const std::vector<int>& map,
            const PairLines& lines)
{
  if (normals.rows () == 0 || lines.source.empty ())
    return -1.0;
  long away = 0;
  for (std::size_t k = 0; k < lines.source.size (); ++k)
  {
    const int matched = map[static_cast<std::size_t> (lines.source[k])];
    if (matched >= 0 && normals.row (matched).dot (normals.row (lines.target[k])) < 0.0)
      ++away;
  }
  return static_cast<double> (away) / static_cast<double> (lines.source.size ());
}

/** The error of each candidate of the left-right decision, in MapChoice order. */
std::vector<double>
candidateErrors (const DenseMap& map, const DistanceMatrix& distances, double sqrt_area, const PairLines& lines)
{
  std::vector<double> out;
  auto other = map.others.begin ();
  for (int c = 0; c < 3; ++c)
  {
    const auto& decided = map.repaired ? map.unrepaired : map.source_to_target;
    const auto& candidate = c == static_cast<int> (map.choice) ? decided : *other++;
    out.push_back (mean (geodesicErrors (distances, sqrt_area, candidate, lines.source, lines.target)));
  }
  return out;
}

void
printProgress (const PairResult& r, const std::string& method, bool refined, std::size_t done, std::size_t total,
               double elapsed)
{
  std::ostringstream line;
  line << "[" << done << "/" << total << "] " << method << " " << r.source << " -> " << r.target << "  error x100 "
       << std::fixed << std::setprecision (2) << 100.0 * r.mean_error;
  if (refined)
    line << "  raw " << 100.0 * r.raw_mean_error;
  line << (r.second_kept ? "  (second model's map)" : "") << (r.choice == MapChoice::Mirrored ? "  (mirror chosen)" : "")
       << (r.choice == MapChoice::Combined ? "  (combined chosen)" : "") << (r.repaired ? "  (repaired)" : "") << (r.flipped ? "  (flipped)" : "") << "  ETA "
       << formatEta (elapsed / static_cast<double> (done) * static_cast<double> (total - done));
  std::cerr << line.str () << "\n";
}

/** Means, medians, curve, flip rate and timing over the pairs. */
void
summarise (DatasetResult& result, const std::vector<double>& errors, const std::vector<double>& raw_errors)
{
  result.mean_error = mean (errors);
  result.median_error = median (errors);
  result.raw_mean_error = mean (raw_errors);
  result.raw_median_error = median (raw_errors);
  result.curve = errorCurve (errors, result.thresholds);
  std::vector<double> seconds;
  int flipped = 0, with_sym = 0;
  for (const auto& r : result.pairs)
  {
    seconds.push_back (r.seconds);
    result.mirrored_pairs += r.choice == MapChoice::Mirrored ? 1 : 0;
    result.combined_pairs += r.choice == MapChoice::Combined ? 1 : 0;
    result.repaired_pairs += r.repaired ? 1 : 0;
    result.second_kept_pairs += r.second_kept ? 1 : 0;
    if (r.sym_mean_error >= 0)
    {
      ++with_sym;
      flipped += r.flipped ? 1 : 0;
    }
  }
  result.flip_rate = with_sym > 0 ? static_cast<double> (flipped) / with_sym : -1.0;
  result.median_seconds = median (seconds);
  result.mean_seconds = mean (seconds);
}

} // namespace

DatasetResult
evaluate (const DescriptorMethod& method, const BenchmarkDataset& dataset, const EvaluationOptions& options)
{
  const std::vector<ShapePair> pairs = selectedPairs (dataset, options);
  if (!options.save_maps_dir.empty ())
    fs::create_directories (options.save_maps_dir);
  DatasetResult result;
  result.method = method.name () + (options.second_method ? " (two model files, the less distorted map)" : "");
  result.dataset = dataset.name;
  if (options.partial_views > 0)
  {
    std::ostringstream heading;
    heading << options.scan_heading_degrees;
    result.dataset += " (" + std::to_string (options.partial_views) + "-view scans" +
                      (options.scan_heading_degrees != 0.0 ? ", heading " + heading.str () : std::string ()) + ")";
  }
  result.thresholds = defaultCurveThresholds ();
  result.pairs.resize (pairs.size ());

  const GeodesicDistanceCache cache (options.cache_dir);
  ShapeStore shapes (method, dataset, options);
  DenseMapOptions map_options = options.map;
  map_options.metric = method.metric ();
  map_options.whole_raw_map = true; // every report gives the raw maps' figures too
  std::unique_ptr<ShapeStore> second_shapes;
  if (options.second_method)
  {
    if (options.second_method->metric () != method.metric () || !map_options.refine)
      throw std::invalid_argument ("evaluate: a second method needs the first one's metric and refined maps (the anchor check)");
    second_shapes = std::make_unique<ShapeStore> (*options.second_method, dataset, options);
    map_options = withAnchorCheck (map_options);
  }
  std::vector<double> all_errors, all_raw_errors;
  int current_target = -1;
  std::shared_ptr<const DistanceMatrix> target_distances;
  double target_sqrt_area = 1.0;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> target_normals;
  const auto run_start = Clock::now ();
  std::size_t done = 0;
  for (std::size_t i : orderByTarget (pairs))
  {
    const ShapePair& p = pairs[i];
    const auto& tgt_info = dataset.shapes[static_cast<std::size_t> (p.target)];
    ShapeData& src = shapes.source (p.source);
    ShapeData& tgt = shapes[p.target];
    if (p.target != current_target)
    {
      target_distances = cache.allPairs (tgt_info.mesh_path, tgt.surface, [&] (int d, int n) {
        if (options.progress && d == n)
          std::cerr << "  geodesics of " << tgt_info.name << ": " << n << " sources solved\n";
      });
      target_sqrt_area = std::sqrt (totalArea (tgt.surface));
      target_normals = tgt.surface.isPointCloud () ? decltype (target_normals) () : vertexNormals (tgt.surface);
      current_target = p.target;
    }
    const auto match_start = Clock::now ();
    DenseMap map = pairMap (src, tgt, map_options);
    PairResult& r = result.pairs[i];
    double descriptor_seconds = src.descriptor_seconds + tgt.descriptor_seconds;
    if (second_shapes)
    {
      ShapeData& src2 = second_shapes->source (p.source);
      ShapeData& tgt2 = (*second_shapes)[p.target];
      descriptor_seconds += src2.descriptor_seconds + tgt2.descriptor_seconds;
      DenseMap map2 = pairMap (src2, tgt2, map_options);
      r.second_kept = map2.distortion < map.distortion;
      if (r.second_kept)
        map = std::move (map2);
    }
    r.source = dataset.shapes[static_cast<std::size_t> (p.source)].name;
    r.target = tgt_info.name;
    r.seconds = descriptor_seconds + secondsSince (match_start);
    const PairLines lines = seenLines (src, tgt);
    const auto errors = geodesicErrors (*target_distances, target_sqrt_area, map.source_to_target, lines.source, lines.target);
    const auto raw_errors = geodesicErrors (*target_distances, target_sqrt_area, map.raw, lines.source, lines.target);
    r.points = static_cast<int> (lines.source.size ());
    r.mean_error = mean (errors);
    r.raw_mean_error = mean (raw_errors);
    all_errors.insert (all_errors.end (), errors.begin (), errors.end ());
    all_raw_errors.insert (all_raw_errors.end (), raw_errors.begin (), raw_errors.end ());
    r.orientation = map.orientation;
    r.direct_orientation = map.direct_orientation;
    r.tried_alternative = map.tried_alternative;
    r.choice = map.choice;
    r.candidate_orientations = map.candidate_orientations;
    if (map.tried_alternative)
      r.candidate_mean_errors = candidateErrors (map, *target_distances, target_sqrt_area, lines);
    r.facing_away = facingAway (target_normals, map.source_to_target, lines);
    r.repaired = map.repaired;
    if (map.repaired)
      r.unrepaired_mean_error = mean (geodesicErrors (*target_distances, target_sqrt_area, map.unrepaired, lines.source, lines.target));
    for (const auto& w : map.weighed)
      r.weighed.push_back ({mean (geodesicErrors (*target_distances, target_sqrt_area, w.map, lines.source, lines.target)),
                            w.distortion, w.orientation});
    if (map.consistency_checked)
    {
      r.distortion_before = map.distortion_before;
      r.distortion = map.distortion;
    }
    if (!src.sym_gt.empty ())
      scoreFlip (*target_distances, target_sqrt_area, map.source_to_target, src, tgt, r);
    if (!options.save_maps_dir.empty ())
      writeMap ((fs::path (options.save_maps_dir) / (r.source + "__" + r.target + ".map")).string (),
                map.source_to_target);
    ++done;
    if (options.progress)
      printProgress (r, method.name (), options.map.refine, done, pairs.size (), secondsSince (run_start));
  }
  summarise (result, all_errors, all_raw_errors);
  return result;
}

} // namespace sgsoft
} // namespace pcl

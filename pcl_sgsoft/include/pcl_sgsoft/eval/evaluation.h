/**
 * \file evaluation.h
 * \brief The benchmark protocol: descriptors per shape, nearest neighbours per pair, geodesic error.
 */
#pragma once

#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/descriptor_method.h>
#include <pcl_sgsoft/mesh/working_proxy.h>
#include <pcl_sgsoft/registration/dense_map.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief How a benchmark run is set up. */
struct EvaluationOptions
{
  int max_pairs = 0;                ///< evenly spaced subset of this many pairs; 0 = all
  bool training_split = false;      ///< evaluate on training pairs (for tuning baselines), never on test
  std::vector<std::string> classes; ///< restrict to these shape classes (empty = all)
  std::vector<std::string> sources; ///< restrict to pairs whose source is one of these shapes (empty = all)
  std::string save_maps_dir;        ///< write SRC__TGT.map files here when not empty
  std::string cache_dir;            ///< geodesic cache; empty = no disk cache
  bool progress = true;             ///< progress lines on stderr
  /** When not 0: every shape is turned by its own random rotation (seeded by this value and the
   * shape's name) before the method sees it, to measure dependence on orientation. */
  std::uint64_t random_rotation_seed = 0;
  /** When not 0: every source shape is replaced by what a depth sensor sees of it from this many
   * views around its vertical (+y) axis, merged into one point cloud (virtualScan() with its
   * default rays and noise, aroundTheBody() directions, seeded by the shape's name); targets stay
   * whole. The error covers the ground-truth points the scan saw. */
  int partial_views = 0;
  /** The partial mode's views all turned by this many degrees about the vertical (+y) axis: 0
   * looks from the front first (aroundTheBody()); 90, 180 and 270 give other scans of the same
   * shapes, which a validation run needs when a handful of front scans is too few to rank models. */
  double scan_heading_degrees = 0.0;
  /** Shapes above this many vertices are described through a working proxy and matched through
   * it, as the apps do (a one-view scan has 7,000-13,000 points, four merged views 30,000-50,000);
   * vertices = 0 describes every shape as it is. */
  WorkingResolutionOptions working;
  /** What follows the nearest neighbours. Here the default is the plain map (no refinement, no
   * left-right decision); the left-right decision is made only for methods that describe
   * mirror images (see ShapeDescription::mirrored). */
  DenseMapOptions map = plainMapOptions ();
  /** When set: every pair is also mapped with this method's descriptors (another model file), and
   * whichever of the two maps keeps the anchors' distances better (the anchor check's
   * DenseMap::distortion, map_consistency.h) is scored. The check runs on both maps; it repairs
   * them only when map.consistency asks for it. Two models trained differently fail on different
   * one-view scans, and a wrong map distorts distances more. */
  std::shared_ptr<const DescriptorMethod> second_method;
  static DenseMapOptions
  plainMapOptions ()
  {
    DenseMapOptions o;
    o.refine = false;
    return o;
  }
};

/** \brief One evaluated pair. */
struct PairResult
{
  std::string source, target;
  double mean_error = 0.0;     ///< in units of sqrt(target area)
  double sym_mean_error = -1;  ///< against the mirrored ground truth; -1 when there is none
  bool flipped = false;        ///< closer to the mirrored ground truth than to the direct one
  double raw_mean_error = 0.0; ///< of the nearest-neighbour map, before refinement and decision
  int points = 0;              ///< ground-truth points scored (in the partial mode: those the scan saw)
  double orientation = 0.0;    ///< mapOrientation() score of the map (0 when not computed)
  double direct_orientation = 0.0; ///< ... of the direct (refined descriptor) map, before the decision
  bool tried_alternative = false; ///< the left-right decision also made the mirrored and combined maps
  MapChoice choice = MapChoice::Direct; ///< ... and returned this one
  /** When tried: the error of each candidate (direct, mirrored, combined), for studying the decision. */
  std::vector<double> candidate_mean_errors;
  std::vector<double> candidate_orientations; ///< ... and orientation score (DenseMap::candidate_orientations)
  /** Fraction of the scored points whose match lies where the target's surface faces away from
   * the true point's (vertex normals at an angle above 90 degrees): a front matched onto a back;
   * -1 when the target has no faces. Left-right swaps keep it low, front-back confusions raise it. */
  double facing_away = -1;
  bool repaired = false;             ///< the anchor check replaced the decided map (DenseMap::repaired)
  double unrepaired_mean_error = -1; ///< ... whose error this was; -1 when not repaired
  double distortion_before = -1, distortion = -1; ///< the anchor check's distortions; -1 when not run
  /** The maps the anchor check weighed (the decided one first): error, distortion, orientation. */
  std::vector<std::array<double, 3>> weighed;
  bool second_kept = false;    ///< the second method's map was the less distorted (EvaluationOptions::second_method)
  double seconds = 0.0;        ///< descriptors of both shapes + matching (both methods' with a second one)
};

/** \brief All results of one method on one dataset. */
struct DatasetResult
{
  std::string method, dataset;
  std::vector<PairResult> pairs;
  double mean_error = 0.0;   ///< mean over all correspondences of all pairs (x1, not x100)
  double median_error = 0.0; ///< median over all correspondences
  double raw_mean_error = 0.0, raw_median_error = 0.0; ///< the same for the nearest-neighbour maps
  int mirrored_pairs = 0;    ///< pairs for which the left-right decision chose the mirrored map
  int combined_pairs = 0;    ///< ... or the region-by-region combination
  int repaired_pairs = 0;    ///< pairs whose map the anchor check repaired
  int second_kept_pairs = 0; ///< pairs whose second method's map was kept (EvaluationOptions::second_method)
  std::vector<double> thresholds, curve;
  double flip_rate = -1;     ///< fraction of pairs flipped; -1 without mirrored ground truth
  double median_seconds = 0.0, mean_seconds = 0.0;
};

/** \brief Runs \a method on the pairs of \a dataset chosen by \a options. */
DatasetResult
evaluate (const DescriptorMethod& method, const BenchmarkDataset& dataset, const EvaluationOptions& options);

/** \brief The scan that the partial mode (EvaluationOptions::partial_views) makes of the benchmark
 * shape \a name: virtualScanFrom() the aroundTheBody (\a views) directions, turned by
 * \a heading_degrees about the vertical (+y) axis, with the scanner's default rays and noise,
 * seeded by the name, so that every run, and every probe that studies those scans, sees the same
 * points. */
VirtualScan
benchmarkScan (const Surface& shape, const std::string& name, int views, double heading_degrees = 0.0);

/** \brief Writes a map file: one line per source vertex, the 0-based index of its target vertex. */
void
writeMap (const std::string& path, const std::vector<int>& map);

/** \brief Reads a map file written by writeMap(). */
std::vector<int>
readMap (const std::string& path);

} // namespace sgsoft
} // namespace pcl

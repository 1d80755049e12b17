// Two ways to register a pair of overlapping scans with pcl::registration, side by side:
//   SGSoft: SGSoftFeatureEstimation on both scans -> reciprocal descriptor matches
//           (CorrespondenceEstimationSGSoft) -> CorrespondenceRejectorSampleConsensus -> ICP
//   FPFH:   NormalEstimationOMP + FPFHEstimationOMP -> SampleConsensusPrerejective -> ICP
// (PCL's own pipeline, as in its "robust pose estimation" tutorial), SGSoft descriptors in that
// same pipeline in place of FPFH, and SGSoft with RANSAC's best motions checked on the whole scans
// (registerWithSGSoftVerified), and the better of SGSoft's and FPFH's results by the same check
// (betterOfTwo). All end in the same ICP: three point-to-point stages, then generalized ICP (icpPolish).
// Used by example_scan_registration and by bench/scan_registration.
#pragma once

#include "free_space.h"

#include <pcl_sgsoft/features/sgsoft_feature.h>
#include <pcl_sgsoft/registration/correspondence_estimation_sgsoft.h>

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/registration/correspondence_rejection_sample_consensus.h>
#include <pcl/registration/correspondence_rejection_median_distance.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/sample_consensus_prerejective.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <utility>

namespace scan_registration {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** Sizes of the pipelines, in the scene's length unit (metres for real scans). */
struct Scale
{
  float inlier_distance = 0.03f; ///< sample consensus: a correspondence within this is an inlier
  float icp_distance = 0.03f;    ///< ICP: pairs farther apart than this are ignored
  float normal_radius = 0.03f;   ///< FPFH: normal estimation radius
  float feature_radius = 0.10f;  ///< FPFH: histogram radius
  /** MotionCheck: a point within this of the other scan counts as laid onto it. A quarter of the
   * inlier distance: a motion that slides one scan a few millimetres along the other still brings
   * most points within the inlier distance, but fewer within this (chosen on training pairs,
   * docs/RESEARCH.md 2026-12-24). */
  float check_distance = 0.0075f;
};

/** A rigid motion that takes the source scan onto the target scan, and what it cost. */
struct Result
{
  Eigen::Matrix4f motion = Eigen::Matrix4f::Identity ();
  bool found = false;           ///< the coarse stage returned a motion
  std::size_t candidates = 0;   ///< correspondences the coarse stage started from
  pcl::Correspondences matches; ///< those correspondences (SGSoft's descriptor matches; empty for FPFH)
  std::size_t inliers = 0;      ///< of which it kept
  double seconds_features = 0;  ///< both scans' descriptors
  double seconds_coarse = 0;    ///< matching and sample consensus
  double seconds_icp = 0;
};

inline double
secondsSince (std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
}

/** A scan as registration is fed it: thinned by a voxel grid of \a leaf. */
inline Cloud::Ptr
thinned (const Cloud::Ptr& cloud, float leaf)
{
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud (cloud);
  grid.setLeafSize (leaf, leaf, leaf);
  auto out = pcl::make_shared<Cloud> ();
  grid.filter (*out);
  return out;
}

/** ICP of source onto target from \a start: point-to-point with pairs up to 4 and 2 times, then 1
 * times \a max_distance apart, so that a coarse motion a few degrees off is pulled in, then
 * generalized ICP (plane-to-plane) at \a max_distance, which stops the overlap of two one-sided
 * scans sliding along each other where point-to-point ICP settles 2-5 degrees off. In the
 * point-to-point stages pairs more than 3 times the median pair distance apart are dropped: two
 * scans that overlap by a third leave most points without a partner, and at 4 times the distance
 * those points pulled even the true motion 1-16 degrees away. */
inline Eigen::Matrix4f
icpPolish (const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& start, float max_distance)
{
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputSource (source);
  icp.setInputTarget (target);
  icp.setMaximumIterations (50);
  auto far_pairs = pcl::make_shared<pcl::registration::CorrespondenceRejectorMedianDistance> ();
  far_pairs->setMedianFactor (3.0);
  icp.addCorrespondenceRejector (far_pairs);
  Eigen::Matrix4f motion = start;
  Cloud aligned;
  for (const float factor : {4.0f, 2.0f, 1.0f})
  {
    icp.setMaxCorrespondenceDistance (factor * max_distance);
    icp.align (aligned, motion);
    motion = icp.getFinalTransformation ();
  }
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
  gicp.setInputSource (source);
  gicp.setInputTarget (target);
  gicp.setMaximumIterations (50);
  gicp.setMaxCorrespondenceDistance (max_distance);
  gicp.align (aligned, motion);
  return gicp.getFinalTransformation ();
}

using SGSoftFeatures = pcl::PointCloud<pcl::SGSoftSignature64>;

/** Both scans' SGSoft descriptors (their time goes to \a r). */
inline std::pair<SGSoftFeatures::Ptr, SGSoftFeatures::Ptr>
sgsoftFeatures (const Cloud::Ptr& source, const Cloud::Ptr& target, const pcl::sgsoft::SGSoftModel::ConstPtr& model,
                Result& r)
{
  const auto start = std::chrono::steady_clock::now ();
  pcl::SGSoftFeatureEstimation<pcl::PointXYZ> estimator;
  estimator.setModel (model);
  auto source_features = pcl::make_shared<SGSoftFeatures> (), target_features = pcl::make_shared<SGSoftFeatures> ();
  estimator.setInputCloud (source);
  estimator.compute (*source_features);
  estimator.setInputCloud (target);
  estimator.compute (*target_features);
  r.seconds_features = secondsSince (start);
  return {source_features, target_features};
}

/** Pairs of points whose descriptors are each other's nearest: both scans are partial, so only
 * pairs that choose each other are kept. */
inline pcl::Correspondences
reciprocalMatches (const Cloud::Ptr& source, const SGSoftFeatures::Ptr& source_features, const Cloud::Ptr& target,
                   const SGSoftFeatures::Ptr& target_features)
{
  pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZ, pcl::PointXYZ> matcher;
  matcher.setInputSource (source);
  matcher.setInputTarget (target);
  matcher.setSourceFeatures (source_features);
  matcher.setTargetFeatures (target_features);
  pcl::Correspondences matches;
  matcher.determineReciprocalCorrespondences (matches);
  return matches;
}

/** SGSoft descriptors, reciprocal nearest descriptors, RANSAC over them, ICP. */
inline Result
registerWithSGSoft (const Cloud::Ptr& source, const Cloud::Ptr& target, const pcl::sgsoft::SGSoftModel::ConstPtr& model,
                    const Scale& scale)
{
  Result r;
  const auto [source_features, target_features] = sgsoftFeatures (source, target, model, r);

  auto start = std::chrono::steady_clock::now ();
  const auto candidates = pcl::make_shared<pcl::Correspondences> (
      reciprocalMatches (source, source_features, target, target_features));
  r.candidates = candidates->size ();
  r.matches = *candidates;

  pcl::registration::CorrespondenceRejectorSampleConsensus<pcl::PointXYZ> ransac;
  ransac.setInputSource (source);
  ransac.setInputTarget (target);
  ransac.setInlierThreshold (scale.inlier_distance);
  ransac.setMaximumIterations (20000);
  ransac.setRefineModel (false);
  ransac.setInputCorrespondences (candidates);
  pcl::Correspondences inliers;
  ransac.getCorrespondences (inliers);
  r.inliers = inliers.size ();
  // The rejector returns its input unchanged when it found nothing.
  r.found = candidates->size () >= 3 && inliers.size () >= 3 && inliers.size () < candidates->size ();
  r.seconds_coarse = secondsSince (start);
  if (!r.found)
    return r;
  start = std::chrono::steady_clock::now ();
  r.motion = icpPolish (source, target, ransac.getBestTransformation (), scale.icp_distance);
  r.seconds_icp = secondsSince (start);
  return r;
}

/** Fraction of \a source's points that \a motion brings within \a distance of a target point. */
inline double
overlapFraction (const Cloud& source, const pcl::KdTreeFLANN<pcl::PointXYZ>& target_tree, const Eigen::Matrix4f& motion,
                 float distance)
{
  std::vector<int> index (1);
  std::vector<float> squared (1);
  std::size_t close = 0;
  for (const auto& p : source)
  {
    pcl::PointXYZ q;
    q.getVector3fMap () = motion.topLeftCorner<3, 3> () * p.getVector3fMap () + motion.topRightCorner<3, 1> ();
    close += target_tree.nearestKSearch (q, 1, index, squared) == 1 && squared[0] <= distance * distance;
  }
  return source.empty () ? 0.0 : static_cast<double> (close) / static_cast<double> (source.size ());
}

/** Where each scan was taken from, in its own frame (PCL keeps it in a cloud's sensor_origin_). */
struct Sensors
{
  Eigen::Vector3f source, target;
};

/** How well a finished motion lays one scan onto the other, for choosing among motions. */
class MotionCheck
{
public:
  /** Without \a sensors, by the overlap alone. */
  MotionCheck (const Cloud::Ptr& source, const Cloud::Ptr& target, const Scale& scale, const Sensors* sensors = nullptr)
    : source_ (source), target_ (target), scale_ (scale)
  {
    tree_.setInputCloud (target);
    if (sensors)
    {
      target_view_.emplace (*target, sensors->target, scale.inlier_distance);
      source_view_.emplace (*source, sensors->source, scale.inlier_distance);
    }
  }

  /** The fraction of source points \a motion brings within Scale::check_distance of the target, less,
   * when the sensors are known, the fraction of each scan it puts in the other's free space
   * (SensorDepth::violations, tolerance twice the inlier distance). Where two scans overlap
   * little, the overlap alone can prefer a motion that slides one a little along the other, since
   * that brings more points together; such a motion puts points where the other sensor saw
   * empty space. */
  double
  score (const Eigen::Matrix4f& motion) const
  {
    double s = overlapFraction (*source_, tree_, motion, scale_.check_distance);
    if (target_view_ && source_view_)
    {
      const float tolerance = 2.0f * scale_.inlier_distance;
      const Eigen::Matrix4f inverse = motion.inverse ();
      s -= target_view_->violations (*source_, motion, tolerance) + source_view_->violations (*target_, inverse, tolerance);
    }
    return s;
  }

private:
  Cloud::Ptr source_, target_;
  Scale scale_;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
  std::optional<SensorDepth> target_view_, source_view_;
};

/** A rigid motion and the candidate correspondences it explains. */
struct Hypothesis
{
  Eigen::Matrix4f motion;
  std::size_t inliers = 0;
};

/** RANSAC over \a candidates (three at a time, samples whose edge lengths disagree by more than
 * 10% skipped, as PCL's prerejective pipeline does): the \a keep hypotheses that explain the most
 * candidates within \a inlier_distance, distinct from each other. Seeded: the same pairs give the
 * same hypotheses. */
inline std::vector<Hypothesis>
bestHypotheses (const Cloud& source, const Cloud& target, const pcl::Correspondences& candidates, float inlier_distance,
                int iterations, std::size_t keep, std::uint64_t seed = 1)
{
  std::vector<Hypothesis> found;
  if (candidates.size () < 3)
    return found;
  std::mt19937_64 rng (seed);
  auto at = [] (const Cloud& c, int i) { return c[static_cast<std::size_t> (i)].getVector3fMap (); };
  for (int it = 0; it < iterations; ++it)
  {
    std::size_t pick[3];
    for (auto& k : pick)
      k = static_cast<std::size_t> (rng () % candidates.size ());
    if (pick[0] == pick[1] || pick[1] == pick[2] || pick[0] == pick[2])
      continue;
    Eigen::Matrix3f from, to;
    for (int k = 0; k < 3; ++k)
    {
      from.col (k) = at (source, candidates[pick[k]].index_query);
      to.col (k) = at (target, candidates[pick[k]].index_match);
    }
    bool similar = true;
    for (int k = 0; k < 3 && similar; ++k)
    {
      const float a = (from.col (k) - from.col ((k + 1) % 3)).norm (), b = (to.col (k) - to.col ((k + 1) % 3)).norm ();
      similar = std::min (a, b) >= 0.9f * std::max (a, b) && std::max (a, b) > inlier_distance;
    }
    if (!similar)
      continue;
    Hypothesis h;
    h.motion = Eigen::umeyama (from, to, false);
    for (const auto& c : candidates)
      h.inliers += (h.motion.topLeftCorner<3, 3> () * at (source, c.index_query) + h.motion.topRightCorner<3, 1> () -
                    at (target, c.index_match))
                       .squaredNorm () <= inlier_distance * inlier_distance;
    found.push_back (h);
  }
  std::sort (found.begin (), found.end (), [] (const Hypothesis& a, const Hypothesis& b) { return a.inliers > b.inliers; });
  std::vector<Hypothesis> distinct;
  for (const auto& h : found)
  {
    if (distinct.size () >= keep)
      break;
    const bool seen = std::any_of (distinct.begin (), distinct.end (), [&] (const Hypothesis& d) {
      const Eigen::Matrix3f r = h.motion.topLeftCorner<3, 3> () * d.motion.topLeftCorner<3, 3> ().transpose ();
      return Eigen::AngleAxisf (r).angle () < 0.05f &&
             (h.motion.topRightCorner<3, 1> () - d.motion.topRightCorner<3, 1> ()).norm () < 2.0f * inlier_distance;
    });
    if (!seen)
      distinct.push_back (h);
  }
  return distinct;
}

/** SGSoft descriptors and reciprocal matches as registerWithSGSoft(), but RANSAC's best
 * hypotheses are checked on the whole scans: each of the \a verify best is polished by ICP, and the
 * one with the best MotionCheck score wins (with \a sensors, free space counts against it). A wrong
 * motion can explain as many descriptor matches as the right one (a body has two arms); it
 * rarely lays as much of one scan onto the other. \a polished_hypotheses, when given, receives
 * every polished hypothesis, best RANSAC hypothesis first (for studying the choice). */
inline Result
registerWithSGSoftVerified (const Cloud::Ptr& source, const Cloud::Ptr& target, const pcl::sgsoft::SGSoftModel::ConstPtr& model,
                            const Scale& scale, std::size_t verify = 10, const Sensors* sensors = nullptr,
                            std::vector<Eigen::Matrix4f>* polished_hypotheses = nullptr)
{
  Result r;
  const auto [source_features, target_features] = sgsoftFeatures (source, target, model, r);
  auto start = std::chrono::steady_clock::now ();
  const pcl::Correspondences candidates = reciprocalMatches (source, source_features, target, target_features);
  r.candidates = candidates.size ();
  r.matches = candidates;
  const std::vector<Hypothesis> hypotheses = bestHypotheses (*source, *target, candidates, scale.inlier_distance, 20000, verify);
  r.seconds_coarse = secondsSince (start);
  if (hypotheses.empty ())
    return r;
  start = std::chrono::steady_clock::now ();
  const MotionCheck check (source, target, scale, sensors);
  double best = -std::numeric_limits<double>::infinity ();
  for (const auto& h : hypotheses)
  {
    const Eigen::Matrix4f polished = icpPolish (source, target, h.motion, scale.icp_distance);
    if (polished_hypotheses)
      polished_hypotheses->push_back (polished);
    const double score = check.score (polished);
    if (score > best)
    {
      best = score;
      r.motion = polished;
      r.inliers = h.inliers;
    }
  }
  r.found = true;
  r.seconds_icp = secondsSince (start);
  return r;
}

/** Normals oriented towards the sensor (a scan knows where it was taken from). */
inline pcl::PointCloud<pcl::Normal>::Ptr
sensorNormals (const Cloud::Ptr& cloud, const Eigen::Vector3f& sensor, float radius)
{
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud (cloud);
  ne.setRadiusSearch (radius);
  ne.setViewPoint (sensor.x (), sensor.y (), sensor.z ());
  auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>> ();
  ne.compute (*normals);
  return normals;
}

/** SampleConsensusPrerejective (PCL's tutorial settings: 3 samples, each among the 5 most
 * similar features, polygon prerejection at 0.9, 25% inliers), then ICP. */
template <typename Feature>
void
prerejectiveThenIcp (const Cloud::Ptr& source, const typename pcl::PointCloud<Feature>::Ptr& source_features,
                     const Cloud::Ptr& target, const typename pcl::PointCloud<Feature>::Ptr& target_features,
                     const Scale& scale, Result& r)
{
  auto start = std::chrono::steady_clock::now ();
  pcl::SampleConsensusPrerejective<pcl::PointXYZ, pcl::PointXYZ, Feature> align;
  align.setInputSource (source);
  align.setSourceFeatures (source_features);
  align.setInputTarget (target);
  align.setTargetFeatures (target_features);
  align.setMaximumIterations (20000);
  align.setNumberOfSamples (3);
  align.setCorrespondenceRandomness (5);
  align.setSimilarityThreshold (0.9f);
  align.setMaxCorrespondenceDistance (scale.inlier_distance);
  align.setInlierFraction (0.25f);
  Cloud aligned;
  align.align (aligned);
  r.found = align.hasConverged ();
  r.candidates = source->size ();
  r.inliers = align.getInliers ().size ();
  r.seconds_coarse = secondsSince (start);
  if (!r.found)
    return;
  start = std::chrono::steady_clock::now ();
  r.motion = icpPolish (source, target, align.getFinalTransformation (), scale.icp_distance);
  r.seconds_icp = secondsSince (start);
}

/** SGSoft descriptors in PCL's own pipeline in place of FPFH: SampleConsensusPrerejective, ICP. */
inline Result
registerWithSGSoftPrerejective (const Cloud::Ptr& source, const Cloud::Ptr& target,
                                const pcl::sgsoft::SGSoftModel::ConstPtr& model, const Scale& scale)
{
  Result r;
  const auto [source_features, target_features] = sgsoftFeatures (source, target, model, r);
  prerejectiveThenIcp<pcl::SGSoftSignature64> (source, source_features, target, target_features, scale, r);
  return r;
}

/** PCL's pipeline: FPFH, SampleConsensusPrerejective, ICP. */
inline Result
registerWithFpfh (const Cloud::Ptr& source, const Eigen::Vector3f& source_sensor, const Cloud::Ptr& target,
                  const Eigen::Vector3f& target_sensor, const Scale& scale)
{
  using Features = pcl::PointCloud<pcl::FPFHSignature33>;
  Result r;
  auto start = std::chrono::steady_clock::now ();
  auto describe = [&] (const Cloud::Ptr& cloud, const Eigen::Vector3f& sensor) {
    pcl::FPFHEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> fpfh;
    fpfh.setInputCloud (cloud);
    fpfh.setInputNormals (sensorNormals (cloud, sensor, scale.normal_radius));
    fpfh.setRadiusSearch (scale.feature_radius);
    auto features = pcl::make_shared<Features> ();
    fpfh.compute (*features);
    return features;
  };
  const auto source_features = describe (source, source_sensor), target_features = describe (target, target_sensor);
  r.seconds_features = secondsSince (start);
  prerejectiveThenIcp<pcl::FPFHSignature33> (source, source_features, target, target_features, scale, r);
  return r;
}

/** Whichever of two finished registrations (\a a, \a b) has the better MotionCheck score (the one
 * found, when only one was), its times the sum of both runs'. SGSoft's and FPFH's descriptors fail
 * on different scans, and the check that picks among SGSoft's hypotheses
 * (registerWithSGSoftVerified) also picks between the two pipelines. \a kept_first, when given,
 * says whether \a a was kept. */
inline Result
betterOfTwo (const Cloud::Ptr& source, const Cloud::Ptr& target, const Result& a, const Result& b, const Scale& scale,
             const Sensors* sensors = nullptr, bool* kept_first = nullptr)
{
  const auto start = std::chrono::steady_clock::now ();
  bool first = a.found;
  if (a.found && b.found)
  {
    const MotionCheck check (source, target, scale, sensors);
    first = check.score (a.motion) >= check.score (b.motion);
  }
  if (kept_first)
    *kept_first = first;
  Result r = first ? a : b;
  r.seconds_features = a.seconds_features + b.seconds_features;
  r.seconds_coarse = a.seconds_coarse + b.seconds_coarse;
  r.seconds_icp = a.seconds_icp + b.seconds_icp + secondsSince (start);
  return r;
}

} // namespace scan_registration

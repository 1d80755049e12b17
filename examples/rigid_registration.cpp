// Example (b): rigid scan matching with SGSoft features in an ordinary pcl::registration pipeline.
//
// The source is a bare point cloud (no faces: graph geodesics, point-cloud Laplacian). The
// target is a copy of it with 30% cut away by a random plane, moved by a random rotation and
// translation, with Gaussian noise of 0.5% of the bounding-box diagonal on every point.
//   SGSoftFeatureEstimation -> CorrespondenceEstimationSGSoft (scan -> full cloud)
//   -> CorrespondenceRejectorSampleConsensus (coarse) -> CorrespondenceRejectorDistance (fine)
//   -> TransformationEstimationSVD, then IterativeClosestPoint to polish
// Prints the rotation error in degrees, from the features alone and after ICP; exits 1
// when the final error is above 2 degrees.
//
// Usage: example_rigid_registration [CLOUD_OR_MESH] [SEED] [MODEL]
// MODEL defaults to models/zero_shot.sgsoft, not the library's default (human.sgsoft): on this
// partial, noisy cloud the zero-shot model registers all of seeds 1-10 and the human model 7 of
// them (measured). Clouds and cut shapes are among the MakeHuman training shapes, which fill every
// zero-shot training step but only half of the human model's (its FAUST shapes are whole meshes).
#include <pcl_sgsoft/features/sgsoft_feature.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/registration/correspondence_estimation_sgsoft.h>

#include <pcl/common/common.h>
#include <pcl/common/transforms.h>
#include <pcl/registration/correspondence_rejection_distance.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/correspondence_rejection_sample_consensus.h>
#include <pcl/registration/transformation_estimation_svd.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Features = pcl::PointCloud<pcl::SGSoftSignature64>;

namespace {

/** A "scan" of \a source: the 70% of its points below a random plane, moved by a random rigid
 * motion (returned in \a truth) and with noise of 0.5% of the diagonal. */
Cloud::Ptr
makeScan (const Cloud& source, float diagonal, std::mt19937_64& rng, Eigen::Affine3f& truth)
{
  std::normal_distribution<float> gauss (0.0f, 1.0f);
  const Eigen::Vector3f cut = Eigen::Vector3f (gauss (rng), gauss (rng), gauss (rng)).normalized ();
  std::vector<float> height;
  for (const auto& p : source)
    height.push_back (cut.dot (p.getVector3fMap ()));
  std::vector<float> sorted = height;
  std::nth_element (sorted.begin (), sorted.begin () + static_cast<long> (0.7 * sorted.size ()), sorted.end ());
  const float keep_below = sorted[static_cast<std::size_t> (0.7 * sorted.size ())];
  Cloud partial;
  for (std::size_t i = 0; i < source.size (); ++i)
    if (height[i] < keep_below)
      partial.push_back (source[i]);
  const Eigen::Quaternionf q = Eigen::Quaternionf (gauss (rng), gauss (rng), gauss (rng), gauss (rng)).normalized ();
  truth = Eigen::Affine3f::Identity ();
  truth.linear () = q.toRotationMatrix ();
  truth.translation () = Eigen::Vector3f (gauss (rng), gauss (rng), gauss (rng)) * diagonal;
  auto target = pcl::make_shared<Cloud> ();
  pcl::transformPointCloud (partial, *target, truth);
  const float sigma = 0.005f * diagonal;
  for (auto& p : *target)
    p.getVector3fMap () += sigma * Eigen::Vector3f (gauss (rng), gauss (rng), gauss (rng));
  std::cout << "source " << source.size () << " points, target " << target->size () << " points (70%, noise " << sigma
            << " = 0.5% of the diagonal)\n";
  return target;
}

/** Every scan point has a true partner in the full cloud (not the other way round), so each
 * scan point is matched to its most similar source point; returned as source -> target pairs
 * for the rejector and SVD. */
pcl::CorrespondencesPtr
descriptorMatches (const Cloud::Ptr& source, const Features::Ptr& source_features, const Cloud::Ptr& target,
                   const Features::Ptr& target_features)
{
  pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZ, pcl::PointXYZ> matcher;
  matcher.setInputSource (target);
  matcher.setInputTarget (source);
  matcher.setSourceFeatures (target_features);
  matcher.setTargetFeatures (source_features);
  pcl::Correspondences scan_to_source;
  matcher.determineCorrespondences (scan_to_source);
  auto candidates = pcl::make_shared<pcl::Correspondences> ();
  for (const auto& c : scan_to_source)
    candidates->emplace_back (c.index_match, c.index_query, c.distance);
  return candidates;
}

/** Coarse: RANSAC over the descriptor matches (3-point rigid hypotheses, 3% inlier band). Fine:
 * the matches the coarse motion brings within 1.5% of the diagonal, then SVD. */
Eigen::Matrix4f
featureMotion (const Cloud::Ptr& source, const Cloud::Ptr& target, const pcl::CorrespondencesPtr& candidates,
               float diagonal, std::size_t& coarse_count, std::size_t& inlier_count)
{
  pcl::registration::CorrespondenceRejectorSampleConsensus<pcl::PointXYZ> ransac;
  ransac.setInputSource (source);
  ransac.setInputTarget (target);
  ransac.setInlierThreshold (0.03 * diagonal);
  ransac.setMaximumIterations (50000);
  ransac.setRefineModel (false); // PCL's refinement can discard every inlier; the fine stage refines
  ransac.setInputCorrespondences (candidates);
  auto coarse = pcl::make_shared<pcl::Correspondences> ();
  ransac.getCorrespondences (*coarse);
  if (coarse->size () < 3 || coarse->size () == candidates->size ())
    throw std::runtime_error ("sample consensus found no rigid motion");

  auto moved = pcl::make_shared<Cloud> ();
  pcl::transformPointCloud (*source, *moved, ransac.getBestTransformation ());
  pcl::registration::CorrespondenceRejectorDistance close;
  close.setInputSource<pcl::PointXYZ> (moved);
  close.setInputTarget<pcl::PointXYZ> (target);
  close.setMaximumDistance (0.015f * diagonal);
  close.setInputCorrespondences (coarse);
  pcl::Correspondences inliers;
  close.getCorrespondences (inliers);
  coarse_count = coarse->size ();
  inlier_count = inliers.size ();

  // With fewer than 3 pairs left, SVD has nothing to fit: keep the coarse motion.
  Eigen::Matrix4f estimate = ransac.getBestTransformation ();
  if (inliers.size () >= 3)
  {
    pcl::registration::TransformationEstimationSVD<pcl::PointXYZ, pcl::PointXYZ> svd;
    svd.estimateRigidTransformation (*source, *target, inliers, estimate);
  }
  if (!estimate.allFinite ())
    throw std::runtime_error ("no finite rigid motion from the correspondences");
  return estimate;
}

/** Polish: point-to-point ICP of the scan onto the full cloud, from the feature-based motion
 * (the scan is the subset, so every scan point has a partner). */
Eigen::Matrix4f
icpPolish (const Cloud::Ptr& source, const Cloud::Ptr& target, const Eigen::Matrix4f& estimate, float diagonal)
{
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputSource (target);
  icp.setInputTarget (source);
  icp.setMaxCorrespondenceDistance (0.02 * diagonal);
  icp.setMaximumIterations (50);
  Cloud aligned;
  icp.align (aligned, estimate.inverse ());
  return icp.getFinalTransformation ().inverse ();
}

} // namespace

int
main (int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : std::string (SGSOFT_EXAMPLE_DATA) + "/human_b.off";
  std::mt19937_64 rng (argc > 2 ? std::stoull (argv[2]) : 7);
  try
  {
    auto source = pcl::sgsoft::toPointCloud (pcl::sgsoft::loadSurface (path)); // points only
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D (*source, lo, hi);
    const float diagonal = (hi - lo).head<3> ().norm ();
    Eigen::Affine3f truth;
    const auto target = makeScan (*source, diagonal, rng, truth);

    // SGSoft descriptors of both clouds (no polygons: point-cloud mode).
    pcl::SGSoftFeatureEstimation<pcl::PointXYZ> estimator;
    estimator.setModelPath (argc > 3 ? argv[3] : SGSOFT_EXAMPLE_MODELS "/zero_shot.sgsoft");
    auto source_features = pcl::make_shared<Features> (), target_features = pcl::make_shared<Features> ();
    estimator.setInputCloud (source);
    estimator.compute (*source_features);
    estimator.setInputCloud (target);
    estimator.compute (*target_features);
    const auto candidates = descriptorMatches (source, source_features, target, target_features);

    // How many candidates are right (for the printout only: the pipeline never sees the truth).
    std::size_t right = 0;
    for (const auto& c : *candidates)
      right += (truth * (*source)[static_cast<std::size_t> (c.index_query)].getVector3fMap () -
                (*target)[static_cast<std::size_t> (c.index_match)].getVector3fMap ())
                   .norm () < 0.02f * diagonal;
    std::cout << right << " of " << candidates->size () << " candidate pairs are within 2% of the diagonal of the truth\n";

    std::size_t coarse = 0, inliers = 0;
    const Eigen::Matrix4f estimate = featureMotion (source, target, candidates, diagonal, coarse, inliers);
    auto rotationError = [&] (const Eigen::Matrix4f& m) {
      const Eigen::Matrix3f residual = m.topLeftCorner<3, 3> ().transpose () * truth.linear ();
      return Eigen::AngleAxisf (residual).angle () * 180.0 / 3.14159265358979323846;
    };
    std::cout << candidates->size () << " correspondences, " << coarse << " RANSAC inliers, " << inliers
              << " within 1.5% after it; rotation error from the features alone " << rotationError (estimate) << " degrees\n";
    const double degrees = rotationError (icpPolish (source, target, estimate, diagonal));
    std::cout << "after ICP refinement: rotation error " << degrees << " degrees\n";
    return inliers >= 3 && degrees <= 2.0 ? 0 : 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "example_rigid_registration: " << e.what () << "\n";
    return 1;
  }
}

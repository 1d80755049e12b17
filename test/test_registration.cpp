// pcl::registration::CorrespondenceEstimationSGSoft and the SGSoft rejector, alone and in a
// standard PCL pipeline (sample consensus + SVD).
#include <pcl_sgsoft/registration/correspondence_estimation_sgsoft.h>
#include <pcl_sgsoft/registration/correspondence_rejection_sgsoft.h>

#include <pcl/common/transforms.h>
#include <pcl/registration/correspondence_rejection_one_to_one.h>
#include <pcl/registration/correspondence_rejection_sample_consensus.h>
#include <pcl/registration/transformation_estimation_svd.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Features = pcl::PointCloud<pcl::SGSoftSignature64>;
using Estimation = pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZ, pcl::PointXYZ>;

namespace {

/** n random points with random unit descriptors. */
void
randomScene (int n, std::mt19937_64& rng, Cloud::Ptr& points, Features::Ptr& features)
{
  std::normal_distribution<float> g (0.0f, 1.0f);
  points = pcl::make_shared<Cloud> ();
  features = pcl::make_shared<Features> ();
  for (int i = 0; i < n; ++i)
  {
    points->push_back (pcl::PointXYZ (g (rng), g (rng), g (rng)));
    pcl::SGSoftSignature64 f;
    float norm = 0;
    for (float& v : f.descriptor)
    {
      v = g (rng);
      norm += v * v;
    }
    for (float& v : f.descriptor)
      v /= std::sqrt (norm);
    features->push_back (f);
  }
}

/** The target: the source points permuted, features slightly perturbed. */
std::vector<int>
permutedCopy (const Cloud& points, const Features& features, std::mt19937_64& rng, Cloud::Ptr& tp, Features::Ptr& tf,
              float noise)
{
  std::vector<int> where (points.size ());
  std::iota (where.begin (), where.end (), 0);
  std::shuffle (where.begin (), where.end (), rng);
  tp = pcl::make_shared<Cloud> (points.size (), 1);
  tf = pcl::make_shared<Features> (features.size (), 1);
  std::normal_distribution<float> g (0.0f, noise);
  for (std::size_t i = 0; i < points.size (); ++i)
  {
    (*tp)[static_cast<std::size_t> (where[i])] = points[i];
    auto f = features[i];
    for (float& v : f.descriptor)
      v += g (rng);
    (*tf)[static_cast<std::size_t> (where[i])] = f;
  }
  return where;
}

} // namespace

TEST (CorrespondenceEstimationSGSoft, FindsTheMostSimilarTargetForEverySource)
{
  std::mt19937_64 rng (1);
  Cloud::Ptr sp, tp;
  Features::Ptr sf, tf;
  randomScene (3000, rng, sp, sf);
  const auto where = permutedCopy (*sp, *sf, rng, tp, tf, 0.01f);
  Estimation e;
  e.setInputSource (sp);
  e.setInputTarget (tp);
  e.setSourceFeatures (sf);
  e.setTargetFeatures (tf);
  e.setBlockRows (700); // several blocks, the last one partial
  pcl::Correspondences all;
  e.determineCorrespondences (all);
  ASSERT_EQ (all.size (), sp->size ());
  for (const auto& c : all)
  {
    ASSERT_EQ (c.index_match, where[static_cast<std::size_t> (c.index_query)]);
    EXPECT_GE (c.distance, 0.0f);
    EXPECT_LT (c.distance, 0.05f); // 1 - cosine of a slightly perturbed copy
  }
  pcl::Correspondences reciprocal;
  e.determineReciprocalCorrespondences (reciprocal);
  EXPECT_EQ (reciprocal.size (), sp->size ());
  pcl::Correspondences none;
  e.determineCorrespondences (none, 1e-6);
  EXPECT_TRUE (none.empty ()) << "max_distance bounds 1 - similarity";

  // A subset of the source: indices are cloud indices.
  auto subset = pcl::make_shared<pcl::Indices> (pcl::Indices{5, 17, 2999});
  e.setIndicesSource (subset);
  pcl::Correspondences some;
  e.determineCorrespondences (some);
  ASSERT_EQ (some.size (), 3u);
  EXPECT_EQ (some[2].index_query, 2999);
  EXPECT_EQ (some[2].index_match, where[2999]);
}

TEST (CorrespondenceEstimationSGSoft, MissingOrMismatchedFeaturesGiveNoCorrespondences)
{
  std::mt19937_64 rng (2);
  Cloud::Ptr sp, tp;
  Features::Ptr sf, tf;
  randomScene (100, rng, sp, sf);
  randomScene (80, rng, tp, tf);
  Estimation e;
  e.setInputSource (sp);
  e.setInputTarget (tp);
  pcl::Correspondences c;
  e.determineCorrespondences (c);
  EXPECT_TRUE (c.empty ()) << "no features set";
  e.setSourceFeatures (sf);
  e.setTargetFeatures (sf); // 100 features for 80 target points
  e.determineCorrespondences (c);
  EXPECT_TRUE (c.empty ());
  e.setTargetFeatures (tf);
  e.determineCorrespondences (c);
  EXPECT_EQ (c.size (), 100u);
}

TEST (CorrespondenceRejectorSGSoftSimilarity, ThresholdAndRatioTest)
{
  std::mt19937_64 rng (3);
  Cloud::Ptr sp, tp;
  Features::Ptr sf, tf;
  randomScene (500, rng, sp, sf);
  const auto where = permutedCopy (*sp, *sf, rng, tp, tf, 0.01f);
  // Make source 0 ambiguous: a second target carries (nearly) its descriptor too.
  const int twin = where[1];
  (*tf)[static_cast<std::size_t> (twin)] = (*tf)[static_cast<std::size_t> (where[0])];
  Estimation e;
  e.setInputSource (sp);
  e.setInputTarget (tp);
  e.setSourceFeatures (sf);
  e.setTargetFeatures (tf);
  auto all = pcl::make_shared<pcl::Correspondences> ();
  e.determineCorrespondences (*all);

  pcl::registration::CorrespondenceRejectorSGSoftSimilarity<> rejector;
  rejector.setSourceFeatures (sf);
  rejector.setTargetFeatures (tf);
  rejector.setMinSimilarity (0.5f);
  pcl::Correspondences kept;
  rejector.getRemainingCorrespondences (*all, kept);
  EXPECT_GE (kept.size (), all->size () - 2) << "true matches are similar";
  // Wrong pairs (source i to a random target) are rejected by the threshold.
  pcl::Correspondences wrong;
  for (int i = 0; i < 100; ++i)
    wrong.emplace_back (i, where[static_cast<std::size_t> ((i + 7) % 500)], 0.0f);
  rejector.getRemainingCorrespondences (wrong, kept);
  EXPECT_TRUE (kept.empty ());

  rejector.setMinSimilarity (-1.0f);
  rejector.setMaxRatio (0.8f);
  rejector.setInputCorrespondences (all);
  rejector.getCorrespondences (kept);
  bool ambiguous_kept = false;
  for (const auto& c : kept)
    ambiguous_kept = ambiguous_kept || c.index_query == 0;
  EXPECT_FALSE (ambiguous_kept) << "the ratio test drops a match with an equally good runner-up";
  EXPECT_GE (kept.size (), all->size () - 3);

  // PCL's one-to-one rejector composes: two sources now share target `twin`'s twin descriptor.
  pcl::registration::CorrespondenceRejectorOneToOne one_to_one;
  one_to_one.setInputCorrespondences (all);
  pcl::Correspondences unique;
  one_to_one.getCorrespondences (unique);
  std::set<int> targets;
  for (const auto& c : unique)
    EXPECT_TRUE (targets.insert (c.index_match).second);
}

TEST (CorrespondenceEstimationSGSoft, DropsIntoSampleConsensusAndSvd)
{
  // Descriptors travel with the points (as rigid-motion-invariant descriptors do), so a rigid
  // copy with 30% of wrong pairs must be registered exactly by PCL's usual pipeline.
  std::mt19937_64 rng (4);
  Cloud::Ptr sp, tp;
  Features::Ptr sf, tf;
  randomScene (400, rng, sp, sf);
  const Eigen::Affine3f truth = Eigen::Translation3f (0.3f, -1.0f, 2.0f) * Eigen::AngleAxisf (1.1f, Eigen::Vector3f (1, 2, 3).normalized ());
  tp = pcl::make_shared<Cloud> ();
  pcl::transformPointCloud (*sp, *tp, truth);
  tf = pcl::make_shared<Features> (*sf);
  std::uniform_int_distribution<int> pick (0, 399);
  for (int k = 0; k < 120; ++k) // scramble 30% of the target descriptors
    std::swap ((*tf)[static_cast<std::size_t> (pick (rng))], (*tf)[static_cast<std::size_t> (pick (rng))]);
  Estimation e;
  e.setInputSource (sp);
  e.setInputTarget (tp);
  e.setSourceFeatures (sf);
  e.setTargetFeatures (tf);
  auto candidates = pcl::make_shared<pcl::Correspondences> ();
  e.determineCorrespondences (*candidates);
  pcl::registration::CorrespondenceRejectorSampleConsensus<pcl::PointXYZ> ransac;
  ransac.setInputSource (sp);
  ransac.setInputTarget (tp);
  ransac.setInlierThreshold (0.01);
  ransac.setMaximumIterations (2000);
  ransac.setInputCorrespondences (candidates);
  pcl::Correspondences inliers;
  ransac.getCorrespondences (inliers);
  EXPECT_GT (inliers.size (), 200u);
  Eigen::Matrix4f estimate;
  pcl::registration::TransformationEstimationSVD<pcl::PointXYZ, pcl::PointXYZ> ().estimateRigidTransformation (*sp, *tp, inliers, estimate);
  EXPECT_LT ((estimate - truth.matrix ()).cwiseAbs ().maxCoeff (), 1e-3f);
}

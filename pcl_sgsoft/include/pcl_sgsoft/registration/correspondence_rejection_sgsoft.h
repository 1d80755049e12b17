/**
 * \file correspondence_rejection_sgsoft.h
 * \brief Rejects descriptor correspondences that are not similar enough or not distinctive.
 */
#pragma once

#include <pcl_sgsoft/point_types.h>

#include <pcl/registration/correspondence_rejection.h>

namespace pcl {
namespace registration {

/** \brief Keeps a correspondence (s, t) when cos(f_s, f_t) >= the minimum similarity and,
 * when a ratio is set, when it passes Lowe's ratio test on cosine distances:
 * (1 - cos(f_s, f_t)) <= ratio * (1 - cos(f_s, second most similar target)).
 * The similarities are recomputed from the features, so any correspondence estimator
 * may have produced the input. For a one-to-one set, follow it with
 * pcl::registration::CorrespondenceRejectorOneToOne (it keeps the smallest distance per target).
 */
template <typename FeatureT = pcl::SGSoftSignature64>
class CorrespondenceRejectorSGSoftSimilarity : public CorrespondenceRejector
{
public:
  using Ptr = shared_ptr<CorrespondenceRejectorSGSoftSimilarity<FeatureT>>;
  using ConstPtr = shared_ptr<const CorrespondenceRejectorSGSoftSimilarity<FeatureT>>;
  using FeatureCloudConstPtr = typename pcl::PointCloud<FeatureT>::ConstPtr;

  CorrespondenceRejectorSGSoftSimilarity () { rejection_name_ = "CorrespondenceRejectorSGSoftSimilarity"; }

  void setSourceFeatures (const FeatureCloudConstPtr& f) { source_features_ = f; }
  void setTargetFeatures (const FeatureCloudConstPtr& f) { target_features_ = f; }
  /** \brief Minimum cosine similarity, in [-1, 1] (default -1: no threshold). */
  void setMinSimilarity (float s) { min_similarity_ = s; }
  float getMinSimilarity () const { return min_similarity_; }
  /** \brief Ratio-test bound in (0, 1]; 0 (default) switches the test off. */
  void setMaxRatio (float r) { max_ratio_ = r; }
  float getMaxRatio () const { return max_ratio_; }

  void
  getRemainingCorrespondences (const pcl::Correspondences& original, pcl::Correspondences& remaining) override;

  bool requiresSourcePoints () const override { return false; }
  bool requiresTargetPoints () const override { return false; }

protected:
  void
  applyRejection (pcl::Correspondences& correspondences) override
  {
    getRemainingCorrespondences (*input_correspondences_, correspondences);
  }

private:
  FeatureCloudConstPtr source_features_, target_features_;
  float min_similarity_ = -1.0f, max_ratio_ = 0.0f;
};

} // namespace registration
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_sgsoft/registration/impl/correspondence_rejection_sgsoft.hpp>
#endif

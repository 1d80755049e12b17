/**
 * \file correspondence_estimation_sgsoft.h
 * \brief Correspondences by cosine similarity of SGSoft descriptors, for pcl::registration pipelines.
 */
#pragma once

#include <pcl_sgsoft/point_types.h>

#include <pcl/registration/correspondence_estimation.h>

namespace pcl {
namespace registration {

/** \brief Matches each source point to the target point whose descriptor is most similar
 * (largest cosine similarity), searched exactly with blocked matrix products.
 *
 * The clouds give the points (setInputSource / setInputTarget, and setIndicesSource /
 * setIndicesTarget to restrict either side); the descriptors come with
 * setSourceFeatures / setTargetFeatures, one per point of the corresponding cloud, for
 * example from pcl::SGSoftFeatureEstimation. Each pcl::Correspondence gets
 * distance = 1 - cosine similarity (0 = identical descriptors, 2 = opposite), and
 * max_distance in determineCorrespondences() is a bound on that value.
 */
template <typename PointSource, typename PointTarget, typename FeatureT = pcl::SGSoftSignature64, typename Scalar = float>
class CorrespondenceEstimationSGSoft : public CorrespondenceEstimationBase<PointSource, PointTarget, Scalar>
{
public:
  using Ptr = shared_ptr<CorrespondenceEstimationSGSoft<PointSource, PointTarget, FeatureT, Scalar>>;
  using ConstPtr = shared_ptr<const CorrespondenceEstimationSGSoft<PointSource, PointTarget, FeatureT, Scalar>>;
  using FeatureCloud = pcl::PointCloud<FeatureT>;
  using FeatureCloudConstPtr = typename FeatureCloud::ConstPtr;

  CorrespondenceEstimationSGSoft () { this->corr_name_ = "CorrespondenceEstimationSGSoft"; }

  /** \brief Descriptors of the source cloud's points (same size and order as the source cloud). */
  void
  setSourceFeatures (const FeatureCloudConstPtr& features)
  {
    source_features_ = features;
  }
  /** \brief Descriptors of the target cloud's points (same size and order as the target cloud). */
  void
  setTargetFeatures (const FeatureCloudConstPtr& features)
  {
    target_features_ = features;
  }
  /** \brief Source rows per matrix product (memory is block_rows x target size floats). */
  void
  setBlockRows (int rows)
  {
    block_rows_ = rows;
  }

  /** \brief The most similar target point for every source point (index_query = source index,
   * index_match = target index); pairs with 1 - similarity > \a max_distance are left out. */
  void
  determineCorrespondences (pcl::Correspondences& correspondences,
                            double max_distance = std::numeric_limits<double>::max ()) override;

  /** \brief Only the pairs that are each other's most similar point in both directions. */
  void
  determineReciprocalCorrespondences (pcl::Correspondences& correspondences,
                                      double max_distance = std::numeric_limits<double>::max ()) override;

  typename CorrespondenceEstimationBase<PointSource, PointTarget, Scalar>::Ptr
  clone () const override
  {
    return Ptr (new CorrespondenceEstimationSGSoft<PointSource, PointTarget, FeatureT, Scalar> (*this));
  }

private:
  /** Checks the clouds and features; fills the descriptor matrices of the selected points. */
  bool
  prepare (bool reciprocal);

  FeatureCloudConstPtr source_features_, target_features_;
  int block_rows_ = 1024;
  std::vector<int> source_rows_, target_rows_; // cloud index of each matrix row
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> source_matrix_, target_matrix_;
};

} // namespace registration
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_sgsoft/registration/impl/correspondence_estimation_sgsoft.hpp>
#endif

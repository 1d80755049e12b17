/**
 * \file correspondence_estimation_sgsoft.h
 * \brief Correspondences by cosine similarity of SGSoft descriptors, for pcl::registration pipelines.
 */
#pragma once

#include <pcl_sgsoft/point_types.h>
#include <pcl_sgsoft/registration/spectral_refinement.h>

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
 *
 * With setRefinement() and both shapes' Laplacian eigenpairs (setSourceBasis / setTargetBasis,
 * for example SGSoftFeatureEstimation::getSpectralBasis()), determineCorrespondences() refines
 * the nearest-neighbour map by sgsoft::zoomOut() before returning it; distances stay
 * 1 - the cosine similarity of the refined pairs. Refinement needs every point of both clouds
 * (no indices), since the map is refined as a whole.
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
  /** \brief Laplacian eigenpairs of the source surface, one row per source point. */
  void
  setSourceBasis (const sgsoft::Eigenpairs& basis)
  {
    source_basis_ = basis;
  }
  /** \brief Laplacian eigenpairs of the target surface, one row per target point. */
  void
  setTargetBasis (const sgsoft::Eigenpairs& basis)
  {
    target_basis_ = basis;
  }
  /** \brief Refine the map of determineCorrespondences() by ZoomOut with \a options (off by default).
   * The bases need options.final_size eigenpairs, 128 by default (SGSoftFeatureEstimation::setBasisSize;
   * fewer are used as they are, with a warning). */
  void
  setRefinement (bool refine, const sgsoft::ZoomOutOptions& options = sgsoft::ZoomOutOptions ())
  {
    refine_ = refine;
    zoomout_ = options;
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

  /** The refined map of every source point, or false (with PCL_ERROR) when it cannot be made. */
  bool
  refineMap (std::vector<int>& map) const;

  FeatureCloudConstPtr source_features_, target_features_;
  sgsoft::Eigenpairs source_basis_, target_basis_;
  bool refine_ = false;
  sgsoft::ZoomOutOptions zoomout_;
  int block_rows_ = 1024;
  std::vector<int> source_rows_, target_rows_; // cloud index of each matrix row
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> source_matrix_, target_matrix_;
};

} // namespace registration
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_sgsoft/registration/impl/correspondence_estimation_sgsoft.hpp>
#endif

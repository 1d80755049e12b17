/**
 * \file correspondence_estimation_sgsoft.hpp
 * \brief Implementation of pcl::registration::CorrespondenceEstimationSGSoft.
 */
#pragma once

#include <pcl_sgsoft/registration/correspondence_estimation_sgsoft.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

namespace pcl {
namespace registration {

template <typename PointSource, typename PointTarget, typename FeatureT, typename Scalar> bool
CorrespondenceEstimationSGSoft<PointSource, PointTarget, FeatureT, Scalar>::prepare (bool)
{
  const char* name = this->getClassName ().c_str ();
  if (!this->input_ || !this->target_)
  {
    PCL_ERROR ("[pcl::registration::%s] Source or target cloud not set.\n", name);
    return false;
  }
  if (!source_features_ || !target_features_)
  {
    PCL_ERROR ("[pcl::registration::%s] Source or target features not set (setSourceFeatures / setTargetFeatures).\n", name);
    return false;
  }
  if (source_features_->size () != this->input_->size () || target_features_->size () != this->target_->size ())
  {
    PCL_ERROR ("[pcl::registration::%s] %zu source features for %zu source points, %zu target features for %zu target "
               "points: there must be one per point.\n",
               name, source_features_->size (), this->input_->size (), target_features_->size (), this->target_->size ());
    return false;
  }
  auto fill = [] (const FeatureCloud& features, const pcl::Indices* indices, std::size_t all, std::vector<int>& rows,
                  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& m) {
    rows.clear ();
    if (indices)
      rows.assign (indices->begin (), indices->end ());
    else
      for (std::size_t i = 0; i < all; ++i)
        rows.push_back (static_cast<int> (i));
    m.resize (static_cast<Eigen::Index> (rows.size ()), FeatureT::descriptorSize ());
    for (std::size_t r = 0; r < rows.size (); ++r)
      for (int k = 0; k < FeatureT::descriptorSize (); ++k)
        m (static_cast<Eigen::Index> (r), k) = features[static_cast<std::size_t> (rows[r])].descriptor[k];
  };
  fill (*source_features_, this->indices_ ? this->indices_.get () : nullptr, this->input_->size (), source_rows_, source_matrix_);
  fill (*target_features_, this->target_indices_ ? this->target_indices_.get () : nullptr, this->target_->size (), target_rows_,
        target_matrix_);
  if (source_rows_.empty () || target_rows_.empty ())
  {
    PCL_ERROR ("[pcl::registration::%s] No source or no target points selected.\n", name);
    return false;
  }
  return true;
}

template <typename PointSource, typename PointTarget, typename FeatureT, typename Scalar> bool
CorrespondenceEstimationSGSoft<PointSource, PointTarget, FeatureT, Scalar>::refineMap (std::vector<int>& map) const
{
  const char* name = this->getClassName ().c_str ();
  if (this->indices_ && this->indices_->size () != this->input_->size ())
  {
    PCL_ERROR ("[pcl::registration::%s] Refinement maps every source point: clear the source indices.\n", name);
    return false;
  }
  if (static_cast<std::size_t> (source_basis_.vectors.rows ()) != source_rows_.size () ||
      static_cast<std::size_t> (target_basis_.vectors.rows ()) != target_rows_.size ())
  {
    PCL_ERROR ("[pcl::registration::%s] Refinement needs the eigenpairs of every source and target point "
               "(setSourceBasis / setTargetBasis): %ld and %ld rows for %zu and %zu points.\n",
               name, static_cast<long> (source_basis_.vectors.rows ()), static_cast<long> (target_basis_.vectors.rows ()),
               source_rows_.size (), target_rows_.size ());
    return false;
  }
  sgsoft::ZoomOutOptions z = zoomout_;
  const int held = static_cast<int> (std::min (source_basis_.vectors.cols (), target_basis_.vectors.cols ()));
  if (held < z.final_size)
    PCL_WARN ("[pcl::registration::%s] The bases hold %d eigenpairs: refinement stops there, not at the %d asked for "
              "(SGSoftFeatureEstimation::setBasisSize).\n",
              name, held, z.final_size);
  z.final_size = std::min (z.final_size, held);
  z.initial_size = std::min (z.initial_size, z.final_size);
  map = sgsoft::zoomOut (source_basis_, target_basis_, map, z, &source_matrix_, &target_matrix_);
  return true;
}

template <typename PointSource, typename PointTarget, typename FeatureT, typename Scalar> void
CorrespondenceEstimationSGSoft<PointSource, PointTarget, FeatureT, Scalar>::determineCorrespondences (
    pcl::Correspondences& correspondences, double max_distance)
{
  correspondences.clear ();
  if (!prepare (false))
    return;
  auto nn = sgsoft::exactNearestNeighbours (source_matrix_, target_matrix_, sgsoft::DescriptorMetric::Cosine, block_rows_);
  if (refine_)
  {
    if (!refineMap (nn.index))
      return;
    for (std::size_t r = 0; r < source_rows_.size (); ++r) // the similarity of each refined pair
      nn.score[r] = source_matrix_.row (static_cast<Eigen::Index> (r))
                        .dot (target_matrix_.row (nn.index[r]).normalized ()) /
                    std::max (1e-12f, source_matrix_.row (static_cast<Eigen::Index> (r)).norm ());
  }
  correspondences.reserve (source_rows_.size ());
  for (std::size_t r = 0; r < source_rows_.size (); ++r)
  {
    const float distance = 1.0f - nn.score[r];
    if (distance <= max_distance)
      correspondences.emplace_back (source_rows_[r], target_rows_[static_cast<std::size_t> (nn.index[r])], distance);
  }
}

template <typename PointSource, typename PointTarget, typename FeatureT, typename Scalar> void
CorrespondenceEstimationSGSoft<PointSource, PointTarget, FeatureT, Scalar>::determineReciprocalCorrespondences (
    pcl::Correspondences& correspondences, double max_distance)
{
  correspondences.clear ();
  if (!prepare (true))
    return;
  const auto forward = sgsoft::exactNearestNeighbours (source_matrix_, target_matrix_, sgsoft::DescriptorMetric::Cosine, block_rows_);
  const auto backward = sgsoft::exactNearestNeighbours (target_matrix_, source_matrix_, sgsoft::DescriptorMetric::Cosine, block_rows_);
  for (std::size_t r = 0; r < source_rows_.size (); ++r)
  {
    const int t = forward.index[r];
    const float distance = 1.0f - forward.score[r];
    if (backward.index[static_cast<std::size_t> (t)] == static_cast<int> (r) && distance <= max_distance)
      correspondences.emplace_back (source_rows_[r], target_rows_[static_cast<std::size_t> (t)], distance);
  }
}

} // namespace registration
} // namespace pcl

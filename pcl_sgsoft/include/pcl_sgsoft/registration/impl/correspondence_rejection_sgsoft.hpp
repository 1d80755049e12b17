/**
 * \file correspondence_rejection_sgsoft.hpp
 * \brief Implementation of pcl::registration::CorrespondenceRejectorSGSoftSimilarity.
 */
#pragma once

#include <pcl_sgsoft/registration/correspondence_rejection_sgsoft.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <map>

namespace pcl {
namespace registration {

template <typename FeatureT> void
CorrespondenceRejectorSGSoftSimilarity<FeatureT>::getRemainingCorrespondences (const pcl::Correspondences& original,
                                                                               pcl::Correspondences& remaining)
{
  remaining.clear ();
  if (!source_features_ || !target_features_ || target_features_->empty ())
  {
    PCL_ERROR ("[pcl::registration::%s] Source or target features not set.\n", getClassName ().c_str ());
    return;
  }
  const int dim = FeatureT::descriptorSize ();
  auto unitRow = [dim] (const FeatureT& f) {
    Eigen::RowVectorXf v = Eigen::Map<const Eigen::RowVectorXf> (f.descriptor, dim);
    const float n = v.norm ();
    return n > 0 ? Eigen::RowVectorXf (v / n) : v;
  };
  for (const auto& c : original)
    if (c.index_query < 0 || static_cast<std::size_t> (c.index_query) >= source_features_->size () || c.index_match < 0 ||
        static_cast<std::size_t> (c.index_match) >= target_features_->size ())
    {
      PCL_ERROR ("[pcl::registration::%s] Correspondence (%d, %d) is outside the %zu source / %zu target features.\n",
                 getClassName ().c_str (), c.index_query, c.index_match, source_features_->size (), target_features_->size ());
      return;
    }

  // The runner-up similarity of every queried source point, in one blocked search.
  std::map<int, float> second;
  if (max_ratio_ > 0)
  {
    std::vector<int> queries;
    for (const auto& c : original)
      if (second.emplace (c.index_query, 0.0f).second)
        queries.push_back (c.index_query);
    sgsoft::DescriptorMatrix q (static_cast<Eigen::Index> (queries.size ()), dim),
        t (static_cast<Eigen::Index> (target_features_->size ()), dim);
    for (std::size_t i = 0; i < queries.size (); ++i)
      q.row (static_cast<Eigen::Index> (i)) = unitRow ((*source_features_)[static_cast<std::size_t> (queries[i])]);
    for (std::size_t i = 0; i < target_features_->size (); ++i)
      t.row (static_cast<Eigen::Index> (i)) = unitRow ((*target_features_)[i]);
    const auto nn = sgsoft::exactNearestNeighbours (q, t, sgsoft::DescriptorMetric::Cosine, 1024, true);
    for (std::size_t i = 0; i < queries.size (); ++i)
      second[queries[i]] = nn.second_score[i];
  }
  for (const auto& c : original)
  {
    const float s = unitRow ((*source_features_)[static_cast<std::size_t> (c.index_query)])
                        .dot (unitRow ((*target_features_)[static_cast<std::size_t> (c.index_match)]));
    if (s < min_similarity_)
      continue;
    if (max_ratio_ > 0 && (1.0f - s) > max_ratio_ * (1.0f - second[c.index_query]))
      continue;
    remaining.push_back (c);
  }
}

} // namespace registration
} // namespace pcl

#include <pcl_sgsoft/registration/map_consistency.h>

#include <pcl_sgsoft/geodesics/farthest_point_sampling.h>
#include <pcl_sgsoft/geodesics/graph_geodesics.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace pcl {
namespace sgsoft {
namespace {

std::unique_ptr<GeodesicSolver>
graphOf (const Surface& surface)
{
  // Mesh edges where there are any: a k-NN graph short-cuts between parts that touch in space.
  if (surface.isPointCloud ())
    return std::make_unique<GraphGeodesics> (surface, 10, true);
  return std::make_unique<GraphGeodesics> (GraphGeodesics::alongMeshEdges (surface));
}

/** |a - b| in the shapes' units, 1 (as far off as it gets) when only one side is reachable, and NaN
 * (not counted) when neither is. */
double
pairDistortion (double source_distance, double target_distance)
{
  const bool s = std::isfinite (source_distance), t = std::isfinite (target_distance);
  if (!s && !t)
    return std::numeric_limits<double>::quiet_NaN ();
  if (!s || !t)
    return 1.0;
  return std::min (1.0, std::abs (source_distance - target_distance));
}

/** Mean of the finite entries of row \a i over the columns in \a among (other than \a i). */
double
meanOver (const Eigen::MatrixXd& e, int i, const std::vector<int>& among)
{
  double sum = 0.0;
  int count = 0;
  for (int j : among)
    if (j != i && std::isfinite (e (i, j)))
    {
      sum += e (i, j);
      ++count;
    }
  return count > 0 ? sum / count : 0.0;
}

/** The mean of the finite entries (1 when there are none): the unit distances are measured in.
 * A point's mean distance to the whole surface is the same at its mirror point and under any
 * isometry, so the unit does not care whether the anchors' images are on the right side. */
double
meanFinite (const DistanceMatrix& fields)
{
  double sum = 0.0;
  long count = 0;
  for (Eigen::Index k = 0; k < fields.size (); ++k)
    if (std::isfinite (fields.data ()[k]))
    {
      sum += fields.data ()[k];
      ++count;
    }
  return count > 0 && sum > 0.0 ? sum / static_cast<double> (count) : 1.0;
}

/** The anchors of \a among (ascending) left when the worst is dropped until the rest agree: one
 * wrong limb makes every anchor's mean a little worse, the anchors on it much worse. */
std::vector<int>
consistentGroup (const Eigen::MatrixXd& e, std::vector<int> among, double max_distortion)
{
  while (among.size () > 3)
  {
    double worst = -1.0;
    std::size_t worst_at = 0;
    for (std::size_t k = 0; k < among.size (); ++k)
    {
      const double d = meanOver (e, among[k], among);
      if (d > worst)
      {
        worst = d;
        worst_at = k;
      }
    }
    if (worst <= max_distortion)
      break;
    among.erase (among.begin () + static_cast<std::ptrdiff_t> (worst_at));
  }
  return among;
}

} // namespace

MapConsistency::MapConsistency (const Surface& source, const Surface& target, const ConsistencyOptions& options)
  : options_ (options), source_graph_ (graphOf (source)), target_graph_ (graphOf (target))
{
  const int count = std::min (options.anchors, source.numVertices ());
  if (count < 4)
    throw std::invalid_argument ("MapConsistency: needs at least 4 anchors");
  FarthestPointSamples fps = farthestPointSampling (*source_graph_, count);
  anchors_ = std::move (fps.centres);
  anchor_fields_ = std::move (fps.distances);
  anchor_fields_ /= static_cast<float> (meanFinite (anchor_fields_));
}

MapConsistency::~MapConsistency () = default;

AnchorCheck
MapConsistency::check (const std::vector<int>& map) const
{
  if (static_cast<int> (map.size ()) != source_graph_->numVertices ())
    throw std::invalid_argument ("MapConsistency: the map has " + std::to_string (map.size ()) + " entries for " +
                                 std::to_string (source_graph_->numVertices ()) + " source vertices");
  const int a = static_cast<int> (anchors_.size ());
  AnchorCheck out;
  out.target_fields.resize (a, target_graph_->numVertices ());
  for (int i = 0; i < a; ++i)
  {
    const int image = map[static_cast<std::size_t> (anchors_[static_cast<std::size_t> (i)])];
    if (image < 0 || image >= target_graph_->numVertices ())
      throw std::invalid_argument ("MapConsistency: the map names target vertex " + std::to_string (image));
    out.target_fields.row (i) = target_graph_->distancesFrom (image).cast<float> ().transpose ();
  }
  out.target_fields /= static_cast<float> (meanFinite (out.target_fields));
  Eigen::MatrixXd e (a, a);
  double sum = 0.0;
  int pairs = 0;
  for (int i = 0; i < a; ++i)
    for (int j = 0; j < a; ++j)
    {
      const int image_j = map[static_cast<std::size_t> (anchors_[static_cast<std::size_t> (j)])];
      e (i, j) = pairDistortion (anchor_fields_ (i, anchors_[static_cast<std::size_t> (j)]), out.target_fields (i, image_j));
      if (i < j && std::isfinite (e (i, j)))
      {
        sum += e (i, j);
        ++pairs;
      }
    }
  out.mean_distortion = pairs > 0 ? sum / pairs : 0.0;

  std::vector<int> all (static_cast<std::size_t> (a));
  for (int i = 0; i < a; ++i)
    all[static_cast<std::size_t> (i)] = i;
  out.consistent = consistentGroup (e, all, options_.max_anchor_distortion);
  std::vector<int> rest;
  std::set_difference (all.begin (), all.end (), out.consistent.begin (), out.consistent.end (), std::back_inserter (rest));
  if (rest.size () >= 4)
  {
    std::vector<int> second = consistentGroup (e, rest, options_.max_anchor_distortion);
    if (second.size () >= 4)
      out.second_group = std::move (second);
  }
  return out;
}

std::vector<int>
MapConsistency::repairedMatches (const AnchorCheck& check, const std::vector<int>& group, const DescriptorMatrix& source_descriptors,
                                 const DescriptorMatrix& target_descriptors, const std::vector<int>& rows) const
{
  const auto dims = source_descriptors.cols ();
  const auto k = static_cast<Eigen::Index> (group.size ());
  const float w = static_cast<float> (options_.distance_weight);
  // Unreachable vertices stay far from everything in the distance part.
  const auto finite = [] (float d) { return std::isfinite (d) ? d : 10.0f; };
  DescriptorMatrix query (static_cast<Eigen::Index> (rows.size ()), dims + k);
  for (std::size_t r = 0; r < rows.size (); ++r)
  {
    const auto x = static_cast<Eigen::Index> (rows[r]);
    query.row (static_cast<Eigen::Index> (r)).head (dims) = source_descriptors.row (x);
    for (Eigen::Index c = 0; c < k; ++c)
      query (static_cast<Eigen::Index> (r), dims + c) = w * finite (anchor_fields_ (group[static_cast<std::size_t> (c)], x));
  }
  const auto n = target_descriptors.rows ();
  DescriptorMatrix reference (n, dims + k);
  reference.leftCols (dims) = target_descriptors;
  for (Eigen::Index c = 0; c < k; ++c)
    for (Eigen::Index y = 0; y < n; ++y)
      reference (y, dims + c) = w * finite (check.target_fields (group[static_cast<std::size_t> (c)], y));
  const std::vector<int> found = exactNearestNeighbours (query, reference, DescriptorMetric::Euclidean).index;
  std::vector<int> out (static_cast<std::size_t> (source_graph_->numVertices ()), -1);
  for (std::size_t r = 0; r < rows.size (); ++r)
    out[static_cast<std::size_t> (rows[r])] = found[r];
  return out;
}

} // namespace sgsoft
} // namespace pcl

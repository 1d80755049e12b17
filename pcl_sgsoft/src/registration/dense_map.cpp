#include <pcl_sgsoft/registration/dense_map.h>
#include <pcl_sgsoft/registration/map_consistency.h>
#include <pcl_sgsoft/registration/map_orientation.h>

#include "../blas_threads.h"
#include "../stopwatch.h"

#include <limits>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

/** The source's nearest descriptors among the target's, for every source vertex, or, when the map
 * is refined and the whole raw map is not asked for, for the vertices refinement reads (the
 * others -1): for a 5k shape 1500 rows instead of 5000, a search that was a third of matching. */
std::vector<int>
initialMap (const DescriptorMatrix& source_descriptors, const DescriptorMatrix& target_descriptors, const DenseMapOptions& o)
{
  const auto n = source_descriptors.rows ();
  if (!o.refine || o.whole_raw_map)
    return exactNearestNeighbours (source_descriptors, target_descriptors, o.metric).index;
  const std::vector<int> rows = zoomOutSourceSample (static_cast<int> (n), o.zoomout);
  if (static_cast<Eigen::Index> (rows.size ()) == n)
    return exactNearestNeighbours (source_descriptors, target_descriptors, o.metric).index;
  DescriptorMatrix query (static_cast<Eigen::Index> (rows.size ()), source_descriptors.cols ());
  for (std::size_t i = 0; i < rows.size (); ++i)
    query.row (static_cast<Eigen::Index> (i)) = source_descriptors.row (rows[i]);
  const std::vector<int> found = exactNearestNeighbours (query, target_descriptors, o.metric).index;
  std::vector<int> map (static_cast<std::size_t> (n), -1);
  for (std::size_t i = 0; i < rows.size (); ++i)
    map[static_cast<std::size_t> (rows[i])] = found[i];
  return map;
}

std::vector<int>
refined (const DescribedShape& source, const DescribedShape& target, const std::vector<int>& map,
         const DenseMapOptions& o, const DescriptorMatrix& source_descriptors, ZoomOutCells& target_cells,
         int* basis_size = nullptr)
{
  if (!o.refine)
    return map;
  if (source.basis.vectors.rows () != source.descriptors.rows () ||
      target.basis.vectors.rows () != target.descriptors.rows ())
    throw std::invalid_argument ("denseMap: refinement needs a Laplacian basis of every vertex of both shapes");
  ZoomOutOptions z = o.zoomout;
  const int available = static_cast<int> (std::min (source.basis.vectors.cols (), target.basis.vectors.cols ()));
  z.final_size = std::min (z.final_size, available);
  z.initial_size = std::min (z.initial_size, z.final_size);
  if (basis_size)
    *basis_size = z.final_size;
  // The descriptor guide is weighted for unit descriptors; histogram descriptors (FPFH, SHOT)
  // are refined by the spectral embedding alone.
  if (o.metric != DescriptorMetric::Cosine)
    return zoomOut (source.basis, target.basis, map, z, nullptr, nullptr, &target_cells);
  return zoomOut (source.basis, target.basis, map, z, &source_descriptors, &target.descriptors, &target_cells);
}

/** \a f low-passed through the first \a k eigenfunctions: Phi_k Phi_k^T M f. */
Eigen::VectorXd
lowPass (const Eigenpairs& basis, const Eigen::VectorXd& f, int k)
{
  k = std::min<int> (k, static_cast<int> (basis.vectors.cols ()));
  const auto phi = basis.vectors.leftCols (k);
  return phi * (phi.transpose () * basis.mass.cwiseProduct (f));
}

/** Each source vertex's match from \a a or \a b, whichever keeps orientation better around it. */
std::vector<int>
combinedByRegion (const DescribedShape& source, const DescribedShape& target, const std::vector<int>& a,
                  const std::vector<int>& b, int region_basis)
{
  const Eigen::VectorXd votes_a = lowPass (source.basis, vertexOrientation (*source.surface, *target.surface, a), region_basis);
  const Eigen::VectorXd votes_b = lowPass (source.basis, vertexOrientation (*source.surface, *target.surface, b), region_basis);
  std::vector<int> out (a.size ());
  for (std::size_t x = 0; x < a.size (); ++x)
    out[x] = votes_a[static_cast<Eigen::Index> (x)] >= votes_b[static_cast<Eigen::Index> (x)] ? a[x] : b[x];
  return out;
}

/** The left-right decision (dense_map.h) on \a out's refined map. Returns whether it scored the
 * orientation of the map it leaves in \a out (DenseMap::orientation). */
bool
decideLeftRight (const DescribedShape& source, const DescribedShape& target, const DenseMapOptions& o,
                 const MirroredDescriptors& mirrored, ZoomOutCells& target_cells, DenseMap& out)
{
  if (!source.surface || !target.surface || !o.left_right || !mirrored)
    return false;
  struct Timer
  {
    DenseMap& out;
    Clock::time_point start;
    ~Timer () { out.seconds_decision = secondsSince (start); }
  } timer{out, Clock::now ()};
  out.orientation = out.direct_orientation = mapOrientation (*source.surface, *target.surface, out.source_to_target).score ();
  if (o.min_orientation < 1.0 && out.orientation >= o.min_orientation)
    return true;
  const DescriptorMatrix mirror = mirrored ();
  if (mirror.rows () != source.descriptors.rows () || source.basis.vectors.rows () != source.descriptors.rows ())
    return true; // no mirrored descriptors or no basis to be had: keep the map
  out.tried_alternative = true;

  std::vector<int> flipped =
      refined (source, target, initialMap (mirror, target.descriptors, o), o, mirror, target_cells);
  std::vector<int> combined =
      refined (source, target, combinedByRegion (source, target, out.source_to_target, flipped, o.region_basis), o,
               source.descriptors, target_cells);
  std::vector<int> direct = std::move (out.source_to_target);
  const double flipped_score = mapOrientation (*source.surface, *target.surface, flipped).score ();
  const double combined_score = mapOrientation (*source.surface, *target.surface, combined).score ();
  out.candidate_orientations = {out.direct_orientation, flipped_score, combined_score};

  out.choice = MapChoice::Direct;
  double best = out.direct_orientation;
  if (flipped_score > best)
  {
    out.choice = MapChoice::Mirrored;
    best = flipped_score;
  }
  if (combined_score > best)
  {
    out.choice = MapChoice::Combined;
    best = combined_score;
  }
  out.orientation = best;
  std::vector<int>* candidates[] = {&direct, &flipped, &combined};
  for (int c = 0; c < 3; ++c)
    if (c == static_cast<int> (out.choice))
      out.source_to_target = std::move (*candidates[c]);
    else
      out.others.push_back (std::move (*candidates[c]));
  return true;
}

/** The anchor check (map_consistency.h) of \a out's map and, when anchors disagree, its repair,
 * refined like the others; the repair is kept when its anchors disagree less. \a orientation_known:
 * DenseMap::orientation already scores \a out's map (the decision ran). */
void
checkConsistency (const DescribedShape& source, const DescribedShape& target, const DenseMapOptions& o,
                  ZoomOutCells& target_cells, bool orientation_known, DenseMap& out)
{
  if (!o.consistency.enabled || !o.refine || !source.surface || !target.surface ||
      source.basis.vectors.rows () != source.descriptors.rows () || o.metric != DescriptorMetric::Cosine)
    return;
  const auto t = Clock::now ();
  const MapConsistency consistency (*source.surface, *target.surface, o.consistency);
  const AnchorCheck before = consistency.check (out.source_to_target);
  out.consistency_checked = true;
  out.distortion = out.distortion_before = before.mean_distortion;
  if (before.allConsistent () || before.mean_distortion < o.consistency.repair_above)
  {
    out.seconds_consistency = secondsSince (t);
    return;
  }
  const auto orientation = [&] (const std::vector<int>& m) {
    return mapOrientation (*source.surface, *target.surface, m).score ();
  };
  out.weighed.push_back ({out.source_to_target, before.mean_distortion,
                          orientation_known ? out.orientation : orientation (out.source_to_target)});
  const std::vector<int> rows = zoomOutSourceSample (static_cast<int> (source.descriptors.rows ()), o.zoomout);
  for (const std::vector<int>* group : {&before.consistent, &before.second_group})
  {
    if (group->size () < 4)
      continue;
    std::vector<int> repaired = refined (
        source, target, consistency.repairedMatches (before, *group, source.descriptors, target.descriptors, rows), o,
        source.descriptors, target_cells);
    const double d = consistency.check (repaired).mean_distortion;
    const double r = orientation (repaired);
    out.weighed.push_back ({std::move (repaired), d, r});
  }
  // Choice rule (ConsistencyOptions::orientation_margin): the least distorted of the maps whose
  // orientation score is within the margin of the best.
  double best_orientation = -2.0;
  for (const auto& w : out.weighed)
    best_orientation = std::max (best_orientation, w.orientation);
  std::size_t chosen = 0;
  for (std::size_t k = 0; k < out.weighed.size (); ++k)
    if (out.weighed[k].orientation >= best_orientation - o.consistency.orientation_margin &&
        (out.weighed[chosen].orientation < best_orientation - o.consistency.orientation_margin ||
         out.weighed[k].distortion < out.weighed[chosen].distortion))
      chosen = k;
  if (chosen > 0)
  {
    out.repaired = true;
    out.distortion = out.weighed[chosen].distortion;
    out.orientation = out.weighed[chosen].orientation;
    out.unrepaired = std::move (out.source_to_target);
    out.source_to_target = out.weighed[chosen].map;
  }
  out.seconds_consistency = secondsSince (t);
}

} // namespace

DenseMap
denseMap (const DescribedShape& source, const DescribedShape& target, const DenseMapOptions& o,
          const MirroredDescriptors& mirrored)
{
  const ScopedSearchThreads threads; // once for all the searches below
  DenseMap out;
  auto t = Clock::now ();
  out.raw = initialMap (source.descriptors, target.descriptors, o);
  out.seconds_search = secondsSince (t);
  t = Clock::now ();
  ZoomOutCells target_cells; // made by the first refinement, reused by the candidates'
  out.source_to_target = refined (source, target, out.raw, o, source.descriptors, target_cells, &out.basis_size);
  out.seconds_refine = secondsSince (t);
  const bool orientation_known = decideLeftRight (source, target, o, mirrored, target_cells, out);
  checkConsistency (source, target, o, target_cells, orientation_known, out);
  return out;
}

DenseMapOptions
withAnchorCheck (DenseMapOptions options)
{
  if (!options.consistency.enabled)
  {
    options.consistency.enabled = true;
    options.consistency.repair_above = std::numeric_limits<double>::infinity ();
  }
  return options;
}

} // namespace sgsoft
} // namespace pcl

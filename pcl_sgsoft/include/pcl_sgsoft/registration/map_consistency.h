/**
 * \file map_consistency.h
 * \brief Whether a map keeps geodesic distances between anchor points, and a repair of the parts
 * that do not.
 *
 * Orientation (map_orientation.h) catches a limb matched to its mirror limb only when the swap
 * reverses the winding. A limb matched to the other side turned about its own axis keeps the
 * winding, and such maps are smooth, so neither the orientation score nor refinement notices
 * them. What they cannot keep is distance: the left hand is farther from the right foot than
 * from the left one, on every body. A few anchors spread over the source (geodesic farthest
 * points) and their images tell which anchors the map carries consistently: those whose
 * distances to the others agree on both shapes. The repair matches again with each vertex's
 * distances to the consistent anchors beside its descriptor, so a vertex goes to the side its
 * distances say; refinement then smooths the result (dense_map.h).
 */
#pragma once

#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/geodesics/geodesic_solver.h>
#include <pcl_sgsoft/mesh/surface.h>

#include <memory>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief The anchor check and its repair. */
struct ConsistencyOptions
{
  bool enabled = false; ///< check every map and repair it when anchors disagree
  int anchors = 16;    ///< geodesic farthest points on the source
  /** An anchor is consistent when its distances to the other consistent anchors differ on the two
   * shapes by at most this much on average. Distances are in units of each shape's mean distance
   * from the anchors (or their images) to all vertices, which holds for meshes and clouds alike. */
  double max_anchor_distortion = 0.08;
  /** Repairs are made only for maps whose mean distortion (AnchorCheck::mean_distortion) is at
   * least this: right maps between FAUST bodies are at 0.02-0.09, and on validation pairs the
   * repairs that helped were of maps at 0.065 and above (docs/RESEARCH.md). */
  double repair_above = 0.065;
  /** Weight of the distances to the consistent anchors (same units) against unit descriptors in
   * the repair's matching. */
  double distance_weight = 4.0;
  /** Of the decided map and its repairs, the least distorted is kept among those whose orientation
   * score is within this margin of the best one's. */
  double orientation_margin = 0.05;
};

/** \brief How well a map keeps the anchors' distances. */
struct AnchorCheck
{
  std::vector<int> consistent;     ///< the largest consistent group: positions among the anchors, ascending
  /** The same for the others, when at least 4 of them agree among themselves: a map that swaps a
   * whole half of the body has two groups, and which one is right takes orientation to tell. */
  std::vector<int> second_group;
  double mean_distortion = 0.0;    ///< over all anchor pairs
  DistanceMatrix target_fields;    ///< distances on the target from each anchor's image
  bool allConsistent () const { return consistent.size () == static_cast<std::size_t> (target_fields.rows ()); }
};

/** \brief Geodesic graphs of two shapes (mesh edges, or a k-NN graph of a cloud) and the source's
 * anchors, made once per pair; checks and repairs maps between them. */
class MapConsistency
{
public:
  MapConsistency (const Surface& source, const Surface& target, const ConsistencyOptions& options = ConsistencyOptions ());
  ~MapConsistency ();

  /** \brief The anchors' distortion under \a map (one target vertex per source vertex).
   * \throws std::invalid_argument when \a map does not fit the shapes */
  AnchorCheck
  check (const std::vector<int>& map) const;

  /** \brief New matches for the source vertices \a rows (the others -1): nearest target vertex in
   * descriptor plus distances to the anchors \a group of \a check (and to their images). */
  std::vector<int>
  repairedMatches (const AnchorCheck& check, const std::vector<int>& group, const DescriptorMatrix& source_descriptors,
                   const DescriptorMatrix& target_descriptors, const std::vector<int>& rows) const;

private:
  ConsistencyOptions options_;
  std::unique_ptr<GeodesicSolver> source_graph_, target_graph_;
  std::vector<int> anchors_;
  DistanceMatrix anchor_fields_; ///< anchors x source vertices, in the source's unit
};

} // namespace sgsoft
} // namespace pcl

/**
 * \file dense_map.h
 * \brief From two shapes' descriptors to a dense vertex map: nearest neighbours, spectral
 * refinement (zoomOut()) and a test-time left-right decision.
 *
 * The left-right decision: a body and its mirror image are intrinsically alike, so a
 * descriptor map that took the wrong side is as smooth as the right one, and refinement keeps
 * it. What tells them apart is orientation (mapOrientation()): the true map keeps the winding
 * of the surface, a left-right swap reverses it. When the refined map reverses orientation, the
 * matcher also maps the source's mirror image (its descriptors as the network gives them for the
 * mirrored shape, which label every vertex as the other side) and refines that map too. Maps
 * that swap only some limbs are common, so it also builds a third map region by region: each
 * source vertex takes its match from whichever of the two maps keeps orientation around it
 * (per-vertex votes of vertexOrientation(), smoothed by projecting them on the first
 * \a region_basis eigenfunctions), and that combination is refined again. Of the three, the map
 * with the best orientation score is returned. Maps that already keep orientation well
 * (DenseMapOptions::min_orientation) are returned as they are, without the alternatives.
 *
 * Last, the anchor check (map_consistency.h) catches limbs matched to the other side in a way that
 * keeps orientation, and repairs them.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/registration/map_consistency.h>
#include <pcl_sgsoft/registration/spectral_refinement.h>

#include <functional>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief One shape as the matcher sees it. */
struct DescribedShape
{
  const Surface* surface = nullptr; ///< needed for the left-right decision (orientation)
  DescriptorMatrix descriptors;     ///< one unit row per vertex
  Eigenpairs basis;                 ///< Laplacian eigenpairs; needed for refinement
};

/** \brief What happens after the nearest neighbours. */
struct DenseMapOptions
{
  DescriptorMetric metric = DescriptorMetric::Cosine; ///< how the descriptors are compared
  bool refine = true; ///< ZoomOut with \a zoomout
  /** Search every source vertex's nearest descriptor before refinement, so that DenseMap::raw is
   * whole (the harness reports raw figures). Otherwise refinement searches only the vertices it
   * reads, and its result is the same. */
  bool whole_raw_map = false;
  ZoomOutOptions zoomout;
  bool left_right = false; ///< make the left-right decision (needs surfaces and mirrored descriptors)
  /** ... only when the (refined) map's orientation score is below this (+1 keeps orientation
   * everywhere, -1 reverses it everywhere; 1 = always). Right maps between FAUST bodies score
   * 0.65-0.89, and maps that swap a side score lower; 0.6 was chosen on validation pairs (the
   * best mean error of the thresholds tried, docs/BENCHMARKS.md), and spares most pairs the
   * mirrored network pass and the two extra refinements. */
  double min_orientation = 0.6;
  int region_basis = 30; ///< eigenfunctions that smooth the per-vertex orientation votes
  /** The anchor check after the decision (map_consistency.h): needs refinement, both surfaces and
   * cosine descriptors. */
  ConsistencyOptions consistency;
};

/** \brief Which candidate the left-right decision returned. */
enum class MapChoice
{
  Direct,   ///< the (refined) descriptor map
  Mirrored, ///< the (refined) map of the source's mirror image
  Combined  ///< region by region from the two, refined
};

/** \brief A dense map and how it was decided. */
struct DenseMap
{
  std::vector<int> source_to_target;
  /** The nearest-neighbour map before refinement and decision. With refinement and without
   * DenseMapOptions::whole_raw_map only ZoomOut's sample is searched (zoomOutSourceSample(), the
   * vertices refinement reads) and the other entries are -1. */
  std::vector<int> raw;
  double orientation = 0.0;  ///< mapOrientation() score of the returned map (0 without surfaces)
  bool tried_alternative = false; ///< the mirrored and combined candidates were made
  MapChoice choice = MapChoice::Direct;
  double direct_orientation = 0.0; ///< score of the direct candidate
  /** Orientation scores of the direct, mirrored and combined candidates, when they were made. */
  std::vector<double> candidate_orientations;
  /** The candidates not returned, when the alternatives were tried. */
  std::vector<std::vector<int>> others;
  /** Eigenfunctions of refinement's last step: ZoomOutOptions::final_size, or fewer when a
   * shape's basis holds fewer (0 without refinement). */
  int basis_size = 0;
  bool consistency_checked = false; ///< the anchor check ran
  bool repaired = false;            ///< ... and returned, because its anchors disagree less
  double distortion_before = 0.0;   ///< AnchorCheck::mean_distortion of the decided map
  double distortion = 0.0;          ///< ... of the returned map
  std::vector<int> unrepaired;      ///< the decided map, when the repair replaced it
  /** Every map the anchor check weighed (the decided one first), with its distortion and
   * orientation score, for studying the check; empty when no repair was made. */
  struct Weighed
  {
    std::vector<int> map;
    double distortion = 0.0, orientation = 0.0;
  };
  std::vector<Weighed> weighed;
  double seconds_search = 0, seconds_refine = 0, seconds_decision = 0, seconds_consistency = 0;
};

/** \brief \a options with the anchor check on, so that maps can be weighed by their distortion
 * (choosing between two models' maps); it repairs only if \a options already asked for the check. */
DenseMapOptions
withAnchorCheck (DenseMapOptions options);

/** \brief Descriptors of the source's mirror image, computed only when the decision needs them. */
using MirroredDescriptors = std::function<DescriptorMatrix ()>;

/** \brief Nearest neighbours of the source's descriptors among the target's, then, as \a options
 * say, refinement and the left-right decision (which needs both surfaces and \a mirrored).
 * \throws std::invalid_argument when refinement is asked for shapes without a basis */
DenseMap
denseMap (const DescribedShape& source, const DescribedShape& target, const DenseMapOptions& options = DenseMapOptions (),
          const MirroredDescriptors& mirrored = MirroredDescriptors ());

} // namespace sgsoft
} // namespace pcl

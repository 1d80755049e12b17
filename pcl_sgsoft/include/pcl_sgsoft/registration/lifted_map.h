/**
 * \file lifted_map.h
 * \brief From a map between two working proxies to a map between the full-resolution shapes,
 * without ever comparing every vertex with every vertex.
 *
 * Two ways, both searching each source vertex only near where the proxy map sends it, so that
 * work and memory grow with the number of vertices, not with their product:
 * - liftedMap(): a coarse-to-fine descriptor search. Candidates are the target vertices owned
 *   by (traced mostly to) the proxy vertices around the image of the source vertex's own proxy
 *   vertex and around the images of that vertex's proxy neighbours; the best descriptor (cosine)
 *   among them wins. This is what the raw nearest-neighbour map becomes at full resolution, and
 *   liftedSearchRecall() measures its agreement with exact search.
 * - liftedMapByPosition(): a refined proxy map carried over as it is. The source vertex's
 *   anchors are sent through the proxy map and their images blended with the vertex's lifting
 *   weights; the nearest target vertex among those the images own (or their proxy neighbours)
 *   wins. A descriptor search here would undo part of the refinement (measured on generated
 *   ~100k-vertex bodies: mean error 1.96 by position, 2.09 by descriptors within one ring).
 */
#pragma once

#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/mesh/working_proxy.h>
#include <pcl_sgsoft/registration/dense_map.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief A full-resolution shape seen through its proxy. */
struct LiftedShape
{
  const WorkingProxy* proxy = nullptr; ///< how the shape's vertices sit on the proxy
  DescriptorMatrix descriptors;        ///< unit descriptors of every original vertex (liftRows())
  const Surface* surface = nullptr;    ///< the full-resolution shape (target of liftedMapByPosition())
};

/** \brief The full-resolution map guided by \a proxy_map (source proxy vertex -> target proxy
 * vertex). \a rings: how far around each image (in proxy edges) candidates are taken. */
NearestNeighbours
liftedMap (const LiftedShape& source, const LiftedShape& target, const std::vector<int>& proxy_map, int rings = 1);

/** \brief The full-resolution map that follows \a proxy_map (source proxy vertex -> target proxy
 * vertex) by position; needs target.surface. Scores are the descriptors' cosines when both shapes
 * have descriptors, else 0. */
NearestNeighbours
liftedMapByPosition (const LiftedShape& source, const LiftedShape& target, const std::vector<int>& proxy_map);

/** \brief A dense map made between proxies with \a options, carried to every vertex: followed by
 * position when it was refined or decided (liftedMapByPosition()), by a descriptor search when it
 * is the plain nearest-neighbour map (liftedMap()). */
std::vector<int>
liftedDenseMap (const LiftedShape& source, const LiftedShape& target, const std::vector<int>& proxy_map,
                const DenseMapOptions& options);

/** \brief The share of \a samples source vertices (spread evenly over the shape) whose lifted
 * match (\a map) is also their exact cosine nearest neighbour among all target descriptors. */
double
liftedSearchRecall (const LiftedShape& source, const LiftedShape& target, const std::vector<int>& map, int samples = 2000);

} // namespace sgsoft
} // namespace pcl

/**
 * \file map_orientation.h
 * \brief Whether a vertex map keeps the surface's orientation or reverses it (a left-right swap).
 *
 * A body and its mirror image are intrinsically alike, so a map that swaps left and right
 * distorts distances no more than the right one; what tells them apart is orientation. The
 * true map between two outward-oriented surfaces keeps the winding of small triangles (seen
 * from outside); a swap of the two sides reverses it everywhere.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Triangles whose winding a map keeps and reverses. */
struct MapOrientation
{
  long kept = 0;     ///< mapped triangles with the same winding on the target as on the source
  long reversed = 0; ///< mapped triangles with the opposite winding
  /** \brief (kept - reversed) / (kept + reversed): +1 orientation-preserving, -1 reversing, 0 when
   * no triangle could be judged. */
  double score () const { return kept + reversed > 0 ? static_cast<double> (kept - reversed) / (kept + reversed) : 0.0; }
};

/** \brief Votes of the source's triangles (its faces, or a local triangulation of a cloud): each
 * triangle (a, b, c) goes to (map[a], map[b], map[c]) on the target, and its winding there, against
 * the target's outward normals (vertex normals of a mesh, propagated normals of a cloud), is
 * compared with its winding on the source. Triangles whose corners meet on the target are skipped.
 * \throws std::invalid_argument when \a map has not one entry per source vertex or names a
 *         vertex the target does not have */
MapOrientation
mapOrientation (const Surface& source, const Surface& target, const std::vector<int>& map);

/** \brief The same votes per source vertex: the mean over the triangles at each vertex of +1 (kept)
 * or -1 (reversed); 0 where no triangle could be judged. Where a map swaps left and right on a
 * part of the body only, these say which part. */
Eigen::VectorXd
vertexOrientation (const Surface& source, const Surface& target, const std::vector<int>& map);

} // namespace sgsoft
} // namespace pcl

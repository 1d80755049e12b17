/**
 * \file graph_geodesics.h
 * \brief Approximate geodesics on a bare point cloud: shortest paths in a k-NN graph.
 */
#pragma once

#include <pcl_sgsoft/geodesics/geodesic_solver.h>

#include <utility>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Shortest paths in the symmetrised k-nearest-neighbour graph of the points,
 * edges weighted by Euclidean length.
 *
 * A documented approximation of surface geodesics for clouds without
 * connectivity: it overestimates by the zig-zag of graph paths (a few percent
 * for k around 10 on evenly sampled surfaces) and can short-cut between
 * surface sheets closer than the k-NN radius. A graph with several components
 * is rejected with SurfaceError (raise k, or clean the cloud) unless
 * \a bridge_components is set: then each smaller piece is joined to the rest by
 * its shortest gap, one edge at a time (a scan that falls apart at a cut or an
 * occlusion keeps working; distances across a gap are straight-line).
 */
class GraphGeodesics : public GeodesicSolver
{
public:
  explicit GraphGeodesics (const Surface& surface, int k = 10, bool bridge_components = false);

  /** \brief Shortest paths along a mesh's edges instead (no short cuts between parts that touch
   * in space, such as an arm against the side, which a k-NN graph takes). A mesh in several
   * pieces is accepted: vertices another piece cannot reach are at infinity. */
  static GraphGeodesics
  alongMeshEdges (const Surface& mesh);

  int
  numVertices () const override
  {
    return static_cast<int> (adjacency_.size ());
  }

  using GeodesicSolver::distancesFrom;
  Eigen::VectorXd
  distancesFrom (const std::vector<int>& sources) const override;

private:
  GraphGeodesics () = default;

  /** Adds the shortest edge from every piece but the largest to the rest, until one piece is left. */
  void
  bridgeComponents (const Surface& surface);

  std::vector<std::vector<std::pair<int, double>>> adjacency_;
};

} // namespace sgsoft
} // namespace pcl

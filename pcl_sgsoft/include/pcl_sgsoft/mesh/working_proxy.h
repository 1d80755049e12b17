/**
 * \file working_proxy.h
 * \brief A large shape's working-resolution proxy: a simplified surface of about the size the
 * model was trained on, with every original vertex traced to a location on it.
 *
 * The network sees the proxy; what it says there is carried back to every original vertex by the
 * proxy's lifting weights (liftRows()). Meshes are simplified by edge collapse (CGAL's
 * Lindstrom-Turk placement), and each original vertex is traced to the closest point of the
 * proxy: three proxy corners and their barycentric weights. Bare point clouds are subsampled
 * on a voxel grid whose size is searched for the requested count (the input point nearest
 * each occupied voxel's centroid stays), and each original point takes its three nearest proxy
 * points with inverse squared-distance weights.
 *
 * The closest-point tracing is the known weak spot: where two sheets of the surface lie closer
 * than the proxy's edge length (fingers pressed together, an arm against the body), a vertex
 * can be traced to the other sheet.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief The working resolution: how large the network's view of a shape may be. */
struct WorkingResolutionOptions
{
  /** Shapes with more vertices than this are described through a proxy of this many vertices;
   * smaller ones as they are. 0 turns proxies off (every shape is described as it is). */
  int vertices = 8000;
};

/** \brief A simplified stand-in for a surface, and how every original vertex sits on it. */
struct WorkingProxy
{
  Surface surface; ///< the proxy (a mesh for a mesh, a cloud for a cloud), validated (its pieces kept)
  /** For each original vertex, three proxy vertices (repeated when fewer matter) ... */
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> anchors;
  /** ... and their weights (non-negative, summing to 1; the first is the largest). */
  Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> weights;
  /** Proxy vertex neighbours (mesh edges; for clouds the 8 nearest proxy points), for searches
   * that start from a proxy vertex and look around it. */
  std::vector<std::vector<int>> neighbours;
  /** True when the proxy is the shape itself (anchors i, weights 1, 0, 0). */
  bool identity = false;

  int originalVertices () const { return static_cast<int> (anchors.rows ()); }
};

/** \brief Whether \a surface is larger than the working resolution. */
bool
needsWorkingProxy (const Surface& surface, const WorkingResolutionOptions& options);

/** \brief The proxy of a validated \a surface at \a options.vertices (about that many: edge
 * collapse and voxels stop near, not at, the count).
 * \throws SurfaceError naming surface.origin when the surface cannot be simplified. */
WorkingProxy
buildWorkingProxy (const Surface& surface, const WorkingResolutionOptions& options);

/** \brief The shape as its own proxy (for matching a small shape against a proxied one). */
WorkingProxy
identityProxy (const Surface& surface);

/** \brief Rows at the proxy's vertices carried to every original vertex: the weighted sum of
 * its anchors' rows, renormalised to unit length when \a unit. */
Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
liftRows (const WorkingProxy& proxy, const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& rows,
          bool unit);

} // namespace sgsoft
} // namespace pcl

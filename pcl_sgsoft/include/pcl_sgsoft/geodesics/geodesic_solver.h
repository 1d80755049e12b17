/**
 * \file geodesic_solver.h
 * \brief The interface every geodesic distance backend implements.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Row-major float matrix: one row per source, one column per vertex. */
using DistanceMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/** \brief Geodesic distances on one fixed surface. Expensive set-up (factorisation,
 * graph building) happens once in the constructor; every query reuses it.
 * A solver is not thread-safe: use one per thread. */
class GeodesicSolver
{
public:
  using Ptr = std::shared_ptr<GeodesicSolver>;
  using ConstPtr = std::shared_ptr<const GeodesicSolver>;

  virtual ~GeodesicSolver () = default;

  /** \brief Number of vertices of the surface. */
  virtual int
  numVertices () const = 0;

  /** \brief Distance from the nearest of \a sources to every vertex. */
  virtual Eigen::VectorXd
  distancesFrom (const std::vector<int>& sources) const = 0;

  /** \brief Distance from one source to every vertex. */
  Eigen::VectorXd
  distancesFrom (int source) const
  {
    return distancesFrom (std::vector<int>{source});
  }

  /** \brief Dense matrix of distances, row s holding the distances from sources[s]. */
  DistanceMatrix
  distanceMatrix (const std::vector<int>& sources) const;

  /** \brief All-pairs distances (N x N); meant for small meshes (N of a few thousand). */
  DistanceMatrix
  allPairs () const;

protected:
  void
  checkSources (const std::vector<int>& sources) const;
};

/** \brief The natural solver for a surface: the heat method for meshes,
 * k-NN graph shortest paths for point clouds (pieces joined by their shortest gaps). */
GeodesicSolver::Ptr
makeGeodesicSolver (const Surface& surface);

} // namespace sgsoft
} // namespace pcl

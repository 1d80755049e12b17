/**
 * \file grouping.h
 * \brief Geodesic grouping (patches around centres) and ungrouping (centres back to vertices).
 */
#pragma once

#include <pcl_sgsoft/geodesics/geodesic_solver.h>

#include <Eigen/Core>

namespace pcl {
namespace sgsoft {

using IndexMatrix = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using WeightMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/** \brief The M geodesically nearest vertices of each centre (paper, eq. TopM).
 * \param centre_distances G x N distances from each centre to every vertex
 * \return G x M vertex indices, each row sorted from nearest to farthest */
IndexMatrix
groupVertices (const DistanceMatrix& centre_distances, int group_size);

/** \brief For every vertex, its k geodesically nearest centres and normalised interpolation weights. */
struct UngroupingWeights
{
  IndexMatrix centres;  ///< N x k centre indices (rows of the distance matrix)
  WeightMatrix weights; ///< N x k, each row sums to 1
};

/** \brief Ungrouping weights w = 1 / (d^p + eps), normalised per vertex (paper, eq. ungroup).
 * \a eps keeps a vertex that is itself a centre finite; distances are in the
 * surface's units, so pass shapes normalised to unit area for a scale-free eps. */
UngroupingWeights
ungroupingWeights (const DistanceMatrix& centre_distances, int k, double power = 2.0, double eps = 1e-6);

} // namespace sgsoft
} // namespace pcl

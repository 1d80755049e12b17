/**
 * \file farthest_point_sampling.h
 * \brief Geodesic farthest-point sampling of patch centres.
 */
#pragma once

#include <pcl_sgsoft/geodesics/geodesic_solver.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief The centres chosen by farthest-point sampling and their distances to every vertex. */
struct FarthestPointSamples
{
  std::vector<int> centres;       ///< vertex index of each centre, in the order chosen
  DistanceMatrix distances;       ///< G x N: distance from centre g to every vertex
  double coverage_radius = 0.0;   ///< max over vertices of the distance to the nearest centre
};

/** \brief Picks \a count centres, each the vertex farthest (geodesically) from those already chosen.
 *
 * Deterministic: the first centre is the vertex farthest from vertex \a seed_vertex,
 * so the result does not depend on which vertex happens to be listed first
 * in any systematic way. One geodesic solve per centre; the distances are kept
 * because grouping and ungrouping need them.
 */
FarthestPointSamples
farthestPointSampling (const GeodesicSolver& solver, int count, int seed_vertex = 0);

} // namespace sgsoft
} // namespace pcl

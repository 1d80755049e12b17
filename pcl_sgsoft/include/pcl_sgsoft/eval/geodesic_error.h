/**
 * \file geodesic_error.h
 * \brief The benchmark metric: geodesic error on the target, in units of sqrt(target area).
 */
#pragma once

#include <pcl_sgsoft/geodesics/geodesic_solver.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Error of each ground-truth correspondence (s_k, t_k): the geodesic distance on
 * the target between map[s_k] and t_k, divided by sqrt(target area).
 * \param target_distances distances on the target with (at least) one row per vertex,
 *        row t holding the distances from vertex t (all-pairs matrix)
 * \param map for every source vertex, its matched target vertex */
std::vector<double>
geodesicErrors (const DistanceMatrix& target_distances, double target_sqrt_area, const std::vector<int>& map,
                const std::vector<int>& source_gt, const std::vector<int>& target_gt);

/** \brief Mean of \a values (0 for none). */
/** \brief geodesicErrors() for one pair without an all-pairs matrix: geodesics on \a target
 * (heat method, or graph geodesics for a cloud) from each distinct ground-truth target vertex only. */
std::vector<double>
geodesicErrorsOnSurface (const Surface& target, const std::vector<int>& map, const std::vector<int>& source_gt,
                         const std::vector<int>& target_gt);

double
mean (const std::vector<double>& values);

/** \brief Median of \a values (0 for none). */
double
median (std::vector<double> values);

/** \brief Fraction of \a errors at or below each threshold (the cumulative error curve). */
std::vector<double>
errorCurve (const std::vector<double>& errors, const std::vector<double>& thresholds);

/** \brief The thresholds used in reports: 0 to 0.25 sqrt(area) in 51 steps. */
std::vector<double>
defaultCurveThresholds ();

} // namespace sgsoft
} // namespace pcl

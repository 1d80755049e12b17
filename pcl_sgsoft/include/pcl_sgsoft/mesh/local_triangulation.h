/**
 * \file local_triangulation.h
 * \brief Umbrella triangles around every point of a bare cloud, for areas and a Laplacian.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

namespace pcl {
namespace sgsoft {

/** \brief For each point, its \a k nearest neighbours projected onto the point's PCA tangent
 * plane; the Delaunay neighbours among them (those whose bisectors bound the point's
 * Voronoi cell) make a fan of triangles around it (left open at a boundary). The result is
 * a triangle soup over the cloud's points in which every triangle of the local Delaunay
 * mesh appears about three times (once per corner's fan): divide areas and Laplacian
 * weights by 3. Coincident points are each other's neighbours in no triangle, and triangles
 * of three collinear points are left out: neither bounds any area.
 * \throws SurfaceError for fewer than k + 1 points. */
Surface
localTriangulation (const Surface& cloud, int k = 10);

/** \brief Number of fans each local triangle is counted in (the divisor for areas and weights). */
constexpr double kLocalTriangulationMultiplicity = 3.0;

} // namespace sgsoft
} // namespace pcl

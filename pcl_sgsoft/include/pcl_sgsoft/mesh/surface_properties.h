/**
 * \file surface_properties.h
 * \brief Per-vertex quantities of a triangle surface: areas, normals, mean curvature.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/Core>

namespace pcl {
namespace sgsoft {

/** \brief Area of every face. */
Eigen::VectorXd
faceAreas (const Surface& surface);

/** \brief Total surface area (sum of face areas). */
double
totalArea (const Surface& surface);

/** \brief Per-vertex area: one third of the area of each incident face (barycentric lumping). */
Eigen::VectorXd
vertexAreas (const Surface& surface);

/** \brief Area-weighted unit vertex normals (zero for vertices without faces). */
Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>
vertexNormals (const Surface& surface);

/** \brief Magnitude of the mean curvature |H| at each vertex, from the cotangent
 * Laplacian of the positions: |L x| / (2 A_i), with A_i the barycentric vertex area. */
Eigen::VectorXd
meanCurvatureMagnitude (const Surface& surface);

/** \brief sqrt of the surface area: exact for meshes, estimated from point spacing for clouds. */
double
surfaceScale (const Surface& surface);

/** \brief Translates the surface to its area-weighted centroid and scales it to unit total area.
 * \return the scale factor applied (1 / sqrt(original area)). */
double
normalizeToUnitArea (Surface& surface);

} // namespace sgsoft
} // namespace pcl

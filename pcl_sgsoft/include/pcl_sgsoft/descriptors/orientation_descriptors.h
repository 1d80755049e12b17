/**
 * \file orientation_descriptors.h
 * \brief Handedness from smooth intrinsic fields: n . (grad f x grad g) for pairs of spectral channels.
 *
 * HKS and WKS cannot tell a point from its mirror image; the moments in local frames can, but
 * at small radii they depend on how the surface is sampled. The signed angle between the
 * gradients of two smooth intrinsic functions (as in orientation-aware functional maps,
 * Ren et al. 2018) is a pseudo-scalar too: it changes sign under a reflection, is unchanged by
 * rotation, translation and uniform scale, and since the functions are smooth it barely
 * depends on the triangulation.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <utility>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Which pairs of spectral channels (0-based columns of [log HKS, log WKS]) give an
 * orientation channel each. Empty: none (models trained before these channels existed). */
struct OrientationOptions
{
  std::vector<std::pair<int, int>> pairs;
};

/** \brief A spread of smooth pairs (coarse HKS scales with low WKS energies, and a few
 * within-family pairs) for \a hks_scales HKS and \a wks_energies WKS channels. */
OrientationOptions
defaultOrientationPairs (int hks_scales, int wks_energies);

/** \brief Per-vertex gradient (3-vectors in the tangent plane) of each column of \a values,
 * from per-face linear gradients averaged over the incident faces by area. \a faces_source
 * gives the triangles: the surface itself for a mesh, a local triangulation for a cloud. */
std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>
vertexGradients (const Surface& faces_source, const DescriptorMatrix& values,
                 const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& normals);

/** \brief One column per pair (f, g): n . (grad f x grad g) / (|grad f| |grad g|), softened
 * where a gradient is small next to its typical size, so values lie in [-1, 1].
 * \param surface a mesh (vertex normals, its faces) or a cloud (propagated normals, local triangulation)
 * \param spectral the spectral channels of that surface, one row per vertex
 * \throws std::invalid_argument when a pair names a column \a spectral does not have */
DescriptorMatrix
orientationDescriptors (const Surface& surface, const DescriptorMatrix& spectral, const OrientationOptions& options);

} // namespace sgsoft
} // namespace pcl

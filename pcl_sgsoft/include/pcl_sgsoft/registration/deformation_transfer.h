/**
 * \file deformation_transfer.h
 * \brief A source's deformation carried onto a target through a dense correspondence.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief The target, deformed as the source deforms from \a source_rest to \a source_posed.
 *
 * Deformation transfer (Sumner and Popovic 2004) in its gradient-domain form: each source
 * triangle's deformation gradient T (its two edges and a scaled normal, rest to posed) is
 * averaged onto the source vertices by area, each target triangle takes the mean of the
 * gradients of the source vertices its corners are matched to, and the deformed target is the
 * least-squares fit, with the target's own connectivity, of the per-triangle gradients
 * T x P (P the rest triangle's tangent projector): one sparse symmetric solve, three right-hand
 * sides. The target keeps its proportions and takes the source's pose. The result is placed so
 * that its area-weighted centroid is that of \a target_rest moved by the source's mean
 * displacement.
 *
 * \param source_rest, source_posed  the same triangle mesh (same vertices and faces) before and after
 * \param target_rest  a triangle mesh
 * \param target_to_source  for every target vertex, its matched source vertex
 * \return the target's vertices after the transfer (its faces are unchanged)
 * \throws std::invalid_argument when the shapes or the map do not fit together */
Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>
transferDeformation (const Surface& source_rest, const Surface& source_posed, const Surface& target_rest,
                     const std::vector<int>& target_to_source);

} // namespace sgsoft
} // namespace pcl

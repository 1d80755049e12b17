/**
 * \file vertex_subset.h
 * \brief A surface restricted to some of its vertices.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Keeps the vertices flagged in \a keep (one flag per vertex) and the faces all of
 * whose corners are kept, renumbered in order. Surface::original_index maps each kept vertex
 * to its index before the call (composed with an existing original_index). */
void
keepVertices (Surface& surface, const std::vector<bool>& keep);

} // namespace sgsoft
} // namespace pcl

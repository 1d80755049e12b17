/**
 * \file vertex_split.h
 * \brief Makes every vertex manifold by giving each fan of faces its own copy of the vertex.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief A surface whose non-manifold vertices (where two or more fans of faces
 * touch only at the vertex) are split into one vertex per fan.
 *
 * Halfedge structures such as CGAL's Surface_mesh cannot hold such vertices.
 * Copies are appended after the original vertices, so vertex i < N keeps its index.
 * \param[out] original_of for every vertex of the result, the input vertex it copies */
Surface
splitNonManifoldVertices (const Surface& surface, std::vector<int>& original_of);

} // namespace sgsoft
} // namespace pcl

/**
 * \file surface_validation.h
 * \brief Checks a surface and applies the stated repair rules, or rejects it.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/mesh/surface_error.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief The default cap on the vertices a surface file may claim (faces: four times as many).
 * Larger files are refused with a clear error before anything is allocated; raise the cap with
 * ValidationOptions::max_vertices (the apps: --max-vertices). */
constexpr std::size_t kDefaultMaxVertices = 20000000;

/** \brief What validateSurface() repairs and what it rejects.
 *
 * Always rejected: no vertices, NaN/Inf coordinates, face indices out of range,
 * inconsistently oriented faces.
 * Repaired by default (and reported in ValidationReport): degenerate faces
 * (a repeated vertex or zero area) and duplicate faces are dropped; at an edge
 * shared by more than two faces (non-manifold), the first face using it in each
 * direction is kept and the others are dropped (vertices are never renumbered
 * by these rules). Each rule can be turned into a rejection instead.
 * Isolated vertices (in no face) are kept with zero area, so vertex indices
 * (and ground truth) stay valid; geodesic solvers reach them through their
 * Euclidean-nearest mesh vertex. remove_isolated_vertices removes them instead.
 * Several connected components are rejected unless keep_largest_component
 * asks to drop the smaller ones, or allow_components to keep them all (the
 * network inputs are then computed on the largest, and every other vertex takes
 * its Euclidean-nearest vertex there: see computeShapeInputs()). Removal renumbers vertices and records the
 * file's numbering in Surface::original_index.
 */
struct ValidationOptions
{
  bool drop_degenerate_faces = true;
  bool drop_duplicate_faces = true;
  bool drop_non_manifold_faces = true;
  bool remove_isolated_vertices = false;
  bool keep_largest_component = false;
  bool allow_components = false; ///< keep every component (keep_largest_component wins when both are set)
  std::size_t max_vertices = kDefaultMaxVertices; ///< loadSurface() refuses files claiming more
};

/** \brief What validateSurface() found and changed. */
struct ValidationReport
{
  int input_vertices = 0; ///< vertices before any removal (the file's count, for a loaded surface)
  int degenerate_faces_dropped = 0;
  int duplicate_faces_dropped = 0;
  int non_manifold_faces_dropped = 0;
  int isolated_vertices_removed = 0;
  int isolated_vertices_kept = 0;
  int component_vertices_removed = 0;
  int components = 1;
  std::vector<std::string> notes; ///< one human-readable line per repair
};

/** \brief Validates \a surface in place, repairing what \a options allow.
 * \throws SurfaceError naming surface.origin, the problem and the count. */
ValidationReport
validateSurface (Surface& surface, const ValidationOptions& options = ValidationOptions ());

/** \brief Connected component id of every vertex (faces only; point clouds give one component per vertex). */
std::vector<int>
connectedComponents (const Surface& surface, int* count = nullptr);

} // namespace sgsoft
} // namespace pcl

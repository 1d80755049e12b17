/**
 * \file surface_io.h
 * \brief Reading and writing surfaces: OFF, OBJ, PLY (meshes) and PCD, face-less PLY (clouds).
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/mesh/surface_validation.h>

#include <string>

namespace pcl {
namespace sgsoft {

/** \brief Reads a surface by file extension (.off, .obj, .ply, .pcd).
 *
 * Polygons (quads and larger) are fan-triangulated. The result is validated
 * and repaired with \a options (see surface_validation.h); anything that cannot
 * be repaired raises SurfaceError naming the file and the problem. \a report, when given,
 * receives what validation found and changed.
 */
Surface
loadSurface (const std::string& path, const ValidationOptions& options = ValidationOptions (),
             ValidationReport* report = nullptr);

/** \brief Reads a surface without validating it (for tools that inspect broken files). */
Surface
readSurfaceUnchecked (const std::string& path);

/** \brief Writes an OFF file (vertices and faces). */
void
saveOff (const std::string& path, const Surface& surface);

/** \brief Writes an ASCII PLY file, with per-vertex colours when \a rgb has one row per vertex. */
void
savePly (const std::string& path, const Surface& surface,
         const Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor>& rgb = {});

} // namespace sgsoft
} // namespace pcl

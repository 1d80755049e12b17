/**
 * \file surface_io.h
 * \brief Reading and writing surfaces: OFF, OBJ, PLY (meshes) and PCD, face-less PLY (clouds).
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/mesh/surface_validation.h>

#include <ostream>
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

/** \brief Reads a surface without validating it (for tools that inspect broken files).
 * Files claiming more than \a max_vertices vertices (or four times as many faces), or more than
 * their bytes can hold, are refused before anything is allocated. */
Surface
readSurfaceUnchecked (const std::string& path, std::size_t max_vertices = kDefaultMaxVertices);

/** \brief Writes an OFF file (vertices and faces), atomically (see atomic_file.h). */
void
saveOff (const std::string& path, const Surface& surface);

/** \brief Writes an ASCII PLY file, with per-vertex colours when \a rgb has one row per vertex
 * (atomically, see atomic_file.h). */
void
savePly (const std::string& path, const Surface& surface,
         const Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor>& rgb = {});

/** \brief The OFF text of \a surface on a stream. */
void
writeOff (std::ostream& out, const Surface& surface);

/** \brief The ASCII PLY text of \a surface on a stream (colours as in savePly). */
void
writePly (std::ostream& out, const Surface& surface,
          const Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor>& rgb = {});

} // namespace sgsoft
} // namespace pcl

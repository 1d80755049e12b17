// Checks of the sizes a surface file's header claims, made before any reader allocates for
// them: a header that claims more elements than the file's bytes can hold, or more than the
// configured cap, is refused with a one-line error naming the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace pcl {
namespace sgsoft {
namespace detail {

/** The file's size in bytes (SurfaceError when it cannot be read). */
std::uint64_t
fileSizeOrThrow (const std::string& path);

/** Refuses \a vertices / \a faces claimed by \a path's header when they exceed \a max_vertices
 * (faces: four times that) or when, at \a min_vertex_bytes / \a min_face_bytes each, they need
 * more than the \a available bytes the file has after its header. */
void
checkClaimedCounts (const std::string& path, std::uint64_t vertices, std::uint64_t faces, double min_vertex_bytes,
                    double min_face_bytes, std::uint64_t available, std::size_t max_vertices);

/** Parses a PLY header and applies checkClaimedCounts to its elements; also refuses a header
 * without a vertex element with x, y and z. */
void
checkPlyHeader (const std::string& path, std::size_t max_vertices);

/** Parses a PCD header and checks its fields (x, y and z present), its point count against
 * WIDTH x HEIGHT, the cap and the data the file holds. */
void
checkPcdHeader (const std::string& path, std::size_t max_vertices);

} // namespace detail
} // namespace sgsoft
} // namespace pcl

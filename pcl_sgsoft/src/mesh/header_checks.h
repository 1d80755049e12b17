// Checks of the sizes a surface file's header claims, made before any reader allocates for
// them: a header that claims more elements than the file's bytes can hold, or more than the
// configured cap, is refused with a one-line error naming the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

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

/** One PLY property: a scalar, or a list (count type, item type). */
struct PlyProperty
{
  std::string name, type, count_type; ///< count_type empty for scalars
  bool isList () const { return !count_type.empty (); }
};

struct PlyElement
{
  std::string name;
  std::uint64_t count = 0;
  double min_bytes = 0; ///< the fewest bytes one element can take in the file's format
  std::vector<PlyProperty> properties;
};

struct PlyHeader
{
  std::string format; ///< ascii, binary_little_endian or binary_big_endian
  std::uint64_t header_bytes = 0;
  std::vector<PlyElement> elements;
};

/** Parses a PLY header and applies checkClaimedCounts to its elements; also refuses a header
 * without a vertex element with x, y and z. */
PlyHeader
checkPlyHeader (const std::string& path, std::size_t max_vertices);

struct PcdHeader
{
  std::vector<std::string> fields, types; ///< types: F, I or U
  std::vector<std::uint64_t> sizes, counts;
  std::uint64_t points = 0, point_step = 0, header_bytes = 0;
  std::string data; ///< ascii, binary or binary_compressed
};

/** Parses a PCD header and checks its fields (x, y and z present), its point count against
 * WIDTH x HEIGHT, the cap and the data the file holds. */
PcdHeader
checkPcdHeader (const std::string& path, std::size_t max_vertices);

/** Bytes of a PLY scalar type name (0 when the name is unknown). */
int
plyTypeBytes (const std::string& type);

} // namespace detail
} // namespace sgsoft
} // namespace pcl

// PLY and PCD readers of pcl_sgsoft's own, after header_checks.h has checked every claimed size:
// PCL's readers crash or allocate without bound on malformed files (found by fuzzing), so
// untrusted files never reach them.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {
namespace detail {

/** Vertices and polygons as a file gives them (indices not yet checked). */
struct RawMesh
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<long>> polygons;
};

/** PLY, ASCII or binary (either byte order): vertex x, y, z and the faces' vertex_indices
 * (or vertex_index); other elements and properties are read past. */
RawMesh
readPlyFile (const std::string& path, std::size_t max_vertices);

/** PCD, ascii, binary or binary_compressed: the x, y, z of every point. */
RawMesh
readPcdFile (const std::string& path, std::size_t max_vertices);

} // namespace detail
} // namespace sgsoft
} // namespace pcl

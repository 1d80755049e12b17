/**
 * \file surface.h
 * \brief The one surface type of pcl_sgsoft: vertices plus (optional) triangles.
 */
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief A triangle surface, or a bare point cloud when it has no faces.
 *
 * Plain Eigen storage so that it converts cheaply to PCL (pcl::PolygonMesh,
 * pcl::PointCloud) and to CGAL (Surface_mesh) without either library
 * appearing in this header.
 */
struct Surface
{
  /** \brief Vertex positions, one row per vertex. */
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> vertices;
  /** \brief Triangles as 0-based vertex indices, one row per face; empty for a point cloud. */
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> faces;
  /** \brief Where the surface came from (a file path), used in error messages. */
  std::string origin;
  /** \brief For each vertex, its index in the file it was read from. Identity
   * unless a repair rule removed vertices (see LoadOptions). */
  std::vector<int> original_index;

  int numVertices () const { return static_cast<int> (vertices.rows ()); }
  int numFaces () const { return static_cast<int> (faces.rows ()); }
  bool isPointCloud () const { return faces.rows () == 0; }
};

} // namespace sgsoft
} // namespace pcl

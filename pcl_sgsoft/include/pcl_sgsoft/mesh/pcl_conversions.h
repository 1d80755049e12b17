/**
 * \file pcl_conversions.h
 * \brief Surface <-> pcl::PolygonMesh and pcl::PointCloud.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <pcl/PolygonMesh.h>
#include <pcl/Vertices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief A PCL polygon mesh (xyz cloud plus triangles) holding the surface. */
pcl::PolygonMesh
toPolygonMesh (const Surface& surface);

/** \brief Reads the xyz coordinates and polygons of a PCL mesh; polygons are fan-triangulated.
 * The result is not validated: call validateSurface(). */
Surface
fromPolygonMesh (const pcl::PolygonMesh& mesh, const std::string& origin = "pcl::PolygonMesh");

/** \brief The vertices as a PCL cloud. */
pcl::PointCloud<pcl::PointXYZ>::Ptr
toPointCloud (const Surface& surface);

/** \brief A face-less surface from any PCL cloud with x, y, z. */
template <typename PointT> Surface
fromPointCloud (const pcl::PointCloud<PointT>& cloud, const std::string& origin = "pcl::PointCloud")
{
  Surface s;
  s.origin = origin;
  s.vertices.resize (static_cast<Eigen::Index> (cloud.size ()), 3);
  for (std::size_t i = 0; i < cloud.size (); ++i)
    s.vertices.row (static_cast<Eigen::Index> (i)) << cloud[i].x, cloud[i].y, cloud[i].z;
  s.original_index.resize (cloud.size ());
  for (std::size_t i = 0; i < cloud.size (); ++i)
    s.original_index[i] = static_cast<int> (i);
  return s;
}

/** \brief A surface from a cloud plus PCL polygons (fan-triangulated); not validated. */
template <typename PointT> Surface
fromPointCloud (const pcl::PointCloud<PointT>& cloud, const std::vector<pcl::Vertices>& polygons,
                const std::string& origin = "pcl::PointCloud")
{
  Surface s = fromPointCloud (cloud, origin);
  std::vector<Eigen::Vector3i> tris;
  for (const auto& p : polygons)
    for (std::size_t k = 2; k < p.vertices.size (); ++k)
      tris.emplace_back (static_cast<int> (p.vertices[0]), static_cast<int> (p.vertices[k - 1]),
                         static_cast<int> (p.vertices[k]));
  s.faces.resize (static_cast<Eigen::Index> (tris.size ()), 3);
  for (std::size_t f = 0; f < tris.size (); ++f)
    s.faces.row (static_cast<Eigen::Index> (f)) = tris[f].transpose ();
  return s;
}

} // namespace sgsoft
} // namespace pcl

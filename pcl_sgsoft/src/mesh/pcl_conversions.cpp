#include <pcl_sgsoft/mesh/pcl_conversions.h>

#include <pcl/conversions.h>

namespace pcl {
namespace sgsoft {

pcl::PolygonMesh
toPolygonMesh (const Surface& surface)
{
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2 (*toPointCloud (surface), mesh.cloud);
  mesh.polygons.resize (static_cast<std::size_t> (surface.numFaces ()));
  for (int f = 0; f < surface.numFaces (); ++f)
  {
    auto& v = mesh.polygons[static_cast<std::size_t> (f)].vertices;
    v = {static_cast<pcl::index_t> (surface.faces (f, 0)), static_cast<pcl::index_t> (surface.faces (f, 1)),
         static_cast<pcl::index_t> (surface.faces (f, 2))};
  }
  return mesh;
}

Surface
fromPolygonMesh (const pcl::PolygonMesh& mesh, const std::string& origin)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2 (mesh.cloud, cloud);
  return fromPointCloud (cloud, mesh.polygons, origin);
}

pcl::PointCloud<pcl::PointXYZ>::Ptr
toPointCloud (const Surface& surface)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize (static_cast<std::size_t> (surface.numVertices ()));
  for (int i = 0; i < surface.numVertices (); ++i)
    (*cloud)[static_cast<std::size_t> (i)] = pcl::PointXYZ (static_cast<float> (surface.vertices (i, 0)),
                                                            static_cast<float> (surface.vertices (i, 1)),
                                                            static_cast<float> (surface.vertices (i, 2)));
  return cloud;
}

} // namespace sgsoft
} // namespace pcl

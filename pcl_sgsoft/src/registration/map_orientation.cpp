#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/mesh/local_triangulation.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/registration/map_orientation.h>

#include <Eigen/Geometry> // cross(): declared by Eigen/Core, defined here

#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {
namespace {

using Normals = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** Outward normals: from the winding of a mesh, propagated over the neighbour graph of a cloud. */
Normals
outwardNormals (const Surface& s)
{
  return s.isPointCloud () ? pointCloudNormals (s) : vertexNormals (s);
}

/** Sign of the triangle (a, b, c) of \a s seen along the summed normals of its corners. */
double
winding (const Surface& s, const Normals& normals, int a, int b, int c)
{
  const Eigen::Vector3d pa = s.vertices.row (a), pb = s.vertices.row (b), pc = s.vertices.row (c);
  const Eigen::Vector3d n = normals.row (a) + normals.row (b) + normals.row (c);
  return (pb - pa).cross (pc - pa).dot (n);
}

} // namespace

namespace {

void
checkMap (const Surface& source, const Surface& target, const std::vector<int>& map)
{
  if (static_cast<int> (map.size ()) != source.numVertices ())
    throw std::invalid_argument ("mapOrientation: the map has " + std::to_string (map.size ()) + " entries for " +
                                 std::to_string (source.numVertices ()) + " source vertices");
  for (int v : map)
    if (v < 0 || v >= target.numVertices ())
      throw std::invalid_argument ("mapOrientation: the map names target vertex " + std::to_string (v) + " of " +
                                   std::to_string (target.numVertices ()));
}

/** Calls \a vote (a, b, c, kept) for every source triangle whose winding can be judged. */
template <typename Vote> void
forEachTriangleVote (const Surface& source, const Surface& target, const std::vector<int>& map, Vote vote)
{
  checkMap (source, target, map);
  // A cloud's umbrella triangles are wound either way; each is judged against its own winding.
  const Surface triangles = source.isPointCloud () ? localTriangulation (source) : source;
  const Normals source_normals = outwardNormals (source), target_normals = outwardNormals (target);
  const int faces = triangles.numFaces ();
  for (int f = 0; f < faces; ++f)
  {
    const int a = triangles.faces (f, 0), b = triangles.faces (f, 1), c = triangles.faces (f, 2);
    const int ia = map[static_cast<std::size_t> (a)], ib = map[static_cast<std::size_t> (b)],
              ic = map[static_cast<std::size_t> (c)];
    if (ia == ib || ib == ic || ia == ic)
      continue;
    const double before = winding (source, source_normals, a, b, c);
    const double after = winding (target, target_normals, ia, ib, ic);
    if (before == 0.0 || after == 0.0)
      continue;
    vote (a, b, c, (before > 0) == (after > 0));
  }
}

} // namespace

MapOrientation
mapOrientation (const Surface& source, const Surface& target, const std::vector<int>& map)
{
  MapOrientation result;
  forEachTriangleVote (source, target, map, [&] (int, int, int, bool kept) { (kept ? result.kept : result.reversed) += 1; });
  return result;
}

Eigen::VectorXd
vertexOrientation (const Surface& source, const Surface& target, const std::vector<int>& map)
{
  Eigen::VectorXd sum = Eigen::VectorXd::Zero (source.numVertices ()), count = sum;
  forEachTriangleVote (source, target, map, [&] (int a, int b, int c, bool kept) {
    for (int v : {a, b, c})
    {
      sum[v] += kept ? 1.0 : -1.0;
      count[v] += 1.0;
    }
  });
  return (count.array () > 0).select (sum.array () / count.array ().max (1.0), 0.0).matrix ();
}

} // namespace sgsoft
} // namespace pcl

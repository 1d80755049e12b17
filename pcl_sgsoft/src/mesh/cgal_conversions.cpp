#include <pcl_sgsoft/mesh/cgal_conversions.h>
#include <pcl_sgsoft/mesh/surface_error.h>

#include <vector>

namespace pcl {
namespace sgsoft {

CgalMesh
toCgalMesh (const Surface& surface)
{
  CgalMesh mesh;
  std::vector<CgalMesh::Vertex_index> vs;
  vs.reserve (static_cast<std::size_t> (surface.numVertices ()));
  for (int i = 0; i < surface.numVertices (); ++i)
    vs.push_back (mesh.add_vertex (CgalKernel::Point_3 (surface.vertices (i, 0), surface.vertices (i, 1),
                                                       surface.vertices (i, 2))));
  for (int f = 0; f < surface.numFaces (); ++f)
  {
    const auto face = mesh.add_face (vs[static_cast<std::size_t> (surface.faces (f, 0))],
                                     vs[static_cast<std::size_t> (surface.faces (f, 1))],
                                     vs[static_cast<std::size_t> (surface.faces (f, 2))]);
    if (face == CgalMesh::null_face ())
      throw SurfaceError (surface.origin + ": face " + std::to_string (f) +
                          " cannot be added to a CGAL surface mesh (non-manifold or inconsistently oriented)");
  }
  return mesh;
}

Surface
fromCgalMesh (const CgalMesh& mesh, const std::string& origin)
{
  Surface s;
  s.origin = origin;
  s.vertices.resize (static_cast<Eigen::Index> (mesh.number_of_vertices ()), 3);
  std::vector<int> index (mesh.num_vertices (), -1);
  int i = 0;
  for (auto v : mesh.vertices ())
  {
    const auto& p = mesh.point (v);
    s.vertices.row (i) << p.x (), p.y (), p.z ();
    index[static_cast<std::size_t> (v.idx ())] = i++;
  }
  s.faces.resize (static_cast<Eigen::Index> (mesh.number_of_faces ()), 3);
  int f = 0;
  for (auto face : mesh.faces ())
  {
    int k = 0;
    for (auto v : vertices_around_face (mesh.halfedge (face), mesh))
    {
      if (k == 3)
        throw SurfaceError (origin + ": face " + std::to_string (f) + " is not a triangle");
      s.faces (f, k++) = index[static_cast<std::size_t> (v.idx ())];
    }
    ++f;
  }
  s.original_index.resize (static_cast<std::size_t> (s.numVertices ()));
  for (int j = 0; j < s.numVertices (); ++j)
    s.original_index[static_cast<std::size_t> (j)] = j;
  return s;
}

} // namespace sgsoft
} // namespace pcl

#include <pcl_sgsoft/mesh/vertex_split.h>

#include <numeric>
#include <unordered_map>

namespace pcl {
namespace sgsoft {

Surface
splitNonManifoldVertices (const Surface& surface, std::vector<int>& original_of)
{
  const int n = surface.numVertices ();
  std::vector<std::vector<int>> incident (static_cast<std::size_t> (n));
  for (int f = 0; f < surface.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
      incident[static_cast<std::size_t> (surface.faces (f, k))].push_back (f);

  Surface out = surface;
  original_of.resize (static_cast<std::size_t> (n));
  std::iota (original_of.begin (), original_of.end (), 0);
  std::vector<Eigen::RowVector3d> extra;

  for (int v = 0; v < n; ++v)
  {
    const auto& faces = incident[static_cast<std::size_t> (v)];
    if (faces.size () < 2)
      continue;
    // Faces around v are in one fan when linked through shared edges (v, w).
    std::vector<int> parent (faces.size ());
    std::iota (parent.begin (), parent.end (), 0);
    auto find = [&] (int x) {
      while (parent[static_cast<std::size_t> (x)] != x)
        x = parent[static_cast<std::size_t> (x)] = parent[static_cast<std::size_t> (parent[static_cast<std::size_t> (x)])];
      return x;
    };
    std::unordered_map<int, int> first_face_with;
    for (std::size_t a = 0; a < faces.size (); ++a)
      for (int k = 0; k < 3; ++k)
      {
        const int w = surface.faces (faces[a], k);
        if (w == v)
          continue;
        auto [it, inserted] = first_face_with.emplace (w, static_cast<int> (a));
        if (!inserted)
          parent[static_cast<std::size_t> (find (static_cast<int> (a)))] = find (it->second);
      }
    std::unordered_map<int, int> fan_vertex; // fan root -> vertex index used by that fan
    for (std::size_t a = 0; a < faces.size (); ++a)
    {
      const int root = find (static_cast<int> (a));
      auto it = fan_vertex.find (root);
      if (it == fan_vertex.end ())
      {
        const int id = fan_vertex.empty () ? v : n + static_cast<int> (extra.size ());
        if (id != v)
        {
          extra.push_back (surface.vertices.row (v));
          original_of.push_back (v);
        }
        it = fan_vertex.emplace (root, id).first;
      }
      for (int k = 0; k < 3; ++k)
        if (out.faces (faces[a], k) == v)
          out.faces (faces[a], k) = it->second;
    }
  }
  if (!extra.empty ())
  {
    out.vertices.conservativeResize (n + static_cast<int> (extra.size ()), 3);
    for (std::size_t e = 0; e < extra.size (); ++e)
      out.vertices.row (n + static_cast<int> (e)) = extra[e];
    out.original_index.resize (out.vertices.rows ());
    for (std::size_t e = 0; e < extra.size (); ++e)
      out.original_index[static_cast<std::size_t> (n) + e] =
          surface.original_index.empty () ? original_of[static_cast<std::size_t> (n) + e]
                                          : surface.original_index[static_cast<std::size_t> (original_of[static_cast<std::size_t> (n) + e])];
  }
  return out;
}

} // namespace sgsoft
} // namespace pcl

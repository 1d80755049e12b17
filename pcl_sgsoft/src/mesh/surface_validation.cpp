#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/mesh/vertex_subset.h>

#include <Eigen/Geometry> // cross(): declared by Eigen/Core, defined here

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace pcl {
namespace sgsoft {
namespace {

std::string
where (const Surface& s)
{
  return s.origin.empty () ? std::string ("surface") : s.origin;
}

std::uint64_t
edgeKey (int a, int b)
{
  return (static_cast<std::uint64_t> (static_cast<std::uint32_t> (a)) << 32) | static_cast<std::uint32_t> (b);
}

void
keepFaces (Surface& s, const std::vector<bool>& keep)
{
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> f (std::count (keep.begin (), keep.end (), true), 3);
  int n = 0;
  for (int i = 0; i < s.numFaces (); ++i)
    if (keep[static_cast<std::size_t> (i)])
      f.row (n++) = s.faces.row (i);
  s.faces = f;
}

} // namespace

std::vector<int>
connectedComponents (const Surface& surface, int* count)
{
  const int n = surface.numVertices ();
  std::vector<int> parent (static_cast<std::size_t> (n));
  std::iota (parent.begin (), parent.end (), 0);
  auto find = [&] (int x) {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int f = 0; f < surface.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
    {
      const int a = find (surface.faces (f, k)), b = find (surface.faces (f, (k + 1) % 3));
      if (a != b)
        parent[a] = b;
    }
  // Components numbered in the order of their first vertex.
  std::vector<int> label (static_cast<std::size_t> (n)), id_of_root (static_cast<std::size_t> (n), -1);
  int ids = 0;
  for (int i = 0; i < n; ++i)
  {
    int& id = id_of_root[static_cast<std::size_t> (find (i))];
    if (id < 0)
      id = ids++;
    label[static_cast<std::size_t> (i)] = id;
  }
  if (count)
    *count = ids;
  return label;
}

namespace {

/** Every vertex's index in the file, when the loader did not record it. */
void
ensureOriginalIndex (Surface& s)
{
  const auto n = static_cast<std::size_t> (s.numVertices ());
  if (s.original_index.size () != n)
  {
    s.original_index.resize (n);
    std::iota (s.original_index.begin (), s.original_index.end (), 0);
  }
}

void
checkFiniteCoordinates (const Surface& s)
{
  int non_finite = 0;
  for (int i = 0; i < s.numVertices (); ++i)
    if (!s.vertices.row (i).allFinite ())
      ++non_finite;
  if (non_finite > 0)
    throw SurfaceError (where (s) + ": " + std::to_string (non_finite) + " of " + std::to_string (s.numVertices ()) +
                        " vertices have NaN or infinite coordinates");
}

void
checkFaceIndices (const Surface& s)
{
  const int n = s.numVertices ();
  int out_of_range = 0;
  for (int f = 0; f < s.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
      if (s.faces (f, k) < 0 || s.faces (f, k) >= n)
        ++out_of_range;
  if (out_of_range > 0)
    throw SurfaceError (where (s) + ": " + std::to_string (out_of_range) + " face indices out of range (the surface has " +
                        std::to_string (n) + " vertices)");
}

/** Faces with a repeated vertex or (numerically) zero area relative to the bounding box. */
int
dropDegenerateFaces (Surface& s, const ValidationOptions& options, ValidationReport& report)
{
  const double diag2 = (s.vertices.colwise ().maxCoeff () - s.vertices.colwise ().minCoeff ()).squaredNorm ();
  std::vector<bool> keep (static_cast<std::size_t> (s.numFaces ()), true);
  int degenerate = 0;
  for (int f = 0; f < s.numFaces (); ++f)
  {
    const int a = s.faces (f, 0), b = s.faces (f, 1), c = s.faces (f, 2);
    const Eigen::Vector3d e1 = s.vertices.row (b) - s.vertices.row (a);
    const Eigen::Vector3d e2 = s.vertices.row (c) - s.vertices.row (a);
    if (a == b || b == c || a == c || e1.cross (e2).norm () <= 1e-14 * diag2)
    {
      keep[static_cast<std::size_t> (f)] = false;
      ++degenerate;
    }
  }
  if (degenerate > 0)
  {
    if (!options.drop_degenerate_faces)
      throw SurfaceError (where (s) + ": " + std::to_string (degenerate) + " degenerate faces (repeated vertex or zero area)");
    keepFaces (s, keep);
    report.degenerate_faces_dropped = degenerate;
    report.notes.push_back ("dropped " + std::to_string (degenerate) + " degenerate faces");
  }
  return degenerate;
}

/** Faces with the same three vertices as an earlier one, in any order. */
int
dropDuplicateFaces (Surface& s, const ValidationOptions& options, ValidationReport& report)
{
  // Sorted by corners, then by face: the first face of each run of equal corners is kept.
  std::vector<std::pair<std::array<int, 3>, int>> corners (static_cast<std::size_t> (s.numFaces ()));
  for (int f = 0; f < s.numFaces (); ++f)
  {
    std::array<int, 3> t{s.faces (f, 0), s.faces (f, 1), s.faces (f, 2)};
    std::sort (t.begin (), t.end ());
    corners[static_cast<std::size_t> (f)] = {t, f};
  }
  std::sort (corners.begin (), corners.end ());
  std::vector<bool> keep (static_cast<std::size_t> (s.numFaces ()), true);
  int duplicates = 0;
  for (std::size_t i = 1; i < corners.size (); ++i)
    if (corners[i].first == corners[i - 1].first)
    {
      keep[static_cast<std::size_t> (corners[i].second)] = false;
      ++duplicates;
    }
  if (duplicates > 0)
  {
    if (!options.drop_duplicate_faces)
      throw SurfaceError (where (s) + ": " + std::to_string (duplicates) + " duplicate faces");
    keepFaces (s, keep);
    report.duplicate_faces_dropped = duplicates;
    report.notes.push_back ("dropped " + std::to_string (duplicates) + " duplicate faces");
  }
  return duplicates;
}

/** Edges shared by more than two faces: the first face using the edge in each direction is
 * kept and the others dropped, which opens a small boundary but keeps every vertex and its index. */
void
dropNonManifoldFaces (Surface& s, const ValidationOptions& options, ValidationReport& report)
{
  // Every (undirected edge, face) sorted: each edge's faces form one run, in face order.
  std::vector<std::pair<std::uint64_t, int>> edge_faces;
  edge_faces.reserve (3 * static_cast<std::size_t> (s.numFaces ()));
  for (int f = 0; f < s.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
    {
      const int a = s.faces (f, k), b = s.faces (f, (k + 1) % 3);
      edge_faces.emplace_back (edgeKey (std::min (a, b), std::max (a, b)), f);
    }
  std::sort (edge_faces.begin (), edge_faces.end ());
  std::vector<bool> keep (static_cast<std::size_t> (s.numFaces ()), true);
  int non_manifold = 0;
  for (std::size_t run = 0, next = 0; run < edge_faces.size (); run = next)
  {
    const std::uint64_t key = edge_faces[run].first;
    for (next = run + 1; next < edge_faces.size () && edge_faces[next].first == key; ++next)
      ;
    if (next - run <= 2)
      continue;
    ++non_manifold;
    const int lo = static_cast<int> (key >> 32), hi = static_cast<int> (key & 0xffffffffu);
    bool have_forward = false, have_backward = false;
    for (std::size_t i = run; i < next; ++i)
    {
      const int f = edge_faces[i].second;
      if (!keep[static_cast<std::size_t> (f)])
        continue;
      bool forward = false;
      for (int k = 0; k < 3; ++k)
        forward = forward || (s.faces (f, k) == lo && s.faces (f, (k + 1) % 3) == hi);
      bool& have = forward ? have_forward : have_backward;
      if (have)
        keep[static_cast<std::size_t> (f)] = false;
      have = true;
    }
  }
  if (non_manifold == 0)
    return;
  const int dropped = static_cast<int> (std::count (keep.begin (), keep.end (), false));
  if (!options.drop_non_manifold_faces)
    throw SurfaceError (where (s) + ": " + std::to_string (non_manifold) +
                        " non-manifold edges (shared by more than two faces)");
  keepFaces (s, keep);
  report.non_manifold_faces_dropped = dropped;
  report.notes.push_back ("dropped " + std::to_string (dropped) + " faces at " + std::to_string (non_manifold) +
                          " non-manifold edges");
}

/** Consistent orientation: every edge used at most once in each direction. */
void
checkOrientation (const Surface& s)
{
  std::vector<std::uint64_t> directed;
  directed.reserve (3 * static_cast<std::size_t> (s.numFaces ()));
  for (int f = 0; f < s.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
      directed.push_back (edgeKey (s.faces (f, k), s.faces (f, (k + 1) % 3)));
  std::sort (directed.begin (), directed.end ());
  int misoriented = 0; // directed edges used more than once, each counted once
  for (std::size_t i = 1; i < directed.size (); ++i)
    if (directed[i] == directed[i - 1] && (i == 1 || directed[i - 1] != directed[i - 2]))
      ++misoriented;
  if (misoriented > 0)
    throw SurfaceError (where (s) + ": " + std::to_string (misoriented) +
                        " edges used twice in the same direction (inconsistently oriented or non-manifold faces)");
}

std::vector<bool>
verticesOnFaces (const Surface& s)
{
  std::vector<bool> used (static_cast<std::size_t> (s.numVertices ()), false);
  for (int f = 0; f < s.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
      used[static_cast<std::size_t> (s.faces (f, k))] = true;
  return used;
}

void
handleIsolatedVertices (Surface& s, const ValidationOptions& options, ValidationReport& report)
{
  const std::vector<bool> used = verticesOnFaces (s);
  const int isolated = static_cast<int> (std::count (used.begin (), used.end (), false));
  if (isolated == 0)
    return;
  if (options.remove_isolated_vertices)
  {
    keepVertices (s, used);
    report.isolated_vertices_removed = isolated;
    report.notes.push_back ("removed " + std::to_string (isolated) + " isolated vertices");
  }
  else
  {
    report.isolated_vertices_kept = isolated;
    report.notes.push_back ("kept " + std::to_string (isolated) +
                            " isolated vertices (zero area; geodesics reach them through their nearest mesh vertex)");
  }
}

/** Connected components, counted over vertices that are in some face. */
void
handleComponents (Surface& s, const ValidationOptions& options, ValidationReport& report)
{
  int label_count = 1;
  const auto label = connectedComponents (s, &label_count);
  const std::vector<bool> used = verticesOnFaces (s);
  std::vector<int> sizes (static_cast<std::size_t> (label_count), 0);
  for (std::size_t i = 0; i < label.size (); ++i)
    if (used[i])
      ++sizes[static_cast<std::size_t> (label[i])];
  const int count = static_cast<int> (std::count_if (sizes.begin (), sizes.end (), [] (int z) { return z > 0; }));
  report.components = count;
  if (count <= 1)
    return;
  const int largest = static_cast<int> (std::max_element (sizes.begin (), sizes.end ()) - sizes.begin ());
  const int removed =
      static_cast<int> (std::count (used.begin (), used.end (), true)) - sizes[static_cast<std::size_t> (largest)];
  if (!options.keep_largest_component && options.allow_components)
  {
    report.notes.push_back (std::to_string (count) + " connected components: the largest (" +
                            std::to_string (sizes[static_cast<std::size_t> (largest)]) + " vertices) is described, the " +
                            std::to_string (removed) + " vertices of the others take their nearest vertex's descriptor");
    return;
  }
  if (!options.keep_largest_component)
    throw SurfaceError (where (s) + ": " + std::to_string (count) + " connected components (" + std::to_string (removed) +
                        " vertices outside the largest); enable keep_largest_component to drop them");
  std::vector<bool> keep_vertex (label.size ());
  for (std::size_t i = 0; i < label.size (); ++i)
    keep_vertex[i] = label[i] == largest || !used[i]; // isolated vertices follow their own rule
  keepVertices (s, keep_vertex);
  report.component_vertices_removed = removed;
  report.notes.push_back ("kept the largest of " + std::to_string (count) + " components, removed " +
                          std::to_string (removed) + " vertices");
}

} // namespace

ValidationReport
validateSurface (Surface& s, const ValidationOptions& options)
{
  ValidationReport report;
  report.input_vertices = s.numVertices ();
  if (s.numVertices () == 0)
    throw SurfaceError (where (s) + ": empty surface (0 vertices)");
  ensureOriginalIndex (s);
  checkFiniteCoordinates (s);
  if (s.isPointCloud ())
    return report;
  checkFaceIndices (s);
  const int degenerate = dropDegenerateFaces (s, options, report);
  const int duplicates = dropDuplicateFaces (s, options, report);
  if (s.numFaces () == 0)
    throw SurfaceError (where (s) + ": no valid faces left (all " + std::to_string (degenerate + duplicates) +
                        " faces were degenerate or duplicates)");
  dropNonManifoldFaces (s, options, report);
  checkOrientation (s);
  handleIsolatedVertices (s, options, report);
  handleComponents (s, options, report);
  return report;
}

} // namespace sgsoft
} // namespace pcl

#include <pcl_sgsoft/geodesics/heat_method.h>
#include <pcl_sgsoft/mesh/cgal_conversions.h>
#include <pcl_sgsoft/mesh/surface_error.h>
#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/mesh/vertex_split.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>

#include <algorithm>
#include <limits>

namespace pcl {
namespace sgsoft {

namespace hm = CGAL::Heat_method_3;
using DirectSolver = hm::Surface_mesh_geodesic_distances_3<CgalMesh, hm::Direct>;
using IntrinsicDelaunaySolver = hm::Surface_mesh_geodesic_distances_3<CgalMesh, hm::Intrinsic_Delaunay>;

/* The CGAL mesh differs from the input surface in two ways, both undone here:
 * non-manifold vertices are split into one copy per fan (CGAL's halfedge mesh
 * cannot hold them), and only the largest connected piece of the result is
 * kept (isolated vertices would make the heat operator singular, and small
 * fragments attached only through a non-manifold vertex would be unreachable).
 * A vertex left out is reached through its Euclidean-nearest kept vertex, plus
 * the straight gap. More than 5% of the vertices left out is an error. */
struct HeatMethodGeodesics::Impl
{
  CgalMesh mesh;
  CgalMesh::Property_map<CgalMesh::Vertex_index, double> distance;
  int input_vertices = 0;
  std::vector<int> input_of;                  // CGAL vertex -> input vertex
  std::vector<std::vector<int>> cgal_of;      // input vertex -> its CGAL vertices (empty when isolated)
  std::vector<int> anchor;                    // input vertex -> nearest input vertex with CGAL copies
  std::vector<double> gap;                    // straight distance to that anchor (0 when not isolated)
  // The CGAL solver keeps a reference to the mesh, so both live here.
  std::unique_ptr<DirectSolver> direct;
  std::unique_ptr<IntrinsicDelaunaySolver> idt;
};

HeatMethodGeodesics::HeatMethodGeodesics (const Surface& surface, const HeatMethodOptions& options)
  : impl_ (new Impl)
{
  if (surface.isPointCloud ())
    throw SurfaceError (surface.origin + ": the heat method needs a triangle mesh, got a point cloud");
  Impl& m = *impl_;
  const int n = surface.numVertices ();
  m.input_vertices = n;

  std::vector<int> split_of;
  Surface split = splitNonManifoldVertices (surface, split_of);

  // Only the largest connected piece of the split mesh goes to CGAL. Other pieces
  // are fragments that hung on through non-manifold vertices (pinched skin in
  // remeshed scans, a few vertices each) or isolated vertices.
  int pieces = 0;
  const std::vector<int> piece = connectedComponents (split, &pieces);
  std::vector<int> piece_faces (static_cast<std::size_t> (pieces), 0);
  for (int f = 0; f < split.numFaces (); ++f)
    ++piece_faces[static_cast<std::size_t> (piece[static_cast<std::size_t> (split.faces (f, 0))])];
  const int main_piece =
      static_cast<int> (std::max_element (piece_faces.begin (), piece_faces.end ()) - piece_faces.begin ());
  std::vector<int> compact (static_cast<std::size_t> (split.numVertices ()), -1);
  for (int f = 0; f < split.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
      if (piece[static_cast<std::size_t> (split.faces (f, k))] == main_piece)
        compact[static_cast<std::size_t> (split.faces (f, k))] = 0;
  Surface used;
  used.origin = surface.origin;
  used.vertices.resize (std::count (compact.begin (), compact.end (), 0), 3);
  m.cgal_of.resize (static_cast<std::size_t> (n));
  for (std::size_t v = 0; v < compact.size (); ++v)
    if (compact[v] == 0)
    {
      compact[v] = static_cast<int> (m.input_of.size ());
      used.vertices.row (compact[v]) = split.vertices.row (static_cast<Eigen::Index> (v));
      m.input_of.push_back (split_of[v]);
      m.cgal_of[static_cast<std::size_t> (split_of[v])].push_back (compact[v]);
    }
  int main_faces = 0;
  used.faces.resize (piece_faces[static_cast<std::size_t> (main_piece)], 3);
  for (int f = 0; f < split.numFaces (); ++f)
    if (piece[static_cast<std::size_t> (split.faces (f, 0))] == main_piece)
    {
      for (int k = 0; k < 3; ++k)
        used.faces (main_faces, k) = compact[static_cast<std::size_t> (split.faces (f, k))];
      ++main_faces;
    }
  if (used.numVertices () == 0)
    throw SurfaceError (surface.origin + ": the heat method needs at least one face");
  const int detached = n - static_cast<int> (std::count_if (m.cgal_of.begin (), m.cgal_of.end (),
                                                             [] (const std::vector<int>& c) { return !c.empty (); }));
  if (detached > std::max (10, n / 20))
    throw SurfaceError (surface.origin + ": " + std::to_string (detached) + " of " + std::to_string (n) +
                        " vertices are joined to the largest piece only through non-manifold vertices");

  m.anchor.resize (static_cast<std::size_t> (n));
  m.gap.assign (static_cast<std::size_t> (n), 0.0);
  for (int v = 0; v < n; ++v)
  {
    m.anchor[static_cast<std::size_t> (v)] = v;
    if (!m.cgal_of[static_cast<std::size_t> (v)].empty ())
      continue;
    Eigen::Index nearest;
    m.gap[static_cast<std::size_t> (v)] =
        std::sqrt ((used.vertices.rowwise () - surface.vertices.row (v)).rowwise ().squaredNorm ().minCoeff (&nearest));
    m.anchor[static_cast<std::size_t> (v)] = m.input_of[static_cast<std::size_t> (nearest)];
  }

  m.mesh = toCgalMesh (used);
  m.distance = m.mesh.add_property_map<CgalMesh::Vertex_index, double> ("v:sgsoft_distance", 0.0).first;
  try
  {
    if (options.intrinsic_delaunay)
      m.idt.reset (new IntrinsicDelaunaySolver (m.mesh));
    else
      m.direct.reset (new DirectSolver (m.mesh));
  }
  catch (const std::exception& e)
  {
    throw SurfaceError (surface.origin + ": heat method set-up failed (" + e.what () + ")");
  }
}

HeatMethodGeodesics::~HeatMethodGeodesics () = default;

int
HeatMethodGeodesics::numVertices () const
{
  return impl_->input_vertices;
}

Eigen::VectorXd
HeatMethodGeodesics::distancesFrom (const std::vector<int>& sources) const
{
  checkSources (sources);
  Impl& m = *impl_;
  auto run = [&] (auto& solver) {
    solver.clear_sources ();
    for (int s : sources)
      for (int c : m.cgal_of[static_cast<std::size_t> (m.anchor[static_cast<std::size_t> (s)])])
        solver.add_source (CgalMesh::Vertex_index (static_cast<CgalMesh::size_type> (c)));
    solver.estimate_geodesic_distances (m.distance);
  };
  if (m.idt)
    run (*m.idt);
  else
    run (*m.direct);
  // A split vertex is as far as the nearest of its copies.
  Eigen::VectorXd d = Eigen::VectorXd::Constant (numVertices (), std::numeric_limits<double>::infinity ());
  for (auto v : m.mesh.vertices ())
  {
    double& out = d[m.input_of[static_cast<std::size_t> (v.idx ())]];
    out = std::min (out, m.distance[v]);
  }
  for (int v = 0; v < numVertices (); ++v)
    if (m.cgal_of[static_cast<std::size_t> (v)].empty ())
      d[v] = d[m.anchor[static_cast<std::size_t> (v)]] + m.gap[static_cast<std::size_t> (v)];
  // CGAL marks vertices it could not reach with the largest double.
  if (!(d.array () < 1e300).all ())
    throw SurfaceError ("heat method: " + std::to_string ((d.array () >= 1e300).count ()) +
                        " vertices unreachable from the sources");
  return d;
}

} // namespace sgsoft
} // namespace pcl

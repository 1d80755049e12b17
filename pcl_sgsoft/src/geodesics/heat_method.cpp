#include <pcl_sgsoft/geodesics/heat_method.h>
#include <pcl_sgsoft/mesh/cgal_conversions.h>
#include <pcl_sgsoft/mesh/surface_error.h>
#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/mesh/vertex_split.h>

#include "heat_operators.h"

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h> // its intrinsic Delaunay triangulation

#include <algorithm>
#include <limits>

namespace pcl {
namespace sgsoft {

namespace {

using IntrinsicDelaunay = CGAL::Heat_method_3::Intrinsic_Delaunay_triangulation_3<CgalMesh, CgalKernel>;

/** The faces of a CGAL mesh, corners in CGAL's order, with positions point_of(halfedge)
 * (the halfedge's target), and the mean edge length the heat method's time step comes from
 * (as CGAL sums it: each interior edge half from either side, border edges whole). */
template <typename PointOf>
std::vector<HeatFace>
heatFaces (const CgalMesh& mesh, const PointOf& point_of, double& mean_edge_length)
{
  std::vector<HeatFace> faces;
  faces.reserve (mesh.number_of_faces ());
  double edge_sum = 0.0;
  for (auto f : mesh.faces ())
  {
    HeatFace face;
    auto h = mesh.halfedge (f);
    for (int c = 0; c < 3; ++c, h = mesh.next (h))
    {
      face.vertex[c] = static_cast<int> (mesh.target (h).idx ());
      face.point[c] = point_of (h);
    }
    for (int c = 0; c < 3; ++c, h = mesh.next (h))
      edge_sum += (mesh.is_border (mesh.opposite (h)) ? 1.0 : 0.5) *
                  (point_of (h) - point_of (mesh.prev (h))).norm ();
    faces.push_back (face);
  }
  mean_edge_length = edge_sum / static_cast<double> (mesh.number_of_edges ());
  return faces;
}

Eigen::Vector3d
toEigen (const CgalKernel::Point_3& p)
{
  return {p.x (), p.y (), p.z ()};
}

} // namespace

/* The CGAL mesh differs from the input surface in two ways, both undone here:
 * non-manifold vertices are split into one copy per fan (CGAL's halfedge mesh
 * cannot hold them), and only the largest connected piece of the result is
 * kept (isolated vertices would make the heat operator singular, and small
 * fragments attached only through a non-manifold vertex would be unreachable).
 * A vertex left out is reached through its Euclidean-nearest kept vertex, plus
 * the straight gap. More than 5% of the vertices left out is an error. */
struct HeatMethodGeodesics::Impl
{
  int input_vertices = 0;
  std::vector<int> input_of;                  // CGAL vertex -> input vertex
  std::vector<std::vector<int>> cgal_of;      // input vertex -> its CGAL vertices (empty when isolated)
  std::vector<int> anchor;                    // input vertex -> nearest input vertex with CGAL copies
  std::vector<double> gap;                    // straight distance to that anchor (0 when not isolated)
  std::unique_ptr<PrefactoredHeatMethod> solver; // on CGAL's vertex indices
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

  const CgalMesh mesh = toCgalMesh (used);
  try
  {
    double mean_edge_length = 0.0;
    std::vector<HeatFace> faces;
    if (options.intrinsic_delaunay)
    {
      // CGAL flips the edges of a copy to intrinsic Delaunay and lays each face out in its plane.
      const IntrinsicDelaunay idt (mesh);
      const CgalMesh& flipped = idt.triangle_mesh ();
      faces = heatFaces (flipped, [&] (CgalMesh::Halfedge_index h) {
        const auto& p = get (idt.hcmap (), h);
        return Eigen::Vector3d (p.first, p.second, 0.0);
      }, mean_edge_length);
      for (HeatFace& f : faces)
        for (int& v : f.vertex)
          v = static_cast<int> (idt.v2v.at (CgalMesh::Vertex_index (static_cast<CgalMesh::size_type> (v))).idx ());
    }
    else
      faces = heatFaces (mesh, [&] (CgalMesh::Halfedge_index h) { return toEigen (mesh.point (mesh.target (h))); },
                         mean_edge_length);
    m.solver.reset (new PrefactoredHeatMethod (used.numVertices (), faces, mean_edge_length));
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
  const Impl& m = *impl_;
  std::vector<int> cgal_sources;
  for (int s : sources)
    for (int c : m.cgal_of[static_cast<std::size_t> (m.anchor[static_cast<std::size_t> (s)])])
      cgal_sources.push_back (c);
  std::sort (cgal_sources.begin (), cgal_sources.end ());
  cgal_sources.erase (std::unique (cgal_sources.begin (), cgal_sources.end ()), cgal_sources.end ());
  const Eigen::VectorXd cgal_distance = m.solver->distancesFrom (cgal_sources);
  // A split vertex is as far as the nearest of its copies.
  Eigen::VectorXd d = Eigen::VectorXd::Constant (numVertices (), std::numeric_limits<double>::infinity ());
  for (std::size_t v = 0; v < m.input_of.size (); ++v)
  {
    double& out = d[m.input_of[v]];
    out = std::min (out, cgal_distance[static_cast<Eigen::Index> (v)]);
  }
  for (int v = 0; v < numVertices (); ++v)
    if (m.cgal_of[static_cast<std::size_t> (v)].empty ())
      d[v] = d[m.anchor[static_cast<std::size_t> (v)]] + m.gap[static_cast<std::size_t> (v)];
  // A vertex the heat did not reach is left at the largest double (or NaN).
  if (!(d.array () < 1e300).all ())
    throw SurfaceError ("heat method: " + std::to_string ((d.array () >= 1e300).count ()) +
                        " vertices unreachable from the sources");
  return d;
}

} // namespace sgsoft
} // namespace pcl

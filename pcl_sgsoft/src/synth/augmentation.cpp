#include <pcl_sgsoft/synth/augmentation.h>

#include <pcl_sgsoft/geodesics/geodesic_solver.h>
#include <pcl_sgsoft/mesh/cgal_conversions.h>
#include <pcl_sgsoft/mesh/surface_error.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/mesh/surface_validation.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/subdivision_method_3.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<CgalMesh>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<CgalKernel, Primitive>>;

} // namespace

std::vector<int>
traceAnchors (const AnchoredSurface& source, const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& points)
{
  const CgalMesh mesh = toCgalMesh (source.surface);
  AabbTree tree (faces (mesh).first, faces (mesh).second, mesh);
  tree.accelerate_distance_queries ();
  std::vector<int> anchors (static_cast<std::size_t> (points.rows ()));
  for (Eigen::Index i = 0; i < points.rows (); ++i)
  {
    const CgalKernel::Point_3 p (points (i, 0), points (i, 1), points (i, 2));
    const auto hit = tree.closest_point_and_primitive (p);
    // The corner of the hit face nearest to the closest point: the same vertex as the
    // largest barycentric weight for well-shaped triangles, and cheaper to get.
    int best = -1;
    double best_d = 0;
    for (const auto v : vertices_around_face (halfedge (hit.second, mesh), mesh))
    {
      const double d = CGAL::squared_distance (hit.first, mesh.point (v));
      if (best < 0 || d < best_d)
      {
        best = static_cast<int> (v.idx ());
        best_d = d;
      }
    }
    anchors[static_cast<std::size_t> (i)] = source.anchors[static_cast<std::size_t> (best)];
  }
  return anchors;
}

} // namespace sgsoft
} // namespace pcl

namespace pcl {
namespace sgsoft {
namespace {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** A CGAL-processed mesh back as an anchored surface, every vertex traced onto \a source. */
AnchoredSurface
tracedResult (CgalMesh& mesh, const AnchoredSurface& source, const char* what)
{
  mesh.collect_garbage ();
  AnchoredSurface out;
  out.surface = fromCgalMesh (mesh, source.surface.origin + " (" + what + ")");
  out.anchors = traceAnchors (source, out.surface.vertices);
  return out;
}

double
scaleOf (const Surface& s)
{
  const double a = totalArea (s);
  if (!(a > 0))
    throw SurfaceError (s.origin + ": augmentation needs a triangle mesh with positive area");
  return std::sqrt (a);
}

/** The sub-surface on the vertices with keep[v], reduced to its largest face-connected piece. */
AnchoredSurface
keepLargestPiece (const AnchoredSurface& in, const std::vector<char>& keep, const char* what)
{
  const Surface& s = in.surface;
  std::vector<int> kept_faces;
  for (int f = 0; f < s.numFaces (); ++f)
    if (keep[s.faces (f, 0)] && keep[s.faces (f, 1)] && keep[s.faces (f, 2)])
      kept_faces.push_back (f);
  // Union-find over the kept faces through shared edges: pieces that touch only at a
  // vertex are separate (the heat method cannot cross a non-manifold vertex).
  std::vector<int> parent (kept_faces.size ());
  for (std::size_t f = 0; f < parent.size (); ++f)
    parent[f] = static_cast<int> (f);
  auto find = [&] (int f) {
    while (parent[static_cast<std::size_t> (f)] != f)
      f = parent[static_cast<std::size_t> (f)] = parent[static_cast<std::size_t> (parent[static_cast<std::size_t> (f)])];
    return f;
  };
  std::map<std::pair<int, int>, int> face_of_edge;
  for (std::size_t k = 0; k < kept_faces.size (); ++k)
    for (int c = 0; c < 3; ++c)
    {
      const int a = s.faces (kept_faces[k], c), b = s.faces (kept_faces[k], (c + 1) % 3);
      const auto [it, fresh] = face_of_edge.emplace (std::make_pair (std::min (a, b), std::max (a, b)), static_cast<int> (k));
      if (!fresh)
        parent[static_cast<std::size_t> (find (static_cast<int> (k)))] = find (it->second);
    }
  std::map<int, int> faces_per_root;
  for (std::size_t k = 0; k < kept_faces.size (); ++k)
    ++faces_per_root[find (static_cast<int> (k))];
  if (faces_per_root.empty ())
    throw SurfaceError (s.origin + ": " + what + " removed the whole surface");
  const int root = std::max_element (faces_per_root.begin (), faces_per_root.end (),
                                     [] (const auto& a, const auto& b) { return a.second < b.second; })
                       ->first;
  std::vector<int> new_index (static_cast<std::size_t> (s.numVertices ()), -1);
  AnchoredSurface out;
  std::vector<Eigen::RowVector3d> v;
  std::vector<Eigen::RowVector3i> f_out;
  for (std::size_t k = 0; k < kept_faces.size (); ++k)
  {
    const int f = kept_faces[k];
    if (find (static_cast<int> (k)) != root)
      continue;
    Eigen::RowVector3i tri;
    for (int c = 0; c < 3; ++c)
    {
      int& id = new_index[static_cast<std::size_t> (s.faces (f, c))];
      if (id < 0)
      {
        id = static_cast<int> (v.size ());
        v.push_back (s.vertices.row (s.faces (f, c)));
        out.anchors.push_back (in.anchors[static_cast<std::size_t> (s.faces (f, c))]);
        out.surface.original_index.push_back (s.faces (f, c));
      }
      tri[c] = id;
    }
    f_out.push_back (tri);
  }
  out.surface.vertices.resize (static_cast<Eigen::Index> (v.size ()), 3);
  for (std::size_t i = 0; i < v.size (); ++i)
    out.surface.vertices.row (static_cast<Eigen::Index> (i)) = v[i];
  out.surface.faces.resize (static_cast<Eigen::Index> (f_out.size ()), 3);
  for (std::size_t i = 0; i < f_out.size (); ++i)
    out.surface.faces.row (static_cast<Eigen::Index> (i)) = f_out[i];
  out.surface.origin = s.origin + " (" + what + ")";
  return out;
}

} // namespace

AnchoredSurface
anchorToItself (const Surface& surface)
{
  AnchoredSurface out{surface, {}};
  out.anchors.resize (static_cast<std::size_t> (surface.numVertices ()));
  for (std::size_t i = 0; i < out.anchors.size (); ++i)
    out.anchors[i] = static_cast<int> (i);
  return out;
}

AnchoredSurface
remeshIsotropic (const AnchoredSurface& in, double edge_length, int iterations)
{
  CgalMesh mesh = toCgalMesh (in.surface);
  PMP::isotropic_remeshing (faces (mesh), edge_length * scaleOf (in.surface), mesh,
                            CGAL::parameters::number_of_iterations (iterations));
  return tracedResult (mesh, in, "isotropic remeshing");
}

namespace {

/** The invertible warp of remeshAnisotropic(): u -> u + a sin(w u) / w along \a warp_axis (u in
 * units of \a length from \a centre; monotone since a < 1), then a stretch along \a stretch_axis. */
struct SpaceWarp
{
  Eigen::RowVector3d centre, warp_axis, stretch_axis;
  double length = 1, amplitude = 0, frequency = 1, stretch = 1;

  Points
  forward (const Points& p) const
  {
    Points out = p;
    for (Eigen::Index i = 0; i < p.rows (); ++i)
    {
      const double u = (p.row (i) - centre).dot (warp_axis) / length;
      out.row (i) += length * amplitude * std::sin (frequency * u) / frequency * warp_axis;
      out.row (i) += (stretch - 1.0) * (out.row (i) - centre).dot (stretch_axis) * stretch_axis;
    }
    return out;
  }

  Points
  inverse (const Points& p) const
  {
    Points out = p;
    for (Eigen::Index i = 0; i < p.rows (); ++i)
    {
      out.row (i) += (1.0 / stretch - 1.0) * (p.row (i) - centre).dot (stretch_axis) * stretch_axis;
      // Newton on g(u) = u + a sin(w u) / w = v; g' >= 1 - a > 0, so it converges from u = v.
      const double v = (out.row (i) - centre).dot (warp_axis) / length;
      double u = v;
      for (int it = 0; it < 30; ++it)
      {
        const double step = (u + amplitude * std::sin (frequency * u) / frequency - v) / (1.0 + amplitude * std::cos (frequency * u));
        u -= step;
        if (std::abs (step) < 1e-12)
          break;
      }
      out.row (i) += length * (u - v) * warp_axis;
    }
    return out;
  }
};

Eigen::RowVector3d
randomDirection (std::mt19937_64& rng)
{
  std::normal_distribution<double> g (0.0, 1.0);
  return Eigen::RowVector3d (g (rng), g (rng), g (rng)).normalized ();
}

} // namespace

AnchoredSurface
remeshAnisotropic (const AnchoredSurface& in, double edge_length, double stretch, double density_variation,
                   std::mt19937_64& rng)
{
  if (!(stretch >= 1.0) || !(density_variation >= 0.0 && density_variation < 1.0))
    throw std::invalid_argument ("remeshAnisotropic: stretch must be >= 1 and density_variation in [0, 1)");
  std::uniform_real_distribution<double> u (0.0, 1.0);
  SpaceWarp warp;
  warp.length = scaleOf (in.surface);
  warp.centre = in.surface.vertices.colwise ().mean ();
  warp.warp_axis = randomDirection (rng);
  warp.stretch_axis = randomDirection (rng);
  warp.amplitude = density_variation;
  warp.frequency = 2.0 * M_PI / (0.3 + 0.4 * u (rng)); // wavelength 0.3-0.7 sqrt(area): a limb to half a body
  warp.stretch = stretch;
  AnchoredSurface warped = in;
  warped.surface.vertices = warp.forward (in.surface.vertices);
  CgalMesh mesh = toCgalMesh (warped.surface);
  PMP::isotropic_remeshing (faces (mesh), edge_length * scaleOf (warped.surface), mesh,
                            CGAL::parameters::number_of_iterations (3));
  AnchoredSurface out = tracedResult (mesh, warped, "anisotropic remeshing");
  out.surface.vertices = warp.inverse (out.surface.vertices);
  return out;
}

AnchoredSurface
remeshGraded (const AnchoredSurface& in, double edge_length, double area_ratio, std::mt19937_64& rng)
{
  if (!(area_ratio > 1.0) || !(edge_length > 0.0))
    throw std::invalid_argument ("remeshGraded: area_ratio must be > 1 and edge_length > 0");
  const Eigen::RowVector3d direction = randomDirection (rng);
  const Eigen::RowVector3d mean = in.surface.vertices.colwise ().mean ();
  const Eigen::VectorXd along = (in.surface.vertices.rowwise () - mean) * direction.transpose ();
  const double width = along.maxCoeff () - along.minCoeff ();
  if (!(width > 0))
    throw SurfaceError (in.surface.origin + ": remeshGraded needs a surface with extent");
  // Lengths scale by |x - c|^2 on the way back, vertex areas by |x - c|^4: a centre at distance
  // gap beyond the nearest end gives ((gap + width) / gap)^4 = area_ratio between the two ends.
  const double gap = width / (std::pow (area_ratio, 0.25) - 1.0);
  const Eigen::RowVector3d centre = mean + (along.maxCoeff () + gap) * direction;
  const double radius_sq = (centre - mean).squaredNorm (); // keeps the middle of the surface at its size
  auto invert = [&] (const Points& p) {
    Points out (p.rows (), 3);
    for (Eigen::Index i = 0; i < p.rows (); ++i)
    {
      const Eigen::RowVector3d d = p.row (i) - centre;
      out.row (i) = centre + radius_sq / d.squaredNorm () * d;
    }
    return out;
  };
  AnchoredSurface inverted = in;
  inverted.surface.vertices = invert (in.surface.vertices);
  CgalMesh mesh = toCgalMesh (inverted.surface);
  PMP::isotropic_remeshing (faces (mesh), edge_length * scaleOf (inverted.surface), mesh,
                            CGAL::parameters::number_of_iterations (3));
  AnchoredSurface out = tracedResult (mesh, inverted, "graded remeshing");
  // Inversion is its own inverse; it reverses orientation both ways, so the faces keep theirs.
  out.surface.vertices = invert (out.surface.vertices);
  return out;
}

AnchoredSurface
decimate (const AnchoredSurface& in, int target_vertices)
{
  namespace SMS = CGAL::Surface_mesh_simplification;
  CgalMesh mesh = toCgalMesh (in.surface);
  // A closed triangle mesh has about 3 edges per vertex.
  SMS::Count_stop_predicate<CgalMesh> stop (static_cast<std::size_t> (3 * std::max (4, target_vertices)));
  SMS::edge_collapse (mesh, stop);
  return tracedResult (mesh, in, "decimation");
}

AnchoredSurface
subdivideLoop (const AnchoredSurface& in)
{
  CgalMesh mesh = toCgalMesh (in.surface);
  CGAL::Subdivision_method_3::Loop_subdivision (mesh, CGAL::parameters::number_of_iterations (1));
  return tracedResult (mesh, in, "Loop subdivision");
}

AnchoredSurface
jitterVertices (const AnchoredSurface& in, double sigma, std::mt19937_64& rng)
{
  AnchoredSurface out = in;
  const double step = sigma * scaleOf (in.surface);
  const auto normals = vertexNormals (in.surface);
  std::normal_distribution<double> g (0.0, 1.0);
  for (int i = 0; i < out.surface.numVertices (); ++i)
    out.surface.vertices.row (i) += step * g (rng) * normals.row (i);
  return out;
}

AnchoredSurface
rotateAndScale (const AnchoredSurface& in, double anisotropy, std::mt19937_64& rng)
{
  std::normal_distribution<double> g (0.0, 1.0);
  std::uniform_real_distribution<double> u (1.0 - anisotropy, 1.0 + anisotropy);
  const Eigen::Quaterniond q = Eigen::Quaterniond (g (rng), g (rng), g (rng), g (rng)).normalized ();
  const Eigen::Matrix3d m = Eigen::Vector3d (u (rng), u (rng), u (rng)).asDiagonal () * q.toRotationMatrix ();
  AnchoredSurface out = in;
  out.surface.vertices = (in.surface.vertices * m.transpose ()).eval ();
  return out;
}

AnchoredSurface
cutByPlane (const AnchoredSurface& in, double keep_fraction, std::mt19937_64& rng)
{
  const Surface& s = in.surface;
  std::normal_distribution<double> g (0.0, 1.0);
  const Eigen::RowVector3d dir = Eigen::RowVector3d (g (rng), g (rng), g (rng)).normalized ();
  const Eigen::VectorXd height = s.vertices * dir.transpose ();
  const Eigen::VectorXd area = vertexAreas (s);
  // The plane height that keeps keep_fraction of the area below it.
  std::vector<int> order (static_cast<std::size_t> (s.numVertices ()));
  for (std::size_t i = 0; i < order.size (); ++i)
    order[i] = static_cast<int> (i);
  std::sort (order.begin (), order.end (), [&] (int a, int b) { return height[a] < height[b]; });
  const double wanted = std::min (1.0, std::max (0.0, keep_fraction)) * area.sum ();
  double acc = 0;
  std::vector<char> keep (order.size (), 0);
  for (int v : order)
  {
    if (acc >= wanted)
      break;
    keep[static_cast<std::size_t> (v)] = 1;
    acc += area[v];
  }
  return keepLargestPiece (in, keep, "plane cut");
}

AnchoredSurface
cutGeodesicBall (const AnchoredSurface& in, double radius, std::mt19937_64& rng)
{
  const Surface& s = in.surface;
  std::uniform_int_distribution<int> pick (0, s.numVertices () - 1);
  const auto solver = makeGeodesicSolver (s);
  const Eigen::VectorXd d = solver->distancesFrom (pick (rng));
  const double r = radius * scaleOf (s);
  std::vector<char> keep (static_cast<std::size_t> (s.numVertices ()));
  for (int v = 0; v < s.numVertices (); ++v)
    keep[static_cast<std::size_t> (v)] = d[v] > r;
  return keepLargestPiece (in, keep, "geodesic-ball cut");
}

AnchoredSurface
resampleToPointCloud (const AnchoredSurface& in, int points, std::mt19937_64& rng)
{
  const Surface& s = in.surface;
  const Eigen::VectorXd area = faceAreas (s);
  std::discrete_distribution<int> face (area.data (), area.data () + area.size ());
  std::uniform_real_distribution<double> u (0.0, 1.0);
  AnchoredSurface out;
  out.surface.vertices.resize (points, 3);
  out.anchors.resize (static_cast<std::size_t> (points));
  for (int i = 0; i < points; ++i)
  {
    const int f = face (rng);
    // Uniform barycentric coordinates: (1 - sqrt(r1), sqrt(r1) (1 - r2), sqrt(r1) r2).
    const double r1 = std::sqrt (u (rng)), r2 = u (rng);
    const double w[3] = {1.0 - r1, r1 * (1.0 - r2), r1 * r2};
    out.surface.vertices.row (i) = w[0] * s.vertices.row (s.faces (f, 0)) + w[1] * s.vertices.row (s.faces (f, 1)) +
                                   w[2] * s.vertices.row (s.faces (f, 2));
    const int best = static_cast<int> (std::max_element (w, w + 3) - w);
    out.anchors[static_cast<std::size_t> (i)] = in.anchors[static_cast<std::size_t> (s.faces (f, best))];
  }
  out.surface.origin = s.origin + " (point-cloud resampling)";
  return out;
}

std::vector<double>
anchorDisplacements (const AnchoredSurface& reference, const AnchoredSurface& out)
{
  std::map<int, int> vertex_of_anchor;
  for (std::size_t i = 0; i < reference.anchors.size (); ++i)
    vertex_of_anchor.emplace (reference.anchors[i], static_cast<int> (i));
  const double scale = scaleOf (reference.surface);
  std::vector<double> d (out.anchors.size ());
  for (std::size_t i = 0; i < d.size (); ++i)
  {
    const auto it = vertex_of_anchor.find (out.anchors[i]);
    if (it == vertex_of_anchor.end ())
      throw std::invalid_argument ("anchorDisplacements: anchor " + std::to_string (out.anchors[i]) +
                                   " is not on the reference surface");
    d[i] = (out.surface.vertices.row (static_cast<Eigen::Index> (i)) - reference.surface.vertices.row (it->second)).norm () / scale;
  }
  return d;
}

} // namespace sgsoft
} // namespace pcl

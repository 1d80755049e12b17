#include <pcl_sgsoft/mesh/working_proxy.h>

#include <pcl_sgsoft/mesh/cgal_conversions.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_error.h>
#include <pcl_sgsoft/mesh/surface_validation.h>

#include "../parallel_for.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>


#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

namespace pcl {
namespace sgsoft {
namespace {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** Sorts a vertex's three anchors by weight (largest first), so that the first is its owner. */
void
sortByWeight (Eigen::Ref<Eigen::RowVector3i> anchors, Eigen::Ref<Eigen::RowVector3f> weights)
{
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2 - a; ++b)
      if (weights (b + 1) > weights (b))
      {
        std::swap (weights (b), weights (b + 1));
        std::swap (anchors (b), anchors (b + 1));
      }
}

std::vector<std::vector<int>>
meshNeighbours (const Surface& s)
{
  std::vector<std::vector<int>> n (static_cast<std::size_t> (s.numVertices ()));
  for (int f = 0; f < s.numFaces (); ++f)
    for (int c = 0; c < 3; ++c)
    {
      const int a = s.faces (f, c), b = s.faces (f, (c + 1) % 3);
      n[static_cast<std::size_t> (a)].push_back (b);
      n[static_cast<std::size_t> (b)].push_back (a);
    }
  for (auto& list : n)
  {
    std::sort (list.begin (), list.end ());
    list.erase (std::unique (list.begin (), list.end ()), list.end ());
  }
  return n;
}

std::vector<std::vector<int>>
cloudNeighbours (const Surface& s, const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, int k)
{
  std::vector<std::vector<int>> n (static_cast<std::size_t> (s.numVertices ()));
  const int kk = std::min (k + 1, s.numVertices ());
  parallelChunks (s.numVertices (), [&] (long begin, long end) {
    std::vector<int> index;
    std::vector<float> d2;
    for (long i = begin; i < end; ++i)
    {
      pcl::PointXYZ p;
      p.getVector3fMap () = s.vertices.row (i).transpose ().cast<float> ();
      tree.nearestKSearch (p, kk, index, d2);
      for (int j : index)
        if (j != i)
          n[static_cast<std::size_t> (i)].push_back (j);
    }
  });
  return n;
}

// ---- meshes: edge collapse, then closest points on the proxy -------------------------------

using Primitive = CGAL::AABB_face_graph_triangle_primitive<CgalMesh>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<CgalKernel, Primitive>>;

/** Barycentric coordinates of \a p (on or near triangle a b c), clamped to the triangle. */
Eigen::Vector3d
barycentric (const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d e0 = b - a, e1 = c - a, d = p - a;
  const double d00 = e0.dot (e0), d01 = e0.dot (e1), d11 = e1.dot (e1), d20 = d.dot (e0), d21 = d.dot (e1);
  const double det = d00 * d11 - d01 * d01;
  if (!(std::abs (det) > 0))
    return Eigen::Vector3d (1, 0, 0);
  const double v = (d11 * d20 - d01 * d21) / det, w = (d00 * d21 - d01 * d20) / det;
  Eigen::Vector3d out (1 - v - w, v, w);
  out = out.cwiseMax (0.0);
  const double sum = out.sum ();
  return sum > 0 ? Eigen::Vector3d (out / sum) : Eigen::Vector3d (1, 0, 0);
}

WorkingProxy
meshProxy (const Surface& surface, int target_vertices)
{
  namespace SMS = CGAL::Surface_mesh_simplification;
  CgalMesh mesh = toCgalMesh (surface);
  // A closed triangle mesh has about 3 edges per vertex.
  SMS::Count_stop_predicate<CgalMesh> stop (static_cast<std::size_t> (3 * target_vertices));
  // Shortest edge first, collapsed to its midpoint: the proxy's triangles stay about even in
  // size, as on the isotropic meshes the model is trained on (and it is faster than
  // Lindstrom-Turk's quadric placement).
  SMS::edge_collapse (mesh, stop, CGAL::parameters::get_cost (SMS::Edge_length_cost<CgalMesh> ())
                                      .get_placement (SMS::Midpoint_placement<CgalMesh> ()));
  mesh.collect_garbage ();
  WorkingProxy proxy;
  proxy.surface = fromCgalMesh (mesh, surface.origin + " (working proxy)");
  if (proxy.surface.numFaces () == 0)
    throw SurfaceError (surface.origin + ": simplification to the working resolution left no faces");

  AabbTree tree (faces (mesh).first, faces (mesh).second, mesh);
  tree.accelerate_distance_queries ();
  const long n = surface.numVertices ();
  proxy.anchors.resize (n, 3);
  proxy.weights.resize (n, 3);
  parallelChunks (n, [&] (long begin, long end) {
    for (long i = begin; i < end; ++i)
    {
      const CgalKernel::Point_3 p (surface.vertices (i, 0), surface.vertices (i, 1), surface.vertices (i, 2));
      const auto hit = tree.closest_point_and_primitive (p);
      int corner[3], c = 0;
      for (const auto v : vertices_around_face (halfedge (hit.second, mesh), mesh))
        corner[c++] = static_cast<int> (v.idx ());
      const auto& V = proxy.surface.vertices;
      const Eigen::Vector3d w = barycentric (Eigen::Vector3d (hit.first.x (), hit.first.y (), hit.first.z ()),
                                             V.row (corner[0]).transpose (), V.row (corner[1]).transpose (),
                                             V.row (corner[2]).transpose ());
      proxy.anchors.row (i) << corner[0], corner[1], corner[2];
      proxy.weights.row (i) = w.transpose ().cast<float> ();
      sortByWeight (proxy.anchors.row (i), proxy.weights.row (i));
    }
  });
  // Simplification can leave slivers and needles; the pieces of a shape with several stay
  // several. Validation drops faces only (no vertex is renumbered), so the tracing stays valid.
  ValidationOptions pieces;
  pieces.allow_components = true;
  validateSurface (proxy.surface, pieces);
  proxy.neighbours = meshNeighbours (proxy.surface);
  return proxy;
}

// ---- clouds: a voxel grid sized for the count, then nearest proxy points --------------------

struct VoxelKey
{
  std::int64_t operator() (const Eigen::RowVector3d& p, double size, const Eigen::RowVector3d& origin) const
  {
    const Eigen::Array3d cell = ((p - origin) / size).array ().floor ();
    return (static_cast<std::int64_t> (cell (0)) * 2097152 + static_cast<std::int64_t> (cell (1))) * 2097152 +
           static_cast<std::int64_t> (cell (2));
  }
};

long
occupiedVoxels (const Points& p, double size, const Eigen::RowVector3d& origin)
{
  std::unordered_set<std::int64_t> cells;
  cells.reserve (static_cast<std::size_t> (p.rows () / 4 + 16));
  for (Eigen::Index i = 0; i < p.rows (); ++i)
    cells.insert (VoxelKey () (p.row (i), size, origin));
  return static_cast<long> (cells.size ());
}

/** The voxel size whose grid holds about \a target occupied voxels (bisection on a log scale). */
double
voxelSizeFor (const Points& p, long target, const Eigen::RowVector3d& origin)
{
  const double extent = (p.colwise ().maxCoeff () - p.colwise ().minCoeff ()).maxCoeff ();
  // Keys hold 2^21 cells per axis; the smallest size tried stays well above that.
  double lo = std::max (extent / 1.5e6, 1e-300), hi = std::max (extent, 1e-300);
  for (int iteration = 0; iteration < 24; ++iteration)
  {
    const double mid = std::sqrt (lo * hi);
    const long count = occupiedVoxels (p, mid, origin);
    if (std::abs (count - target) <= target / 50)
      return mid;
    (count > target ? lo : hi) = mid;
  }
  return std::sqrt (lo * hi);
}

WorkingProxy
cloudProxy (const Surface& surface, int target_vertices)
{
  const Points& p = surface.vertices;
  const Eigen::RowVector3d origin = p.colwise ().minCoeff ();
  const double size = voxelSizeFor (p, target_vertices, origin);
  // The input point nearest each voxel's centroid represents it.
  std::unordered_map<std::int64_t, int> voxel_of_key;
  std::vector<Eigen::RowVector3d> centroid;
  std::vector<int> count;
  std::vector<int> voxel (static_cast<std::size_t> (p.rows ()));
  for (Eigen::Index i = 0; i < p.rows (); ++i)
  {
    const auto inserted = voxel_of_key.emplace (VoxelKey () (p.row (i), size, origin), static_cast<int> (centroid.size ()));
    if (inserted.second)
    {
      centroid.emplace_back (Eigen::RowVector3d::Zero ());
      count.push_back (0);
    }
    const int v = inserted.first->second;
    voxel[static_cast<std::size_t> (i)] = v;
    centroid[static_cast<std::size_t> (v)] += p.row (i);
    ++count[static_cast<std::size_t> (v)];
  }
  std::vector<int> representative (centroid.size (), -1);
  std::vector<double> best (centroid.size (), 0);
  for (Eigen::Index i = 0; i < p.rows (); ++i)
  {
    const auto v = static_cast<std::size_t> (voxel[static_cast<std::size_t> (i)]);
    const double d = (p.row (i) - centroid[v] / count[v]).squaredNorm ();
    if (representative[v] < 0 || d < best[v])
    {
      representative[v] = static_cast<int> (i);
      best[v] = d;
    }
  }
  std::sort (representative.begin (), representative.end ()); // the file's order
  WorkingProxy proxy;
  proxy.surface.origin = surface.origin + " (working proxy)";
  proxy.surface.vertices.resize (static_cast<Eigen::Index> (representative.size ()), 3);
  for (std::size_t r = 0; r < representative.size (); ++r)
    proxy.surface.vertices.row (static_cast<Eigen::Index> (r)) = p.row (representative[r]);

  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (toPointCloud (proxy.surface));
  const long n = p.rows ();
  const int k = std::min (3, proxy.surface.numVertices ());
  // A floor on the squared distance, so that a point on a proxy point takes it whole but two
  // nearly equal neighbours share.
  const float floor = static_cast<float> (0.01 * size * size);
  proxy.anchors.resize (n, 3);
  proxy.weights.resize (n, 3);
  parallelChunks (n, [&] (long begin, long end) {
    std::vector<int> index;
    std::vector<float> d2;
    for (long i = begin; i < end; ++i)
    {
      pcl::PointXYZ q;
      q.getVector3fMap () = p.row (i).transpose ().cast<float> ();
      tree.nearestKSearch (q, k, index, d2);
      Eigen::RowVector3f w = Eigen::RowVector3f::Zero ();
      for (int j = 0; j < 3; ++j)
      {
        const int from = std::min (j, static_cast<int> (index.size ()) - 1);
        proxy.anchors (i, j) = index[static_cast<std::size_t> (from)];
        if (j < static_cast<int> (index.size ()))
          w (j) = 1.0f / (d2[static_cast<std::size_t> (j)] + floor);
      }
      proxy.weights.row (i) = w / w.sum ();
      sortByWeight (proxy.anchors.row (i), proxy.weights.row (i));
    }
  });
  proxy.neighbours = cloudNeighbours (proxy.surface, tree, 8);
  return proxy;
}

} // namespace

bool
needsWorkingProxy (const Surface& surface, const WorkingResolutionOptions& options)
{
  return options.vertices > 0 && surface.numVertices () > options.vertices;
}

WorkingProxy
buildWorkingProxy (const Surface& surface, const WorkingResolutionOptions& options)
{
  if (!needsWorkingProxy (surface, options))
    return identityProxy (surface);
  if (options.vertices < 100)
    throw SurfaceError (surface.origin + ": a working resolution of " + std::to_string (options.vertices) +
                        " vertices is too small (at least 100)");
  return surface.isPointCloud () ? cloudProxy (surface, options.vertices) : meshProxy (surface, options.vertices);
}

WorkingProxy
identityProxy (const Surface& surface)
{
  WorkingProxy proxy;
  proxy.identity = true;
  proxy.surface = surface;
  const long n = surface.numVertices ();
  proxy.anchors.resize (n, 3);
  proxy.weights.resize (n, 3);
  for (long i = 0; i < n; ++i)
  {
    proxy.anchors.row (i).setConstant (static_cast<int> (i));
    proxy.weights.row (i) << 1.0f, 0.0f, 0.0f;
  }
  if (surface.isPointCloud ())
  {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud (toPointCloud (surface));
    proxy.neighbours = cloudNeighbours (surface, tree, 8);
  }
  else
    proxy.neighbours = meshNeighbours (surface);
  return proxy;
}

Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
liftRows (const WorkingProxy& proxy, const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& rows,
          bool unit)
{
  if (rows.rows () != proxy.surface.numVertices ())
    throw std::invalid_argument ("liftRows: " + std::to_string (rows.rows ()) + " rows for a proxy of " +
                                 std::to_string (proxy.surface.numVertices ()) + " vertices");
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out (proxy.originalVertices (), rows.cols ());
  parallelChunks (out.rows (), [&] (long begin, long end) {
    for (long i = begin; i < end; ++i)
    {
      out.row (i) = proxy.weights (i, 0) * rows.row (proxy.anchors (i, 0)) +
                    proxy.weights (i, 1) * rows.row (proxy.anchors (i, 1)) +
                    proxy.weights (i, 2) * rows.row (proxy.anchors (i, 2));
      if (unit)
      {
        const float norm = out.row (i).norm ();
        if (norm > 0)
          out.row (i) /= norm;
      }
    }
  });
  return out;
}

} // namespace sgsoft
} // namespace pcl

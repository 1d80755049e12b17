#include <pcl_sgsoft/mesh/local_triangulation.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_error.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pcl {
namespace sgsoft {

namespace {

struct CellVertex
{
  Eigen::Vector2d p;
  int edge_label; // the neighbour whose bisector carries the edge from this vertex to the next (-1: none)
};

/** The tangent-plane Voronoi cell of the origin among \a neighbours (2D), by clipping a
 * large square with each bisector half-plane x . q <= |q|^2 / 2. */
std::vector<CellVertex>
voronoiCell (const std::vector<Eigen::Vector2d>& neighbours)
{
  double extent = 1e-12;
  for (const auto& q : neighbours)
    extent = std::max (extent, q.norm ());
  extent *= 2.0;
  std::vector<CellVertex> cell = {{{-extent, -extent}, -1}, {{extent, -extent}, -1}, {{extent, extent}, -1}, {{-extent, extent}, -1}};
  std::vector<CellVertex> next;
  for (std::size_t j = 0; j < neighbours.size (); ++j)
  {
    const Eigen::Vector2d& q = neighbours[j];
    const double limit = 0.5 * q.squaredNorm ();
    if (limit <= 0)
      continue;
    next.clear ();
    for (std::size_t k = 0; k < cell.size (); ++k)
    {
      const CellVertex& a = cell[k];
      const CellVertex& b = cell[(k + 1) % cell.size ()];
      const double da = a.p.dot (q) - limit, db = b.p.dot (q) - limit;
      const bool in_a = da <= 0, in_b = db <= 0;
      const Eigen::Vector2d cross = a.p + (b.p - a.p) * (da / (da - db));
      if (in_a && in_b)
        next.push_back (a);
      else if (in_a)
      {
        next.push_back (a);
        next.push_back ({cross, static_cast<int> (j)});
      }
      else if (in_b)
        next.push_back ({cross, a.edge_label});
    }
    cell.swap (next);
    if (cell.empty ())
      break;
  }
  return cell;
}

} // namespace

Surface
localTriangulation (const Surface& cloud, int k)
{
  const int n = cloud.numVertices ();
  if (n < k + 1)
    throw SurfaceError (cloud.origin + ": a point cloud needs at least " + std::to_string (k + 1) + " points, it has " +
                        std::to_string (n));
  const auto pcl_cloud = toPointCloud (cloud);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (pcl_cloud);
  std::vector<Eigen::RowVector3i> faces;
  faces.reserve (static_cast<std::size_t> (n) * static_cast<std::size_t> (k));
  pcl::Indices idx;
  std::vector<float> sq;
  for (int i = 0; i < n; ++i)
  {
    tree.nearestKSearch ((*pcl_cloud)[static_cast<std::size_t> (i)], k + 1, idx, sq);
    const Eigen::Vector3d p = cloud.vertices.row (i).transpose ();
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero ();
    for (auto j : idx)
    {
      const Eigen::Vector3d d = cloud.vertices.row (j).transpose () - p;
      cov += d * d.transpose ();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es (cov);
    const Eigen::Vector3d u = es.eigenvectors ().col (2), v = es.eigenvectors ().col (1);
    // Coincident points (a scan's repeated returns, a mesh's duplicated vertices) would share
    // one bisector and make a zero-area triangle, whose cotangent weights are unbounded: each
    // neighbour position is taken once, and one at the point itself not at all.
    std::vector<Eigen::Vector2d> planar;
    std::vector<int> ids;
    std::vector<Eigen::Vector3d> offsets;
    for (auto j : idx)
    {
      const Eigen::Vector3d d = cloud.vertices.row (j).transpose () - p;
      const bool repeated = d.squaredNorm () == 0.0 ||
                            std::any_of (offsets.begin (), offsets.end (), [&] (const Eigen::Vector3d& o) { return o == d; });
      if (j == i || repeated)
        continue;
      offsets.push_back (d);
      planar.emplace_back (d.dot (u), d.dot (v));
      ids.push_back (j);
    }
    // The Delaunay neighbours are those whose bisectors bound the Voronoi cell; consecutive
    // ones (in the cell's order) make the triangles of the point's one-ring.
    const auto cell = voronoiCell (planar);
    std::vector<int> ring;
    for (const auto& c : cell)
      if (ring.empty () || ring.back () != c.edge_label)
        ring.push_back (c.edge_label);
    if (ring.size () > 1 && ring.front () == ring.back ())
      ring.pop_back ();
    for (std::size_t a = 0; a < ring.size () && ring.size () > 2; ++a)
    {
      const int first = ring[a], second = ring[(a + 1) % ring.size ()];
      if (first < 0 || second < 0)
        continue;
      // Three collinear points (in space, though not in the tangent plane) bound no area.
      const Eigen::Vector3d e1 = offsets[static_cast<std::size_t> (first)], e2 = offsets[static_cast<std::size_t> (second)];
      const double longest = std::max (e1.squaredNorm (), e2.squaredNorm ());
      if (e1.cross (e2).squaredNorm () <= 1e-24 * longest * longest)
        continue;
      faces.emplace_back (i, ids[static_cast<std::size_t> (first)], ids[static_cast<std::size_t> (second)]);
    }
  }
  Surface out;
  out.vertices = cloud.vertices;
  out.origin = cloud.origin + " (local triangulation)";
  out.faces.resize (static_cast<Eigen::Index> (faces.size ()), 3);
  for (std::size_t f = 0; f < faces.size (); ++f)
    out.faces.row (static_cast<Eigen::Index> (f)) = faces[f];
  return out;
}

} // namespace sgsoft
} // namespace pcl

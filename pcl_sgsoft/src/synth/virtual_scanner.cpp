#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3
point (const Eigen::Vector3d& p)
{
  return {p.x (), p.y (), p.z ()};
}

/** The corner of triangle \a f nearest \a hit in barycentric terms. */
int
nearestCorner (const Surface& mesh, int f, const Eigen::Vector3d& hit)
{
  const Eigen::Vector3d a = mesh.vertices.row (mesh.faces (f, 0)).transpose (), b = mesh.vertices.row (mesh.faces (f, 1)).transpose (),
                        c = mesh.vertices.row (mesh.faces (f, 2)).transpose ();
  const Eigen::Vector3d n = (b - a).cross (c - a);
  const double area = n.squaredNorm ();
  if (!(area > 0))
    return mesh.faces (f, 0);
  const double weights[3] = {(c - b).cross (hit - b).dot (n) / area, (a - c).cross (hit - c).dot (n) / area,
                             (b - a).cross (hit - a).dot (n) / area};
  const int best = static_cast<int> (std::max_element (weights, weights + 3) - weights);
  return mesh.faces (f, best);
}

/** Range-image triangles between neighbouring returns (two per full 2 x 2 block, one where a
 * corner is missing) whose depths differ by at most \a jump. */
Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>
rangeImageFaces (const std::vector<int>& index, const std::vector<double>& depth, int rows, int cols, double jump)
{
  std::vector<Eigen::Vector3i> faces;
  const auto at = [&] (int r, int c) { return index[static_cast<std::size_t> (r * cols + c)]; };
  const auto close = [&] (int i, int j) { return std::abs (depth[static_cast<std::size_t> (i)] - depth[static_cast<std::size_t> (j)]) <= jump; };
  const auto add = [&] (int a, int b, int c) {
    if (a >= 0 && b >= 0 && c >= 0 && close (a, b) && close (b, c) && close (a, c))
      faces.emplace_back (a, b, c);
  };
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c)
    {
      const int a = at (r, c), b = at (r, c + 1), d = at (r + 1, c), e = at (r + 1, c + 1);
      if (a >= 0 && e >= 0)
      {
        add (a, e, b);
        add (a, d, e);
      }
      else
      {
        add (a, d, b);
        add (b, d, e);
      }
    }
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> out (static_cast<Eigen::Index> (faces.size ()), 3);
  for (std::size_t f = 0; f < faces.size (); ++f)
    out.row (static_cast<Eigen::Index> (f)) = faces[f].transpose ();
  return out;
}

} // namespace

VirtualScan
virtualScan (const Surface& mesh, const VirtualScanOptions& o)
{
  if (mesh.isPointCloud ())
    throw std::invalid_argument ("virtualScan: " + mesh.origin + " is a point cloud; the scanner needs triangles");
  if (!(o.direction.norm () > 0) || o.rows < 1 || o.cols < 1 || !(o.dropout >= 0 && o.dropout < 1))
    throw std::invalid_argument ("virtualScan: a direction, a non-empty image and a dropout in [0, 1) are needed");
  const Eigen::Vector3d view = o.direction.normalized ();
  // An image plane across the view: u and v span it, the rays run along view.
  const Eigen::Vector3d u = view.unitOrthogonal (), v = view.cross (u);
  Triangles triangles;
  triangles.reserve (static_cast<std::size_t> (mesh.numFaces ()));
  for (int f = 0; f < mesh.numFaces (); ++f)
    triangles.emplace_back (point (mesh.vertices.row (mesh.faces (f, 0)).transpose ()),
                            point (mesh.vertices.row (mesh.faces (f, 1)).transpose ()),
                            point (mesh.vertices.row (mesh.faces (f, 2)).transpose ()));
  const Tree tree (triangles.begin (), triangles.end ());
  const Eigen::MatrixXd projected = mesh.vertices * (Eigen::Matrix3d () << u, v, view).finished ();
  const Eigen::RowVector3d low = projected.colwise ().minCoeff (), high = projected.colwise ().maxCoeff ();
  const double sigma = o.noise * std::sqrt (totalArea (mesh)), margin = 1e-3 * (high - low).head<2> ().norm ();

  std::mt19937_64 rng (o.seed);
  std::normal_distribution<double> noise (0.0, 1.0);
  std::uniform_real_distribution<double> keep (0.0, 1.0);
  VirtualScan scan;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> depth;
  std::vector<int> index (static_cast<std::size_t> (o.rows * o.cols), -1);
  for (int r = 0; r < o.rows; ++r)
    for (int c = 0; c < o.cols; ++c)
    {
      const double x = low[0] - margin + (high[0] - low[0] + 2 * margin) * (c + 0.5) / o.cols;
      const double y = low[1] - margin + (high[1] - low[1] + 2 * margin) * (r + 0.5) / o.rows;
      const Eigen::Vector3d origin = x * u + y * v + (low[2] - 1.0 - margin) * view;
      const auto hit = tree.first_intersection (Kernel::Ray_3 (point (origin), point (origin + view)));
      const double draw = keep (rng), jitter = noise (rng); // drawn for every ray: reproducible images
      if (!hit || draw < o.dropout)
        continue;
      const Kernel::Point_3* p = boost::get<Kernel::Point_3> (&hit->first);
      if (!p)
        continue; // a ray along a triangle's plane: no single return
      const Eigen::Vector3d at (p->x (), p->y (), p->z ());
      const int face = static_cast<int> (hit->second - triangles.begin ());
      index[static_cast<std::size_t> (r * o.cols + c)] = static_cast<int> (points.size ());
      points.push_back (at + sigma * jitter * view);
      depth.push_back ((at - origin).dot (view));
      scan.source_vertex.push_back (nearestCorner (mesh, face, at));
    }
  if (points.empty ())
    throw std::invalid_argument ("virtualScan: the scanner saw nothing of " + mesh.origin);
  scan.surface.origin = mesh.origin + " (virtual scan)";
  scan.surface.vertices.resize (static_cast<Eigen::Index> (points.size ()), 3);
  for (std::size_t i = 0; i < points.size (); ++i)
    scan.surface.vertices.row (static_cast<Eigen::Index> (i)) = points[i].transpose ();
  if (o.triangulate_depth_jump > 0)
  {
    const double spacing = std::max ((high[0] - low[0]) / o.cols, (high[1] - low[1]) / o.rows);
    scan.surface.faces = rangeImageFaces (index, depth, o.rows, o.cols, o.triangulate_depth_jump * spacing);
  }
  return scan;
}

std::vector<Eigen::Vector3d>
aroundTheBody (int count)
{
  if (count < 1)
    throw std::invalid_argument ("aroundTheBody: at least one view");
  std::vector<Eigen::Vector3d> views;
  for (int k = 0; k < count; ++k)
  {
    // Front first, then the back, then the sides: the k-th of count evenly spaced headings.
    const int order[4] = {0, 2, 1, 3};
    const double angle = count <= 4 ? order[k] * M_PI / 2 : 2 * M_PI * k / count;
    views.emplace_back (std::sin (angle), 0.0, -std::cos (angle));
  }
  return views;
}

VirtualScan
virtualScanFrom (const Surface& mesh, const std::vector<Eigen::Vector3d>& directions, const VirtualScanOptions& options)
{
  if (directions.empty ())
    throw std::invalid_argument ("virtualScanFrom: at least one direction");
  VirtualScan merged;
  std::vector<Eigen::RowVector3d> points;
  VirtualScanOptions o = options;
  for (const Eigen::Vector3d& direction : directions)
  {
    o.direction = direction;
    const VirtualScan one = virtualScan (mesh, o);
    ++o.seed;
    for (int i = 0; i < one.surface.numVertices (); ++i)
      points.push_back (one.surface.vertices.row (i));
    merged.source_vertex.insert (merged.source_vertex.end (), one.source_vertex.begin (), one.source_vertex.end ());
  }
  merged.surface.origin = mesh.origin + " (" + std::to_string (directions.size ()) + "-view scan)";
  merged.surface.vertices.resize (static_cast<Eigen::Index> (points.size ()), 3);
  for (std::size_t i = 0; i < points.size (); ++i)
    merged.surface.vertices.row (static_cast<Eigen::Index> (i)) = points[i];
  return merged;
}

VirtualScan
virtualScanAroundTheBody (const Surface& mesh, int views, const VirtualScanOptions& options)
{
  return virtualScanFrom (mesh, aroundTheBody (views), options);
}

VirtualScan
randomTrainingScan (const Surface& mesh, std::mt19937_64& rng, const TrainingScanOptions& options)
{
  std::uniform_real_distribution<double> u (0.0, 1.0);
  // A heading all round the body and a sensor from a little below to well above the waist.
  const auto looking = [] (double heading, double elevation) {
    return Eigen::Vector3d (std::sin (heading) * std::cos (elevation), -std::sin (elevation),
                            -std::cos (heading) * std::cos (elevation));
  };
  // Drawn only when asked for, so that scans drawn without it stay as they were.
  const bool all_round = options.all_round > 0 && u (rng) < options.all_round;
  const double heading = 2 * M_PI * u (rng), elevation = -0.3 + 0.9 * u (rng);
  std::vector<Eigen::Vector3d> directions{looking (heading, elevation)};
  if (all_round)
  {
    const int sensors = u (rng) < 0.5 ? 3 : 4;
    for (int k = 1; k < sensors; ++k)
      directions.push_back (looking (heading + 2 * M_PI * k / sensors + 0.4 * (u (rng) - 0.5), -0.3 + 0.9 * u (rng)));
  }
  else if (u (rng) < options.second_sensor) // a second sensor roughly opposite
    directions.push_back (looking (heading + M_PI + (u (rng) - 0.5), -0.3 + 0.9 * u (rng)));
  VirtualScanOptions o;
  // About 2,500-8,000 returns in all (a body fills some 40% of its silhouette's rectangle), so
  // that the scan is described as it is, not through a working proxy.
  o.rows = o.cols = static_cast<int> ((80 + 60 * u (rng)) / std::sqrt (static_cast<double> (directions.size ())));
  o.noise = 0.004 * u (rng);
  o.dropout = 0.2 * u (rng);
  o.seed = rng ();
  return virtualScanFrom (mesh, directions, o);
}

} // namespace sgsoft
} // namespace pcl

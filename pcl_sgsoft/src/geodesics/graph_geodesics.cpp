#include <pcl_sgsoft/geodesics/graph_geodesics.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_error.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>

namespace pcl {
namespace sgsoft {

GraphGeodesics::GraphGeodesics (const Surface& surface, int k, bool bridge_components)
{
  const int n = surface.numVertices ();
  if (n == 0)
    throw SurfaceError (surface.origin + ": empty point cloud");
  if (k < 1)
    throw std::invalid_argument ("GraphGeodesics: k must be at least 1");
  adjacency_.assign (static_cast<std::size_t> (n), {});
  auto cloud = toPointCloud (surface);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud);
  const int kq = std::min (k + 1, n);
  pcl::Indices idx;
  std::vector<float> sq;
  for (int i = 0; i < n; ++i)
  {
    tree.nearestKSearch ((*cloud)[static_cast<std::size_t> (i)], kq, idx, sq);
    for (std::size_t j = 0; j < idx.size (); ++j)
    {
      if (idx[j] == i)
        continue;
      const double w = (surface.vertices.row (i) - surface.vertices.row (idx[j])).norm ();
      // Symmetrise: an edge of either endpoint's neighbourhood is an edge of the graph.
      adjacency_[static_cast<std::size_t> (i)].emplace_back (idx[j], w);
      adjacency_[static_cast<std::size_t> (idx[j])].emplace_back (i, w);
    }
  }
  for (auto& a : adjacency_)
  {
    std::sort (a.begin (), a.end ());
    a.erase (std::unique (a.begin (), a.end (), [] (const auto& x, const auto& y) { return x.first == y.first; }),
             a.end ());
  }
  if (bridge_components)
    bridgeComponents (surface);
  const Eigen::VectorXd d = distancesFrom (0);
  const auto unreachable = (d.array () == std::numeric_limits<double>::infinity ()).count ();
  if (unreachable > 0)
    throw SurfaceError (surface.origin + ": the " + std::to_string (k) + "-NN graph is disconnected (" +
                        std::to_string (unreachable) + " of " + std::to_string (n) +
                        " points unreachable from point 0); increase k or remove outliers");
}

GraphGeodesics
GraphGeodesics::alongMeshEdges (const Surface& mesh)
{
  GraphGeodesics g;
  g.adjacency_.assign (static_cast<std::size_t> (mesh.numVertices ()), {});
  for (int f = 0; f < mesh.numFaces (); ++f)
    for (int c = 0; c < 3; ++c)
    {
      const int a = mesh.faces (f, c), b = mesh.faces (f, (c + 1) % 3);
      const double w = (mesh.vertices.row (a) - mesh.vertices.row (b)).norm ();
      // Each interior edge comes from both of its faces; the duplicate costs nothing but a relaxation.
      g.adjacency_[static_cast<std::size_t> (a)].emplace_back (b, w);
      g.adjacency_[static_cast<std::size_t> (b)].emplace_back (a, w);
    }
  return g;
}

void
GraphGeodesics::bridgeComponents (const Surface& surface)
{
  const int n = numVertices ();
  for (;;)
  {
    // Label the pieces by breadth-first search.
    std::vector<int> piece (static_cast<std::size_t> (n), -1);
    std::vector<int> sizes;
    for (int start = 0; start < n; ++start)
    {
      if (piece[static_cast<std::size_t> (start)] >= 0)
        continue;
      const int id = static_cast<int> (sizes.size ());
      sizes.push_back (0);
      std::vector<int> stack{start};
      piece[static_cast<std::size_t> (start)] = id;
      while (!stack.empty ())
      {
        const int u = stack.back ();
        stack.pop_back ();
        ++sizes.back ();
        for (const auto& e : adjacency_[static_cast<std::size_t> (u)])
          if (piece[static_cast<std::size_t> (e.first)] < 0)
          {
            piece[static_cast<std::size_t> (e.first)] = id;
            stack.push_back (e.first);
          }
      }
    }
    if (sizes.size () <= 1)
      return;
    // The smallest piece joins the rest through its closest pair of points.
    const int small = static_cast<int> (std::min_element (sizes.begin (), sizes.end ()) - sizes.begin ());
    auto rest = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
    std::vector<int> rest_index;
    for (int i = 0; i < n; ++i)
      if (piece[static_cast<std::size_t> (i)] != small)
      {
        rest->push_back (pcl::PointXYZ (static_cast<float> (surface.vertices (i, 0)), static_cast<float> (surface.vertices (i, 1)),
                                        static_cast<float> (surface.vertices (i, 2))));
        rest_index.push_back (i);
      }
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud (rest);
    pcl::Indices idx (1);
    std::vector<float> sq (1);
    int best_from = -1, best_to = -1;
    float best = std::numeric_limits<float>::infinity ();
    for (int i = 0; i < n; ++i)
      if (piece[static_cast<std::size_t> (i)] == small)
      {
        const pcl::PointXYZ p (static_cast<float> (surface.vertices (i, 0)), static_cast<float> (surface.vertices (i, 1)),
                               static_cast<float> (surface.vertices (i, 2)));
        if (tree.nearestKSearch (p, 1, idx, sq) == 1 && sq[0] < best)
        {
          best = sq[0];
          best_from = i;
          best_to = rest_index[static_cast<std::size_t> (idx[0])];
        }
      }
    const double w = (surface.vertices.row (best_from) - surface.vertices.row (best_to)).norm ();
    adjacency_[static_cast<std::size_t> (best_from)].emplace_back (best_to, w);
    adjacency_[static_cast<std::size_t> (best_to)].emplace_back (best_from, w);
  }
}

Eigen::VectorXd
GraphGeodesics::distancesFrom (const std::vector<int>& sources) const
{
  checkSources (sources);
  Eigen::VectorXd dist = Eigen::VectorXd::Constant (numVertices (), std::numeric_limits<double>::infinity ());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int s : sources)
  {
    dist[s] = 0.0;
    queue.emplace (0.0, s);
  }
  while (!queue.empty ())
  {
    const auto [d, u] = queue.top ();
    queue.pop ();
    if (d > dist[u])
      continue;
    for (const auto& [v, w] : adjacency_[static_cast<std::size_t> (u)])
      if (d + w < dist[v])
      {
        dist[v] = d + w;
        queue.emplace (dist[v], v);
      }
  }
  return dist;
}

} // namespace sgsoft
} // namespace pcl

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

GraphGeodesics::GraphGeodesics (const Surface& surface, int k)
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
  const Eigen::VectorXd d = distancesFrom (0);
  const auto unreachable = (d.array () == std::numeric_limits<double>::infinity ()).count ();
  if (unreachable > 0)
    throw SurfaceError (surface.origin + ": the " + std::to_string (k) + "-NN graph is disconnected (" +
                        std::to_string (unreachable) + " of " + std::to_string (n) +
                        " points unreachable from point 0); increase k or remove outliers");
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

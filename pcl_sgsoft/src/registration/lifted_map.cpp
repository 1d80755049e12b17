#include <pcl_sgsoft/registration/lifted_map.h>

#include <pcl_sgsoft/mesh/pcl_conversions.h>

#include "../blas_threads.h"
#include "../parallel_for.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {
namespace {

/** Original vertices grouped by the proxy vertex that owns them (their largest weight). */
std::vector<std::vector<int>>
ownedVertices (const WorkingProxy& proxy)
{
  std::vector<std::vector<int>> owned (static_cast<std::size_t> (proxy.surface.numVertices ()));
  for (int i = 0; i < proxy.originalVertices (); ++i)
    owned[static_cast<std::size_t> (proxy.anchors (i, 0))].push_back (i);
  return owned;
}

/** The proxy vertices within \a rings edges of \a seeds. */
std::vector<int>
ringsAround (const WorkingProxy& proxy, std::vector<int> seeds, int rings, std::vector<char>& mark)
{
  std::vector<int> all;
  for (int s : seeds)
    if (!mark[static_cast<std::size_t> (s)])
    {
      mark[static_cast<std::size_t> (s)] = 1;
      all.push_back (s);
    }
  std::size_t frontier_begin = 0;
  for (int r = 0; r < rings; ++r)
  {
    const std::size_t frontier_end = all.size ();
    for (std::size_t f = frontier_begin; f < frontier_end; ++f)
      for (int n : proxy.neighbours[static_cast<std::size_t> (all[f])])
        if (!mark[static_cast<std::size_t> (n)])
        {
          mark[static_cast<std::size_t> (n)] = 1;
          all.push_back (n);
        }
    frontier_begin = frontier_end;
  }
  for (int v : all)
    mark[static_cast<std::size_t> (v)] = 0;
  return all;
}

/** The original vertex traced with most weight to proxy vertex \a q (the first one traced to it
 * at all when none has it first; vertex 0 when none is). Rare: only for proxy vertices that own
 * nothing. */
int
nearestOwnerOf (const WorkingProxy& proxy, int q)
{
  int best = -1;
  float best_weight = -1;
  for (int t = 0; t < proxy.originalVertices (); ++t)
    for (int a = 0; a < 3; ++a)
      if (proxy.anchors (t, a) == q && proxy.weights (t, a) > best_weight)
      {
        best = t;
        best_weight = proxy.weights (t, a);
      }
  return std::max (best, 0);
}

/** A proxy map has one target proxy vertex for each source proxy vertex. */
void
checkProxyMap (const char* who, const WorkingProxy& source, const WorkingProxy& target, const std::vector<int>& proxy_map)
{
  if (static_cast<int> (proxy_map.size ()) != source.surface.numVertices ())
    throw std::invalid_argument (std::string (who) + ": the proxy map has " + std::to_string (proxy_map.size ()) +
                                 " entries for a source proxy of " + std::to_string (source.surface.numVertices ()) +
                                 " vertices");
  for (int q : proxy_map)
    if (q < 0 || q >= target.surface.numVertices ())
      throw std::invalid_argument (std::string (who) + ": the proxy map names target proxy vertex " + std::to_string (q) +
                                   " of " + std::to_string (target.surface.numVertices ()));
}

void
checkShape (const LiftedShape& s, const char* which)
{
  if (!s.proxy)
    throw std::invalid_argument (std::string ("liftedMap: the ") + which + " has no proxy");
  if (s.descriptors.rows () != s.proxy->originalVertices ())
    throw std::invalid_argument (std::string ("liftedMap: the ") + which + " has " + std::to_string (s.descriptors.rows ()) +
                                 " descriptors for " + std::to_string (s.proxy->originalVertices ()) + " vertices");
}

} // namespace

NearestNeighbours
liftedMap (const LiftedShape& source, const LiftedShape& target, const std::vector<int>& proxy_map, int rings)
{
  checkShape (source, "source");
  checkShape (target, "target");
  if (source.descriptors.cols () != target.descriptors.cols ())
    throw std::invalid_argument ("liftedMap: descriptor sizes differ");
  const WorkingProxy& sp = *source.proxy;
  const WorkingProxy& tp = *target.proxy;
  checkProxyMap ("liftedMap", sp, tp, proxy_map);
  const auto source_owned = ownedVertices (sp);
  const auto target_owned = ownedVertices (tp);

  // The blocks run on parallelChunks' threads; Eigen's own threads inside them would only spin.
  const ScopedSearchThreads one_eigen_thread;
  NearestNeighbours out;
  out.index.assign (static_cast<std::size_t> (source.descriptors.rows ()), -1);
  out.score.assign (out.index.size (), -2.0f);
  // One block per source proxy vertex: its owned vertices against one candidate set, as one
  // matrix product.
  parallelChunks (sp.surface.numVertices (), [&] (long begin, long end) {
    std::vector<char> mark (static_cast<std::size_t> (tp.surface.numVertices ()), 0);
    DescriptorMatrix queries, candidates_rows;
    Eigen::MatrixXf products;
    std::vector<int> candidates;
    for (long p = begin; p < end; ++p)
    {
      const auto& owned = source_owned[static_cast<std::size_t> (p)];
      if (owned.empty ())
        continue;
      std::vector<int> seeds{proxy_map[static_cast<std::size_t> (p)]};
      for (int n : sp.neighbours[static_cast<std::size_t> (p)])
        seeds.push_back (proxy_map[static_cast<std::size_t> (n)]);
      candidates.clear ();
      for (int q : ringsAround (tp, seeds, rings, mark))
      {
        const auto& list = target_owned[static_cast<std::size_t> (q)];
        candidates.insert (candidates.end (), list.begin (), list.end ());
      }
      if (candidates.empty ())
        continue;
      queries.resize (static_cast<Eigen::Index> (owned.size ()), source.descriptors.cols ());
      for (std::size_t r = 0; r < owned.size (); ++r)
        queries.row (static_cast<Eigen::Index> (r)) = source.descriptors.row (owned[r]);
      candidates_rows.resize (static_cast<Eigen::Index> (candidates.size ()), target.descriptors.cols ());
      for (std::size_t c = 0; c < candidates.size (); ++c)
        candidates_rows.row (static_cast<Eigen::Index> (c)) = target.descriptors.row (candidates[c]);
      products.noalias () = queries * candidates_rows.transpose ();
      for (std::size_t r = 0; r < owned.size (); ++r)
      {
        Eigen::Index best;
        const float score = products.row (static_cast<Eigen::Index> (r)).maxCoeff (&best);
        out.index[static_cast<std::size_t> (owned[r])] = candidates[static_cast<std::size_t> (best)];
        out.score[static_cast<std::size_t> (owned[r])] = score;
      }
    }
  }, 64);
  // A source vertex whose neighbourhood maps onto target proxy vertices that own nothing (a
  // proxy vertex no original vertex was traced to) falls back to the image's nearest owner.
  for (std::size_t i = 0; i < out.index.size (); ++i)
    if (out.index[i] < 0)
    {
      const int best = nearestOwnerOf (tp, proxy_map[static_cast<std::size_t> (sp.anchors (static_cast<Eigen::Index> (i), 0))]);
      out.index[i] = best;
      out.score[i] = source.descriptors.row (static_cast<Eigen::Index> (i)).dot (target.descriptors.row (best));
    }
  return out;
}

NearestNeighbours
liftedMapByPosition (const LiftedShape& source, const LiftedShape& target, const std::vector<int>& proxy_map)
{
  if (!source.proxy || !target.proxy || !target.surface)
    throw std::invalid_argument ("liftedMapByPosition: needs both proxies and the target surface");
  const WorkingProxy& sp = *source.proxy;
  const WorkingProxy& tp = *target.proxy;
  checkProxyMap ("liftedMapByPosition", sp, tp, proxy_map);
  if (target.surface->numVertices () != tp.originalVertices ())
    throw std::invalid_argument ("liftedMapByPosition: the target surface is not the one its proxy was built from");
  const auto target_owned = ownedVertices (tp);
  const bool scored = source.descriptors.rows () == sp.originalVertices () &&
                      target.descriptors.rows () == tp.originalVertices () &&
                      source.descriptors.cols () == target.descriptors.cols ();
  const auto& positions = target.surface->vertices;
  // The nearest target vertex to the blended image is taken from a k-d tree when it is owned near
  // the images (the usual case); otherwise, where another sheet of the surface is closer than
  // the right one (legs together), from a scan of the vertices owned there.
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (toPointCloud (*target.surface));
  NearestNeighbours out;
  out.index.assign (static_cast<std::size_t> (sp.originalVertices ()), 0);
  out.score.assign (out.index.size (), 0.0f);
  parallelChunks (sp.originalVertices (), [&] (long begin, long end) {
    std::vector<char> mark (static_cast<std::size_t> (tp.surface.numVertices ()), 0);
    std::vector<int> nearest (1);
    std::vector<float> nearest_d2 (1);
    for (long i = begin; i < end; ++i)
    {
      std::vector<int> images;
      Eigen::RowVector3d blended = Eigen::RowVector3d::Zero ();
      for (int a = 0; a < 3; ++a)
      {
        const int image = proxy_map[static_cast<std::size_t> (sp.anchors (i, a))];
        blended += static_cast<double> (sp.weights (i, a)) * tp.surface.vertices.row (image);
        if (a == 0 || sp.weights (i, a) > 0)
          images.push_back (image);
      }
      const auto around = ringsAround (tp, images, 1, mark);
      pcl::PointXYZ query;
      query.getVector3fMap () = blended.transpose ().cast<float> ();
      int best = -1;
      if (tree.nearestKSearch (query, 1, nearest, nearest_d2) == 1 &&
          std::find (around.begin (), around.end (), tp.anchors (nearest[0], 0)) != around.end ())
        best = nearest[0];
      double best_d = 0;
      if (best < 0)
        for (int q : around)
          for (int t : target_owned[static_cast<std::size_t> (q)])
          {
            const double d = (positions.row (t) - blended).squaredNorm ();
            if (best < 0 || d < best_d)
            {
              best = t;
              best_d = d;
            }
          }
      if (best < 0) // the images own nothing: the nearest vertex traced to the first image
        best = nearestOwnerOf (tp, proxy_map[static_cast<std::size_t> (sp.anchors (i, 0))]);
      out.index[static_cast<std::size_t> (i)] = best;
      if (scored)
        out.score[static_cast<std::size_t> (i)] = source.descriptors.row (i).dot (target.descriptors.row (best));
    }
  }, 1024);
  return out;
}

double
liftedSearchRecall (const LiftedShape& source, const LiftedShape& target, const std::vector<int>& map, int samples)
{
  const Eigen::Index n = source.descriptors.rows ();
  samples = static_cast<int> (std::min<Eigen::Index> (std::max (1, samples), n));
  DescriptorMatrix queries (samples, source.descriptors.cols ());
  std::vector<int> rows (static_cast<std::size_t> (samples));
  for (int s = 0; s < samples; ++s)
  {
    rows[static_cast<std::size_t> (s)] = static_cast<int> ((static_cast<long> (s) * n) / samples);
    queries.row (s) = source.descriptors.row (rows[static_cast<std::size_t> (s)]);
  }
  const auto exact = exactNearestNeighbours (queries, target.descriptors, DescriptorMetric::Cosine);
  int same = 0;
  for (int s = 0; s < samples; ++s)
  {
    const int lifted = map[static_cast<std::size_t> (rows[static_cast<std::size_t> (s)])];
    // Equal scores count as found: ties between identical descriptors are not misses.
    const float lifted_score = source.descriptors.row (rows[static_cast<std::size_t> (s)]).dot (target.descriptors.row (lifted));
    same += lifted == exact.index[static_cast<std::size_t> (s)] || lifted_score >= exact.score[static_cast<std::size_t> (s)];
  }
  return static_cast<double> (same) / samples;
}

std::vector<int>
liftedDenseMap (const LiftedShape& source, const LiftedShape& target, const std::vector<int>& proxy_map,
                const DenseMapOptions& options)
{
  return (options.refine || options.left_right ? liftedMapByPosition (source, target, proxy_map)
                                               : liftedMap (source, target, proxy_map))
      .index;
}

} // namespace sgsoft
} // namespace pcl

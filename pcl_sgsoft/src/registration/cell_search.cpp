#include "cell_search.h"

#include "../blas_product.h"
#include "../parallel_for.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

ZoomOutCells
cellsOf (const DescriptorMatrix& reference, const DescriptorMatrix& seeds)
{
  const std::vector<int> owner = exactNearestNeighbours (reference, seeds, DescriptorMetric::Euclidean).index;
  ZoomOutCells cells;
  cells.reference_rows = static_cast<int> (reference.rows ());
  cells.reference_columns = static_cast<int> (reference.cols ());
  cells.start.assign (static_cast<std::size_t> (seeds.rows ()) + 1, 0);
  for (int c : owner)
    ++cells.start[static_cast<std::size_t> (c) + 1];
  for (std::size_t c = 1; c < cells.start.size (); ++c)
    cells.start[c] += cells.start[c - 1];
  cells.members.resize (owner.size ());
  std::vector<int> next (cells.start.begin (), cells.start.end () - 1);
  for (std::size_t v = 0; v < owner.size (); ++v)
    cells.members[static_cast<std::size_t> (next[static_cast<std::size_t> (owner[v])]++)] = static_cast<int> (v);
  return cells;
}

/** The \a count smallest entries of \a distances, by index (ascending distance). */
void
smallest (const float* distances, int n, int count, std::vector<int>& out)
{
  out.clear ();
  for (int s = 0; s < n; ++s)
  {
    if (static_cast<int> (out.size ()) == count && distances[s] >= distances[out.back ()])
      continue;
    if (static_cast<int> (out.size ()) == count)
      out.pop_back ();
    auto at = std::upper_bound (out.begin (), out.end (), s, [&] (int a, int b) { return distances[a] < distances[b]; });
    out.insert (at, s);
  }
}

} // namespace

std::vector<int>
nearestThroughCells (const DescriptorMatrix& query, const DescriptorMatrix& reference, const std::vector<int>& sample,
                     int probes, ZoomOutCells& cells)
{
  if (query.cols () != reference.cols () || sample.empty () || probes < 1)
    throw std::invalid_argument ("nearestThroughCells: the query, reference or sample do not fit");
  DescriptorMatrix seeds (static_cast<Eigen::Index> (sample.size ()), reference.cols ());
  for (std::size_t s = 0; s < sample.size (); ++s)
    seeds.row (static_cast<Eigen::Index> (s)) = reference.row (sample[s]);
  if (cells.start.empty ())
    cells = cellsOf (reference, seeds);
  else if (cells.reference_rows != reference.rows () || cells.reference_columns != reference.cols () ||
           cells.start.size () != sample.size () + 1)
    throw std::invalid_argument ("nearestThroughCells: the cells were made for another target");
  const Eigen::VectorXf reference_sq = reference.rowwise ().squaredNorm ();
  const Eigen::RowVectorXf seed_sq = seeds.rowwise ().squaredNorm ().transpose ();
  const int seed_count = static_cast<int> (seeds.rows ());
  probes = std::min (probes, seed_count);

  constexpr int kBlock = 256;
  std::vector<int> out (static_cast<std::size_t> (query.rows ()));
  const long blocks = (static_cast<long> (query.rows ()) + kBlock - 1) / kBlock;
  parallelChunks (blocks, [&] (long first_block, long end_block) {
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> products;
    Eigen::RowVectorXf distances;
    std::vector<int> probed;
    for (long b = first_block; b < end_block; ++b)
    {
      const Eigen::Index start = b * kBlock, rows = std::min<Eigen::Index> (kBlock, query.rows () - start);
      products.resize (rows, seed_count);
      productWithTransposed (query.data () + start * query.cols (), static_cast<int> (rows), seeds.data (), seed_count,
                             static_cast<int> (query.cols ()), products.data ());
      for (Eigen::Index r = 0; r < rows; ++r)
      {
        distances = seed_sq - 2.0f * products.row (r);
        smallest (distances.data (), seed_count, probes, probed);
        const auto q = query.row (start + r);
        float best = std::numeric_limits<float>::infinity ();
        int best_row = sample[static_cast<std::size_t> (probed.front ())];
        for (int c : probed)
          for (int m = cells.start[static_cast<std::size_t> (c)]; m < cells.start[static_cast<std::size_t> (c) + 1]; ++m)
          {
            const int v = cells.members[static_cast<std::size_t> (m)];
            const float d = reference_sq[v] - 2.0f * q.dot (reference.row (v));
            if (d < best)
            {
              best = d;
              best_row = v;
            }
          }
        out[static_cast<std::size_t> (start + r)] = best_row;
      }
    }
  }, 1);
  return out;
}

} // namespace sgsoft
} // namespace pcl

#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include "../blas_product.h"
#include "../parallel_for.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {
namespace {

/** The largest (or smallest) value of \a row and its first index. Eigen's maxCoeff (&index) is a
 * scalar loop; the plain extreme is vectorised, and finding it again is a short scan. */
template <typename Row> float
extremeIndex (const Row& row, bool largest, Eigen::Index& index)
{
  const float value = largest ? row.maxCoeff () : row.minCoeff ();
  const float* begin = row.data ();
  index = std::find (begin, begin + row.size (), value) - begin;
  if (index == row.size ()) // a NaN somewhere: let Eigen decide as before
    return largest ? row.maxCoeff (&index) : row.minCoeff (&index);
  return value;
}

} // namespace

NearestNeighbours
exactNearestNeighbours (const DescriptorMatrix& query, const DescriptorMatrix& reference, DescriptorMetric metric,
                        int block_rows, bool with_second_best)
{
  if (query.cols () != reference.cols ())
    throw std::invalid_argument ("exactNearestNeighbours: descriptor sizes differ (" + std::to_string (query.cols ()) +
                                 " vs " + std::to_string (reference.cols ()) + ")");
  if (reference.rows () == 0)
    throw std::invalid_argument ("exactNearestNeighbours: no reference descriptors");
  block_rows = std::max (1, block_rows);

  // Cosine: compare unit rows. Euclidean: |q - r|^2 = |q|^2 - 2 q.r + |r|^2, and |q|^2
  // does not change which r wins, so each block needs only the product and |r|^2.
  DescriptorMatrix ref = reference;
  DescriptorMatrix qry = query;
  if (metric == DescriptorMetric::Cosine)
  {
    ref.rowwise ().normalize ();
    qry.rowwise ().normalize ();
  }
  const Eigen::RowVectorXf ref_sq = ref.rowwise ().squaredNorm ().transpose ();

  NearestNeighbours out;
  out.index.resize (static_cast<std::size_t> (query.rows ()));
  out.score.resize (static_cast<std::size_t> (query.rows ()));
  if (with_second_best)
    out.second_score.resize (static_cast<std::size_t> (query.rows ()));
  // Row-major so that a row of a block is contiguous; each block is one BLAS sgemm (OpenBLAS
  // through Debian's alternatives, several times faster than Eigen's generic kernel), the blocks
  // shared out over the cores.
  const Eigen::Index blocks = (qry.rows () + block_rows - 1) / block_rows;
  parallelChunks (blocks, [&] (long first_block, long end_block) {
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> products;
    Eigen::RowVectorXf distances;
    for (Eigen::Index start = first_block * block_rows; start < std::min<Eigen::Index> (qry.rows (), end_block * block_rows);
         start += block_rows)
    {
      const Eigen::Index rows = std::min<Eigen::Index> (block_rows, qry.rows () - start);
      products.resize (rows, ref.rows ());
      productWithTransposed (qry.data () + start * qry.cols (), static_cast<int> (rows), ref.data (),
                             static_cast<int> (ref.rows ()), static_cast<int> (ref.cols ()), products.data ());
      for (Eigen::Index r = 0; r < rows; ++r)
      {
        Eigen::Index best;
        const auto i = static_cast<std::size_t> (start + r);
        if (metric == DescriptorMetric::Cosine)
          out.score[i] = extremeIndex (products.row (r), true, best);
        else
        {
          distances = ref_sq - 2.0f * products.row (r);
          extremeIndex (distances, false, best);
          out.score[i] = (qry.row (start + r) - ref.row (best)).squaredNorm ();
        }
        out.index[i] = static_cast<int> (best);
        if (with_second_best)
        {
          float second = metric == DescriptorMetric::Cosine ? -2.0f : std::numeric_limits<float>::infinity ();
          for (Eigen::Index c = 0; c < products.cols (); ++c)
          {
            if (c == best)
              continue;
            if (metric == DescriptorMetric::Cosine)
              second = std::max (second, products (r, c));
            else
              second = std::min (second, ref_sq[c] - 2.0f * products (r, c));
          }
          if (metric == DescriptorMetric::Euclidean && std::isfinite (second))
            second += qry.row (start + r).squaredNorm ();
          out.second_score[i] = second;
        }
      }
    }
  }, 1);
  return out;
}

} // namespace sgsoft
} // namespace pcl

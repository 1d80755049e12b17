#include <pcl_sgsoft/registration/descriptor_matching.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {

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
  Eigen::MatrixXf products;
  for (Eigen::Index start = 0; start < qry.rows (); start += block_rows)
  {
    const Eigen::Index rows = std::min<Eigen::Index> (block_rows, qry.rows () - start);
    products.noalias () = qry.middleRows (start, rows) * ref.transpose ();
    for (Eigen::Index r = 0; r < rows; ++r)
    {
      Eigen::Index best;
      const auto i = static_cast<std::size_t> (start + r);
      if (metric == DescriptorMetric::Cosine)
      {
        out.score[i] = products.row (r).maxCoeff (&best);
      }
      else
      {
        (ref_sq - 2.0f * products.row (r)).minCoeff (&best);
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
  return out;
}

} // namespace sgsoft
} // namespace pcl

#include "../blas_product.h"
#include "../blas_threads.h"
#include "cell_search.h"

#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/registration/spectral_refinement.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace pcl {
namespace sgsoft {
namespace {

std::vector<int>
allRows (Eigen::Index n)
{
  std::vector<int> rows (static_cast<std::size_t> (n));
  std::iota (rows.begin (), rows.end (), 0);
  return rows;
}

/** Rows \a rows (all when empty) of \a m, as floats for the matrix products. */
template <typename Matrix> DescriptorMatrix
selectRows (const Matrix& m, const std::vector<int>& rows, Eigen::Index cols)
{
  if (rows.empty ())
    return m.leftCols (cols).template cast<float> ();
  DescriptorMatrix out (static_cast<Eigen::Index> (rows.size ()), cols);
  for (std::size_t i = 0; i < rows.size (); ++i)
    out.row (static_cast<Eigen::Index> (i)) = m.row (rows[i]).leftCols (cols).template cast<float> ();
  return out;
}

/** [a, weight * b] side by side. */
DescriptorMatrix
appendWeighted (const DescriptorMatrix& a, const DescriptorMatrix& b, double weight)
{
  DescriptorMatrix out (a.rows (), a.cols () + b.cols ());
  out << a, static_cast<float> (weight) * b;
  return out;
}

/** \a count distinct vertices of \a n, drawn by \a rng, ascending; all of them when count is 0 or >= n. */
std::vector<int>
sampleRows (int n, int count, std::mt19937_64& rng)
{
  std::vector<int> rows = allRows (n);
  if (count <= 0 || count >= n)
    return rows;
  for (int i = 0; i < count; ++i) // partial Fisher-Yates
  {
    const int j = i + static_cast<int> (rng () % static_cast<std::uint64_t> (n - i));
    std::swap (rows[static_cast<std::size_t> (i)], rows[static_cast<std::size_t> (j)]);
  }
  rows.resize (static_cast<std::size_t> (count));
  std::sort (rows.begin (), rows.end ());
  return rows;
}

void
checkBasis (const Eigenpairs& basis, const char* which)
{
  if (basis.vectors.rows () == 0 || basis.mass.size () != basis.vectors.rows ())
    throw std::invalid_argument (std::string ("zoomOut: the ") + which + " basis is empty or its mass has the wrong size");
}

/** The orthogonal factor of the polar decomposition, C (C^T C)^(-1/2) = U V^T of C's SVD, through
 * the symmetric eigensolver (several times faster than a Jacobi SVD at these sizes). */
Eigen::MatrixXd
nearestOrthogonal (const Eigen::MatrixXd& c)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig (c.transpose () * c);
  const double floor = 1e-12 * std::max (1e-300, eig.eigenvalues ().maxCoeff ());
  const Eigen::VectorXd inverse_root = eig.eigenvalues ().cwiseMax (floor).cwiseSqrt ().cwiseInverse ();
  return c * eig.eigenvectors () * inverse_root.asDiagonal () * eig.eigenvectors ().transpose ();
}

} // namespace

Eigen::MatrixXd
fitFunctionalMap (const Eigenpairs& source, const Eigenpairs& target, const std::vector<int>& source_to_target, int k,
                  const std::vector<int>& rows)
{
  const std::vector<int> used = rows.empty () ? allRows (source.vectors.rows ()) : rows;
  // Normal equations (A^T W A) C = A^T W B, W the source's vertex areas: k x k, well conditioned
  // because the eigenvectors are mass-orthonormal. The weighted rows are laid out as the columns
  // of k x n float matrices, so that both products are one BLAS call each (with Phi C below,
  // about 0.01 s of a 5k pair's 0.17 s of refinement CPU time against Eigen's double products);
  // the solve is in double.
  const auto n = static_cast<Eigen::Index> (used.size ());
  DescriptorMatrix at (k, n), bt (k, n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const int x = used[static_cast<std::size_t> (i)];
    const double w = std::sqrt (std::max (source.mass[x], 0.0));
    at.col (i) = (w * source.vectors.row (x).leftCols (k).transpose ()).cast<float> ();
    bt.col (i) = (w * target.vectors.row (source_to_target[static_cast<std::size_t> (x)]).leftCols (k).transpose ()).cast<float> ();
  }
  DescriptorMatrix ata_f (k, k), atb_f (k, k);
  productWithTransposed (at.data (), k, at.data (), k, static_cast<int> (n), ata_f.data ());
  productWithTransposed (at.data (), k, bt.data (), k, static_cast<int> (n), atb_f.data ());
  Eigen::MatrixXd ata = ata_f.cast<double> ();
  const Eigen::MatrixXd atb = atb_f.cast<double> ();
  // A tiny ridge keeps the solve defined when the sample is smaller than the basis.
  ata.diagonal ().array () += 1e-9 * std::max (1e-300, ata.diagonal ().maxCoeff ());
  return ata.ldlt ().solve (atb);
}

namespace {

/** Both sides of the nearest-neighbour step: Phi_S(x) C for the source rows, Phi_T for the
 * target rows, with the guide's weighted descriptors appended when it is active. */
std::pair<DescriptorMatrix, DescriptorMatrix>
embeddings (const Eigenpairs& source, const Eigenpairs& target, const Eigen::MatrixXd& c, const std::vector<int>& query_rows,
            const std::vector<int>& reference_rows, const DescriptorGuide& guide)
{
  const int k = static_cast<int> (c.rows ());
  // Phi_S C as one BLAS product with C's rows laid out as C^T's.
  const DescriptorMatrix phi = selectRows (source.vectors, query_rows, k), c_transposed = c.transpose ().cast<float> ();
  DescriptorMatrix query (phi.rows (), k);
  productWithTransposed (phi.data (), static_cast<int> (phi.rows ()), c_transposed.data (), k, k, query.data ());
  DescriptorMatrix reference = selectRows (target.vectors, reference_rows, k);
  if (guide.active ())
  {
    query = appendWeighted (query, selectRows (*guide.source, query_rows, guide.source->cols ()), guide.weight);
    reference = appendWeighted (reference, selectRows (*guide.target, reference_rows, guide.target->cols ()), guide.weight);
  }
  return {std::move (query), std::move (reference)};
}

/** The last step: every source vertex against every target vertex, exhaustively or through the
 * cells of the target sample (ZoomOutOptions::final_probes). */
std::vector<int>
finalPointMap (const Eigenpairs& source, const Eigenpairs& target, const Eigen::MatrixXd& c,
               const std::vector<int>& target_sample, const DescriptorGuide& guide, const ZoomOutOptions& o,
               ZoomOutCells* kept_cells)
{
  const bool through_cells = o.final_probes > 0 && target_sample.size () * 2 < static_cast<std::size_t> (target.vectors.rows ());
  if (!through_cells)
    return pointMapFromFunctionalMap (source, target, c, {}, {}, guide);
  const auto [query, reference] = embeddings (source, target, c, {}, {}, guide);
  ZoomOutCells cells;
  return nearestThroughCells (query, reference, target_sample, o.final_probes, kept_cells ? *kept_cells : cells);
}

} // namespace

std::vector<int>
pointMapFromFunctionalMap (const Eigenpairs& source, const Eigenpairs& target, const Eigen::MatrixXd& c,
                           const std::vector<int>& query_rows, const std::vector<int>& reference_rows,
                           const DescriptorGuide& guide)
{
  const auto [query, reference] = embeddings (source, target, c, query_rows, reference_rows, guide);
  std::vector<int> map = exactNearestNeighbours (query, reference, DescriptorMetric::Euclidean).index;
  if (!reference_rows.empty ())
    for (int& t : map)
      t = reference_rows[static_cast<std::size_t> (t)];
  return map;
}

std::vector<int>
zoomOutSourceSample (int source_vertices, const ZoomOutOptions& o)
{
  std::mt19937_64 rng (o.seed); // the first draw of zoomOut()'s generator
  return sampleRows (source_vertices, o.samples, rng);
}

std::vector<int>
zoomOut (const Eigenpairs& source, const Eigenpairs& target, const std::vector<int>& source_to_target,
         const ZoomOutOptions& o, const DescriptorMatrix* source_descriptors, const DescriptorMatrix* target_descriptors,
         ZoomOutCells* cells)
{
  checkBasis (source, "source");
  checkBasis (target, "target");
  const int ns = static_cast<int> (source.vectors.rows ()), nt = static_cast<int> (target.vectors.rows ());
  if (static_cast<int> (source_to_target.size ()) != ns)
    throw std::invalid_argument ("zoomOut: the map has " + std::to_string (source_to_target.size ()) +
                                 " entries for a source of " + std::to_string (ns) + " vertices");
  const int available = static_cast<int> (std::min (source.vectors.cols (), target.vectors.cols ()));
  if (o.initial_size < 1 || o.step < 1 || o.final_size < o.initial_size || o.final_size > available)
    throw std::invalid_argument ("zoomOut: basis sizes " + std::to_string (o.initial_size) + " to " +
                                 std::to_string (o.final_size) + " (step " + std::to_string (o.step) +
                                 ") do not fit the " + std::to_string (available) + " eigenpairs the shapes have");

  const DescriptorGuide guide{source_descriptors, target_descriptors, o.descriptor_weight};
  if (guide.active () && (source_descriptors->rows () != ns || target_descriptors->rows () != nt ||
                          source_descriptors->cols () != target_descriptors->cols ()))
    throw std::invalid_argument ("zoomOut: the descriptors do not fit the shapes");

  const ScopedSearchThreads threads;
  std::mt19937_64 rng (o.seed);
  const std::vector<int> source_rows = sampleRows (ns, o.samples, rng);
  const std::vector<int> target_rows = sampleRows (nt, o.samples, rng);
  for (int x : source_rows)
  {
    const int t = source_to_target[static_cast<std::size_t> (x)];
    if (t < 0 || t >= nt)
      throw std::invalid_argument ("zoomOut: the map names target vertex " + std::to_string (t) + " of " +
                                   std::to_string (nt) + " (at source vertex " + std::to_string (x) + ")");
  }

  // The map of the sampled source vertices only, as it grows with the basis.
  std::vector<int> sampled_map (source_to_target.size ());
  for (int x : source_rows)
    sampled_map[static_cast<std::size_t> (x)] = source_to_target[static_cast<std::size_t> (x)];
  for (int k = o.initial_size; k < o.final_size; k += o.step)
  {
    Eigen::MatrixXd c = fitFunctionalMap (source, target, sampled_map, k, source_rows);
    if (o.orthogonal)
      c = nearestOrthogonal (c);
    const std::vector<int> next = pointMapFromFunctionalMap (source, target, c, source_rows, target_rows, guide);
    for (std::size_t i = 0; i < source_rows.size (); ++i)
      sampled_map[static_cast<std::size_t> (source_rows[i])] = next[i];
  }
  Eigen::MatrixXd c = fitFunctionalMap (source, target, sampled_map, o.final_size, source_rows);
  if (o.orthogonal)
    c = nearestOrthogonal (c);
  return finalPointMap (source, target, c, target_rows, guide, o, cells);
}

} // namespace sgsoft
} // namespace pcl

/**
 * \file spectral_refinement.h
 * \brief ZoomOut: refining a vertex map with the two shapes' Laplacian eigenbases.
 *
 * A correct map between two bodies is smooth: it carries the low-frequency eigenfunctions of
 * one shape onto combinations of the low-frequency eigenfunctions of the other. ZoomOut
 * (Melzi et al., SIGGRAPH Asia 2019) alternates two steps, growing the basis a few functions
 * at a time: fit the k x k functional map C that best explains the current vertex map, then
 * re-assign every source vertex to the target vertex nearest to it in the spectral embedding
 * (Phi_S C against Phi_T). Isolated wrong matches, which nearest-neighbour descriptor matching
 * leaves everywhere, cannot be explained by a smooth C and are replaced by their neighbours'
 * consensus; the map gains the regularity of the basis.
 */
#pragma once

#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <cstdint>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief The basis sizes and the sampling of ZoomOut. */
struct ZoomOutOptions
{
  /** The defaults (16 to 128 in steps of 32) were chosen on validation pairs for both shipped
   * models (docs/BENCHMARKS.md, "The refinement basis: 128 eigenfunctions"): more eigenfunctions than the
   * network's 64 sharpen right maps, and a few large steps beat many small ones at 128. */
  int initial_size = 16; ///< k at the first step: small enough to override local mistakes
  int final_size = 128;  ///< k at the last step (at most the eigenpairs both shapes have)
  int step = 32;         ///< basis functions added per iteration
  /** Vertices of each shape used while the basis grows (the last step maps every vertex); the
   * functional map is fitted area-weighted, so the sample need not be uniform. 0 = all vertices. */
  int samples = 1500;
  std::uint64_t seed = 1; ///< for the vertex samples: the result is deterministic
  /** Replace each fitted map by the nearest orthogonal matrix (U V^T of its SVD): the functional
   * map of an area-preserving map between unit-area shapes is orthogonal, and a fit from a map
   * with wrong matches is shrunk towards zero, which biases the nearest-neighbour step. */
  bool orthogonal = true;
  /** Weight of the descriptors beside the spectral embedding in each nearest-neighbour step
   * (0: plain ZoomOut; used only when descriptors are given). Both shapes' unit descriptors,
   * scaled by it, are appended to the embeddings, so where the two shapes are not isometric the
   * descriptors still hold the map. 8 was chosen on FAUST_r training pairs for both shipped
   * models (4 and 12 to 16 were worse), against rows of the embedding whose squared norm is
   * about the basis size. */
  double descriptor_weight = 8.0;
  /** The last step (every vertex) searches each source vertex's match only among the target
   * vertices of its \a final_probes nearest target samples' cells (each target vertex belongs to
   * the sample nearest to it in the same embedding), not among all target vertices. For 5k
   * shapes that is under half the exhaustive search's time (the search most of refinement
   * spends), plus the cells' own assignment, which further refinements onto the same target
   * reuse (ZoomOutCells). 8 was chosen on FAUST_r
   * training pairs: its maps differ from the exhaustive search's by at most 0.03 (x100) in a
   * pair's mean error, 4 by up to 0.01 for the default model. 0 = exhaustive. */
  int final_probes = 8;
};

/** \brief The target side of zoomOut()'s last step (ZoomOutOptions::final_probes): each target
 * vertex's nearest target sample in the final embedding, grouped by sample. Filled by the first
 * zoomOut() that is given it and reused by the next ones, which must refine onto the same target
 * with the same options and target descriptors (the matcher's candidates do). */
struct ZoomOutCells
{
  std::vector<int> start;   ///< cell c holds members[start[c] .. start[c + 1])
  std::vector<int> members; ///< target vertices, cell by cell
  int reference_rows = 0, reference_columns = 0; ///< the embedding they were made for
};

/** \brief The functional map (k x k) that best carries the source's first k eigenfunctions
 * through \a source_to_target: C = argmin sum_x m_x |Phi_S(x) C - Phi_T(map(x))|^2 over the
 * source vertices \a rows (all when empty), m the source's lumped mass. */
Eigen::MatrixXd
fitFunctionalMap (const Eigenpairs& source, const Eigenpairs& target, const std::vector<int>& source_to_target,
                  int k, const std::vector<int>& rows = {});

/** \brief The descriptors both shapes add to their embeddings, and their weight. */
struct DescriptorGuide
{
  const DescriptorMatrix* source = nullptr;
  const DescriptorMatrix* target = nullptr;
  double weight = 0.0;
  bool active () const { return source && target && weight > 0.0; }
};

/** \brief For each source vertex of \a query_rows (all when empty), the target vertex of
 * \a reference_rows (all when empty) nearest to Phi_S(x) C in the target's first k eigenfunctions
 * (with \a guide's weighted descriptors appended to both sides when it is active). */
std::vector<int>
pointMapFromFunctionalMap (const Eigenpairs& source, const Eigenpairs& target, const Eigen::MatrixXd& c,
                           const std::vector<int>& query_rows = {}, const std::vector<int>& reference_rows = {},
                           const DescriptorGuide& guide = DescriptorGuide ());

/** \brief The source vertices whose matches zoomOut() reads from the map it is given (its sample
 * of options.samples vertices, ascending; every vertex when samples is 0 or at least
 * \a source_vertices). A caller may search matches for these alone. */
std::vector<int>
zoomOutSourceSample (int source_vertices, const ZoomOutOptions& options = ZoomOutOptions ());

/** \brief Refines \a source_to_target (one target vertex per source vertex) by ZoomOut; with
 * options.descriptor_weight > 0, \a source_descriptors and \a target_descriptors guide it. Only
 * the entries of zoomOutSourceSample() are read (the others may be -1); every vertex is mapped.
 * \a cells, when given, keeps the last step's target cells for the next refinement onto the
 * same target (ZoomOutCells).
 * \throws std::invalid_argument when the map does not fit the bases, the options do not fit
 *         the eigenpairs the bases hold, or descriptors are asked for and do not fit */
std::vector<int>
zoomOut (const Eigenpairs& source, const Eigenpairs& target, const std::vector<int>& source_to_target,
         const ZoomOutOptions& options = ZoomOutOptions (), const DescriptorMatrix* source_descriptors = nullptr,
         const DescriptorMatrix* target_descriptors = nullptr, ZoomOutCells* cells = nullptr);

} // namespace sgsoft
} // namespace pcl

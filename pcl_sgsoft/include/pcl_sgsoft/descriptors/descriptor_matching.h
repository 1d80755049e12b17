/**
 * \file descriptor_matching.h
 * \brief Exact nearest neighbours between two descriptor sets by blocked matrix products.
 */
#pragma once

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Per-vertex descriptors, one row per vertex. */
using DescriptorMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/** \brief How two descriptors are compared. */
enum class DescriptorMetric
{
  Euclidean, ///< smallest L2 distance (histogram descriptors such as FPFH and SHOT)
  Cosine     ///< largest cosine similarity (unit descriptors such as SGSoft's)
};

/** \brief For each query row, the best reference row and its score. */
struct NearestNeighbours
{
  std::vector<int> index;   ///< best reference row for each query row
  std::vector<float> score; ///< squared L2 distance (Euclidean) or cosine similarity (Cosine)
  std::vector<float> second_score; ///< the same for the runner-up (only when asked for), for ratio tests
};

/** \brief Exact (not approximate) nearest neighbours of every \a query row among the \a reference rows.
 *
 * Works on blocks of \a block_rows query rows, one per core at a time, so memory stays at
 * cores x block_rows x reference rows floats whatever the sizes; each block is one
 * matrix product, which is what makes exhaustive search fast.
 */
NearestNeighbours
exactNearestNeighbours (const DescriptorMatrix& query, const DescriptorMatrix& reference,
                        DescriptorMetric metric, int block_rows = 256, bool with_second_best = false);

} // namespace sgsoft
} // namespace pcl

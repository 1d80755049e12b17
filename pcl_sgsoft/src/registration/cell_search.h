// Nearest neighbours through a sample's cells: the last ZoomOut step's search at under half the
// exhaustive cost once the cells are made.
#pragma once

#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/registration/spectral_refinement.h>

#include <vector>

namespace pcl {
namespace sgsoft {

/** For each \a query row, the reference row nearest in squared L2 among the members of the
 * \a probes cells whose sample rows are nearest to it. Each reference row belongs to the cell of
 * the \a sample row (an index into \a reference) nearest to it. Exact whenever a row's true
 * nearest neighbour lies in one of its probed cells; on a smooth embedding (a Laplacian basis,
 * descriptors that vary smoothly) that is nearly always. \a cells are computed when empty and
 * reused otherwise (they depend on the reference and the sample alone). */
std::vector<int>
nearestThroughCells (const DescriptorMatrix& query, const DescriptorMatrix& reference, const std::vector<int>& sample,
                     int probes, ZoomOutCells& cells);

} // namespace sgsoft
} // namespace pcl

/**
 * \file distance_cache.h
 * \brief All-pairs heat-method distances of benchmark targets, computed once and kept on disk.
 */
#pragma once

#include <pcl_sgsoft/geodesics/geodesic_solver.h>
#include <pcl_sgsoft/mesh/surface.h>

#include <functional>
#include <memory>
#include <string>

namespace pcl {
namespace sgsoft {

/** \brief Disk cache of all-pairs geodesic distance matrices, keyed by the mesh file's content.
 *
 * A 5k-vertex mesh takes a few seconds to solve from every vertex; the
 * matrix is stored quantised to 16 bits of its maximum (relative error below
 * 1e-5 of the diameter), about 50 MB. An empty directory disables the disk.
 */
class GeodesicDistanceCache
{
public:
  /** \brief Reports progress of a computation: done of total sources. */
  using Progress = std::function<void (int done, int total)>;

  explicit GeodesicDistanceCache (std::string directory);

  /** \brief All-pairs distances on \a surface, read from the cache when the file at
   * \a mesh_path has been seen before, computed (and stored) otherwise. */
  std::shared_ptr<const DistanceMatrix>
  allPairs (const std::string& mesh_path, const Surface& surface, const Progress& progress = {}) const;

  const std::string&
  directory () const
  {
    return directory_;
  }

private:
  std::string directory_;
};

/** \brief FNV-1a hash of a file's bytes (a content key for caches). */
std::uint64_t
hashFile (const std::string& path);

} // namespace sgsoft
} // namespace pcl

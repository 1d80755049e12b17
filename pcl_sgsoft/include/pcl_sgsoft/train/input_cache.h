/**
 * \file input_cache.h
 * \brief Per-shape network inputs cached on disk, keyed by the mesh file's bytes and the options.
 */
#pragma once

#include <pcl_sgsoft/model/shape_inputs.h>

#include <string>

namespace pcl {
namespace sgsoft {

/** \brief The inputs of \a surface (read from \a mesh_path), from \a cache_dir/inputs when the
 * file and the options are unchanged; computed and stored otherwise (no cache when empty).
 * Without the Laplacian eigenpairs (ShapeInputs::eigenpairs), which only map refinement uses:
 * the same inputs whether read or computed, and 2.5 MB less per 5k shape in a training set. */
ShapeInputs
cachedShapeInputs (const std::string& mesh_path, const Surface& surface, const ShapeInputOptions& options,
                   const std::string& cache_dir);

} // namespace sgsoft
} // namespace pcl

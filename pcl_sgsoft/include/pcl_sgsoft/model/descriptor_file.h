/**
 * \file descriptor_file.h
 * \brief A shape's descriptors (and, for refinement, its Laplacian basis) as a file, so that a
 * shape is described once and matched many times, without the network.
 *
 * Format (`.sgdesc`, little-endian), version 1:
 *   - 8 bytes "SGDESC01"; a uint64 header length H; H bytes of JSON: format, version, model
 *     (SGSoftModel::identity()), model_file, shape, shape_hash, vertices N, file_vertices,
 *     dim D, basis K;
 *   - N x D float32 descriptors, row by row;
 *   - N int32: the shape file's vertex of each row (Surface::original_index);
 *   - K float64 eigenvalues, N x K float64 eigenvectors (column by column), N float64 masses;
 *   - a uint64 FNV-1a checksum of every byte before it.
 * A reader refuses a file whose size does not follow from its header or whose checksum is wrong
 * (truncated or corrupt), naming the file.
 */
#pragma once

#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/descriptors/laplacian.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief A described shape, as stored in a descriptor file. */
struct DescriptorFile
{
  std::string model;       ///< SGSoftModel::identity() of the model that described it
  std::string model_file;  ///< the model's file name (for messages)
  std::string shape;       ///< the shape file described
  std::uint64_t shape_hash = 0; ///< FNV-1a of the shape file's bytes (staleness checks)
  int file_vertices = 0;   ///< vertices in the shape file (before any repair removed some)
  DescriptorMatrix descriptors; ///< one unit row per described vertex
  std::vector<int> original_index; ///< the shape file's vertex of each row
  Eigenpairs basis;        ///< Laplacian eigenpairs (empty: the file cannot be refined against)
};

/** \brief File extension of descriptor files. */
constexpr const char* kDescriptorFileExtension = ".sgdesc";

/** \brief True when \a path names a descriptor file (by its extension). */
bool
isDescriptorFile (const std::string& path);

/** \brief Writes \a d to \a path, atomically. */
void
saveDescriptorFile (const std::string& path, const DescriptorFile& d);

/** \brief Reads a descriptor file. \throws std::runtime_error naming \a path when it is not a
 * descriptor file, of another version, truncated, or its checksum does not match. */
DescriptorFile
loadDescriptorFile (const std::string& path);

/** \brief Writes \a descriptors (64 columns) to \a path as a binary PCD file of
 * pcl::SGSoftSignature64 points, atomically: what pcl::io::savePCDFileBinary writes for that point
 * type, without linking PCL's io library (which loads VTK). \throws std::runtime_error naming
 * \a path when the descriptors are not 64-dimensional or the file cannot be written. */
void
saveSignaturePcd (const std::string& path, const DescriptorMatrix& descriptors);

/** \brief FNV-1a of a file's bytes (the shape_hash of descriptor files). */
std::uint64_t
fileHash (const std::string& path);

} // namespace sgsoft
} // namespace pcl

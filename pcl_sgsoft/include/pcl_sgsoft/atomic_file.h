/**
 * \file atomic_file.h
 * \brief Files that are either written whole or not at all.
 *
 * Every file pcl_sgsoft writes (maps, scores, reports, descriptors, models, checkpoints,
 * caches, meshes) goes through these helpers: the content is written to a temporary file in
 * the destination's folder and renamed onto the destination only once it is complete. A run
 * killed part-way leaves the previous file (or none) in place, never a truncated one. The
 * rename is atomic against a killed process; no fsync is done, so a power cut may still lose
 * the most recent write.
 */
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace pcl {
namespace sgsoft {

/** \brief Writes \a path through \a write on a stream, atomically.
 * Throws std::runtime_error naming \a path when the folder cannot be written, the stream fails
 * or \a write throws; the destination is then untouched and the temporary file removed. */
void
writeFileAtomically (const std::string& path, const std::function<void (std::ostream&)>& write,
                     bool binary = false);

/** \brief Like writeFileAtomically, for writers that want a file name (LibTorch archives, VTK):
 * \a write is given the temporary file's name and must leave the complete content there. */
void
replaceFileAtomically (const std::string& path, const std::function<void (const std::string& temporary)>& write);

/** \brief The temporary name replaceFileAtomically uses for \a path in this process and thread
 * (`path.part-<pid>-<n>`; exposed for tests). */
std::string
temporaryPathFor (const std::string& path);

} // namespace sgsoft
} // namespace pcl

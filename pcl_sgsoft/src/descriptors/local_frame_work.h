// localFrameDescriptors() as work that threads may share (the library's own use: the input stages).
#pragma once

#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>

#include <memory>

namespace pcl {
namespace sgsoft {

/** The vertices' local-frame moments, set up once (points, kd-tree, normals, areas) and then
 * computed by every thread that calls work(): each takes the next block of vertices until none
 * is left, so a thread that finishes other work early can join in. Every vertex's row is computed
 * alone, so the result does not depend on how the blocks were shared. */
class LocalFrameWork
{
public:
  LocalFrameWork (const Surface& surface, const LocalFrameOptions& options);
  ~LocalFrameWork ();
  LocalFrameWork (const LocalFrameWork&) = delete;
  LocalFrameWork& operator= (const LocalFrameWork&) = delete;

  /** Computes blocks until none is left; safe from several threads at once. */
  void
  work ();

  /** The descriptors, once every call of work() has returned (one of them after the last block). */
  DescriptorMatrix
  take ();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sgsoft
} // namespace pcl

// Thread settings for LibTorch on small CPUs.
#pragma once

namespace pcl {
namespace sgsoft {

/** Sets torch's intra-op threads to \a threads and OpenBLAS (if it is the BLAS) to one thread.
 * Torch's OpenMP workers spin while OpenBLAS runs its own threads, so on 2 cores the two
 * pools fight: measured 0.45 s per training step with both, 0.14 s with BLAS single-threaded. */
void
configureThreads (int threads);

} // namespace sgsoft
} // namespace pcl

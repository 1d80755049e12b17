#include "threading.h"

#include <torch/torch.h>

#include "../blas_threads.h"

namespace pcl {
namespace sgsoft {

void
configureThreads (int threads)
{
  torch::set_num_threads (threads);
  static ScopedBlasThreads one_blas_thread (1); // for the rest of the process, outside the searches
  (void) one_blas_thread;
}

} // namespace sgsoft
} // namespace pcl

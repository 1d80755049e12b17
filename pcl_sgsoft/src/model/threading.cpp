#include "threading.h"

#include <torch/torch.h>

#include <dlfcn.h>

namespace pcl {
namespace sgsoft {

void
configureThreads (int threads)
{
  torch::set_num_threads (threads);
  // Looked up at run time: the BLAS behind LibTorch is chosen by Debian's alternatives.
  using SetThreads = void (*) (int);
  if (auto set = reinterpret_cast<SetThreads> (dlsym (RTLD_DEFAULT, "openblas_set_num_threads")))
    set (1);
}

} // namespace sgsoft
} // namespace pcl

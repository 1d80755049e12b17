#include "blas_threads.h"

#include <Eigen/Core>

#include <dlfcn.h>
#include <sched.h>

#include <algorithm>
#include <thread>

namespace pcl {
namespace sgsoft {
namespace {

// Looked up at run time: which BLAS is loaded is Debian's alternatives' choice.
using SetThreads = void (*) (int);
using GetThreads = int (*) ();

SetThreads
setter ()
{
  static const auto f = reinterpret_cast<SetThreads> (dlsym (RTLD_DEFAULT, "openblas_set_num_threads"));
  return f;
}

GetThreads
getter ()
{
  static const auto f = reinterpret_cast<GetThreads> (dlsym (RTLD_DEFAULT, "openblas_get_num_threads"));
  return f;
}

} // namespace

ScopedBlasThreads::ScopedBlasThreads (int threads)
{
  if (setter () && getter ())
  {
    previous_ = getter () ();
    if (previous_ != threads)
      setter () (threads);
  }
}

ScopedBlasThreads::~ScopedBlasThreads ()
{
  if (previous_ > 0 && setter ())
    setter () (previous_);
}

ScopedSearchThreads::ScopedSearchThreads () : blas_ (availableCores ()), eigen_threads_ (Eigen::nbThreads ())
{
  Eigen::setNbThreads (1);
}

ScopedSearchThreads::~ScopedSearchThreads ()
{
  Eigen::setNbThreads (eigen_threads_);
}

int
availableCores ()
{
  cpu_set_t set;
  if (sched_getaffinity (0, sizeof set, &set) == 0)
    return std::max (1, CPU_COUNT (&set));
  return std::max (1u, std::thread::hardware_concurrency ());
}

} // namespace sgsoft
} // namespace pcl

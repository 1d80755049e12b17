#include "blas_threads.h"

#include <pcl_sgsoft/threads.h>

#include <Eigen/Core>

#include <dlfcn.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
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

ScopedSearchThreads::ScopedSearchThreads () : eigen_threads_ (Eigen::nbThreads ())
{
  Eigen::setNbThreads (1);
}

ScopedSearchThreads::~ScopedSearchThreads ()
{
  Eigen::setNbThreads (eigen_threads_);
}

namespace {
std::atomic<int> thread_cap{0};
} // namespace

int
availableCores ()
{
  int cores = static_cast<int> (std::max (1u, std::thread::hardware_concurrency ()));
  cpu_set_t set;
  if (sched_getaffinity (0, sizeof set, &set) == 0)
    cores = std::max (1, CPU_COUNT (&set));
  const int cap = thread_cap.load ();
  return cap > 0 ? std::min (cap, cores) : cores;
}

void
setThreadLimit (int threads)
{
  thread_cap.store (std::max (0, threads));
}

void
keepEigenOnOneThread ()
{
  static const bool once = [] {
    Eigen::setNbThreads (1);
    return true;
  }();
  (void) once;
}

int
threadLimit ()
{
  return availableCores ();
}

} // namespace sgsoft
} // namespace pcl

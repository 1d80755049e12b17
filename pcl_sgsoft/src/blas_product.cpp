#include "blas_product.h"

#include <Eigen/Core>

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>

namespace pcl {
namespace sgsoft {
namespace {

// cblas_sgemm's enumerations, as cblas.h defines them.
constexpr int kRowMajor = 101, kNoTrans = 111, kTrans = 112;
using Sgemm = void (*) (int, int, int, int, int, int, float, const float*, int, const float*, int, float, float*, int);
using SetThreads = void (*) (int);

Sgemm
loadSgemm ()
{
  // Read by OpenBLAS when it starts: no worker threads of its own (a value the user set stays).
  setenv ("OPENBLAS_NUM_THREADS", "1", 0);
  void* blas = dlopen ("libblas.so.3", RTLD_NOW | RTLD_LOCAL);
  if (!blas)
    return nullptr;
  // Already loaded by another library (LibTorch in training) it keeps its count: set it to one.
  if (const auto set_threads = reinterpret_cast<SetThreads> (dlsym (blas, "openblas_set_num_threads")))
    set_threads (1);
  return reinterpret_cast<Sgemm> (dlsym (blas, "cblas_sgemm"));
}

Sgemm
sgemm ()
{
  static std::once_flag once;
  static Sgemm f = nullptr;
  std::call_once (once, [] { f = loadSgemm (); });
  return f;
}

} // namespace

void
openBlas ()
{
  (void) sgemm ();
}

void
productWithTransposed (const float* a, int rows, const float* b, int cols, int depth, float* out)
{
  if (rows == 0 || cols == 0)
    return;
  if (const Sgemm f = sgemm ())
  {
    const int leading = depth > 0 ? depth : 1; // BLAS wants >= 1 even for 0 columns
    f (kRowMajor, kNoTrans, kTrans, rows, cols, depth, 1.0f, a, leading, b, leading, 0.0f, out, cols);
    return;
  }
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor> (out, rows, cols).noalias () =
      Eigen::Map<const RowMajor> (a, rows, depth) * Eigen::Map<const RowMajor> (b, cols, depth).transpose ();
}

} // namespace sgsoft
} // namespace pcl

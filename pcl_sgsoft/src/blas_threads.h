// How many threads OpenBLAS (when it is the BLAS behind Debian's alternatives) may use.
#pragma once

namespace pcl {
namespace sgsoft {

/** Sets OpenBLAS (when it is loaded into the process) to \a threads for this object's lifetime and
 * restores the previous count after; does nothing when the BLAS is not OpenBLAS. Torch's OpenMP
 * workers spin while OpenBLAS runs threads of its own, so training runs with one BLAS thread
 * (configureThreads()). The library's own products run on one BLAS thread each (blas_product.h). */
class ScopedBlasThreads
{
public:
  explicit ScopedBlasThreads (int threads);
  ~ScopedBlasThreads ();
  ScopedBlasThreads (const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator= (const ScopedBlasThreads&) = delete;

private:
  int previous_ = -1;
};

/** For nearest-neighbour searches and map refinement: Eigen's own products on one thread,
 * restored after. Eigen parallelises its small products with OpenMP, whose threads then spin
 * beside the searches' own (exactNearestNeighbours() shares its blocks out over the cores):
 * measured 0.25 s for one ZoomOut of a 5k pair with both, 0.12 s with Eigen on one thread. */
class ScopedSearchThreads
{
public:
  ScopedSearchThreads ();
  ~ScopedSearchThreads ();
  ScopedSearchThreads (const ScopedSearchThreads&) = delete;
  ScopedSearchThreads& operator= (const ScopedSearchThreads&) = delete;

private:
  int eigen_threads_;
};

/** The cores this process may run on. */
int
availableCores ();

/** Sets Eigen's own (OpenMP) products to one thread for the rest of the process, once. The
 * library's parallel work runs on threads of its own (two shapes side by side, the steps of one
 * shape, parallelChunks()); Eigen's OpenMP workers would spin beside them: measured on 2 cores,
 * over a quarter of describing a 5k shape was OpenMP waiting. Called when a model is made. */
void
keepEigenOnOneThread ();

} // namespace sgsoft
} // namespace pcl

// A plain parallel loop over an index range on threadLimit() threads (std::thread: the library
// does not otherwise depend on OpenMP for its own loops).
#pragma once

#include <pcl_sgsoft/threads.h>

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace pcl {
namespace sgsoft {

/** Calls body(begin, end) on contiguous chunks of [0, n), one chunk per thread; the first
 * exception a chunk throws is rethrown here after every thread has finished. */
template <typename Body> void
parallelChunks (long n, const Body& body, long min_chunk = 1024)
{
  const long threads = std::max (1L, std::min<long> (threadLimit (), (n + min_chunk - 1) / std::max (1L, min_chunk)));
  if (threads <= 1)
  {
    body (0L, n);
    return;
  }
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors (static_cast<std::size_t> (threads));
  const long chunk = (n + threads - 1) / threads;
  for (long t = 0; t < threads; ++t)
    pool.emplace_back ([&, t] {
      try
      {
        body (t * chunk, std::min (n, (t + 1) * chunk));
      }
      catch (...)
      {
        errors[static_cast<std::size_t> (t)] = std::current_exception ();
      }
    });
  for (auto& thread : pool)
    thread.join ();
  for (const auto& e : errors)
    if (e)
      std::rethrow_exception (e);
}

} // namespace sgsoft
} // namespace pcl

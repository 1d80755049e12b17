// Items of a list handled by a few worker threads, each taking the next item when it is free.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace sgsoft_apps {

/** Calls body(i) for every i in [0, count) on \a workers threads (the caller's among them), each
 * taking the next item when it is done with one, so that a slow item does not hold a fast one
 * back. After every worker has stopped, the error of the lowest item that failed is rethrown;
 * items after a failure are not started. */
template <typename Body> void
forEachItem (long count, int workers, const Body& body)
{
  workers = static_cast<int> (std::max (1L, std::min<long> (workers, count)));
  std::atomic<long> next{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> errors (static_cast<std::size_t> (std::max (0L, count)));
  const auto work = [&] {
    for (long i = next++; i < count && !failed; i = next++)
      try
      {
        body (i);
      }
      catch (...)
      {
        errors[static_cast<std::size_t> (i)] = std::current_exception ();
        failed = true;
      }
  };
  std::vector<std::thread> others;
  for (int w = 1; w < workers; ++w)
    others.emplace_back (work);
  work ();
  for (auto& t : others)
    t.join ();
  for (const auto& e : errors)
    if (e)
      std::rethrow_exception (e);
}

} // namespace sgsoft_apps

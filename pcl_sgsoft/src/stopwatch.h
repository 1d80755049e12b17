// Wall-clock seconds for the timing splits the library reports.
#pragma once

#include <chrono>

namespace pcl {
namespace sgsoft {

using Clock = std::chrono::steady_clock;

inline double
secondsSince (Clock::time_point start)
{
  return std::chrono::duration<double> (Clock::now () - start).count ();
}

} // namespace sgsoft
} // namespace pcl

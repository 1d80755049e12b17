// Helpers for the library's binary file readers: a size read from a file is checked against
// the bytes the file still holds before anything is allocated for it.
#pragma once

#include <cstdint>
#include <istream>

namespace pcl {
namespace sgsoft {

/** Bytes from the stream's read position to the end (0 when the stream has failed). */
inline std::uint64_t
remainingBytes (std::istream& in)
{
  const auto here = in.tellg ();
  if (here < 0)
    return 0;
  in.seekg (0, std::ios::end);
  const auto end = in.tellg ();
  in.seekg (here);
  return end > here ? static_cast<std::uint64_t> (end - here) : 0;
}

} // namespace sgsoft
} // namespace pcl

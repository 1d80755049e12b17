// Helpers for the library's binary file readers: a size read from a file is checked against
// the bytes the file still holds before anything is allocated for it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>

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

/** 64-bit FNV-1a of \a size bytes, continuing from \a h (checksums and fingerprints). */
inline std::uint64_t
fnv1a (const char* data, std::size_t size, std::uint64_t h = 1469598103934665603ull)
{
  for (std::size_t i = 0; i < size; ++i)
  {
    h ^= static_cast<unsigned char> (data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

inline std::uint64_t
fnv1a (const std::string& text, std::uint64_t h = 1469598103934665603ull)
{
  return fnv1a (text.data (), text.size (), h);
}

} // namespace sgsoft
} // namespace pcl

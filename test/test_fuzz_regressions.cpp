// Every input a fuzzer has crashed or hung on (test/data/fuzz/TARGET/) is replayed through the
// same reader in the ordinary build: each must now end in a clean error or a clean load.
#include "../fuzz/fuzz_readers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;

TEST (FuzzRegressions, EverySavedInputIsReadWithoutCrashing)
{
  int replayed = 0;
  for (const auto& target : sgsoft_fuzz::fuzzTargets ())
  {
    const fs::path dir = fs::path (SGSOFT_FUZZ_REGRESSIONS) / target.name;
    if (!fs::is_directory (dir))
      continue;
    for (const auto& entry : fs::directory_iterator (dir))
    {
      std::ifstream in (entry.path (), std::ios::binary);
      const std::string bytes ((std::istreambuf_iterator<char> (in)), std::istreambuf_iterator<char> ());
      SCOPED_TRACE (entry.path ().string ());
      target.run (reinterpret_cast<const std::uint8_t*> (bytes.data ()), bytes.size ());
      ++replayed;
    }
  }
  RecordProperty ("replayed", replayed);
  EXPECT_GT (replayed, 0) << "no saved inputs under " << SGSOFT_FUZZ_REGRESSIONS;
}

TEST (FuzzRegressions, EveryTargetHasAFolder)
{
  for (const auto& target : sgsoft_fuzz::fuzzTargets ())
    EXPECT_TRUE (fs::is_directory (fs::path (SGSOFT_FUZZ_REGRESSIONS) / target.name)) << target.name;
}

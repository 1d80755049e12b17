// The readers the fuzzers drive, one entry per target. They are plain functions so that the
// regression test (test/test_fuzz_regressions.cpp) replays every saved crash input through the
// same code in the ordinary build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sgsoft_fuzz {

/** One fuzz target: its name (fuzz_NAME, test/data/fuzz/NAME/) and the reader it drives. */
struct FuzzTarget
{
  std::string name;
  /** Reads \a size bytes at \a data as the target's file type. Errors the reader reports
   * (std::exception) are the expected outcome for bad input; anything else (a crash, an
   * uncaught exception of another type, a sanitizer report, a hang) is a bug. */
  void (*run) (const std::uint8_t* data, std::size_t size);
};

/** Every target: off, obj, ply, pcd, integer_files, model, json_config, binary_caches,
 * descriptor_file. */
const std::vector<FuzzTarget>&
fuzzTargets ();

/** The target named \a name (std::invalid_argument when there is none). */
const FuzzTarget&
fuzzTarget (const std::string& name);

} // namespace sgsoft_fuzz

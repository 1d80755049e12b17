// libFuzzer entry point; SGSOFT_FUZZ_TARGET names the reader (see fuzz_readers.h).
#include "fuzz_readers.h"

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  static const auto& target = sgsoft_fuzz::fuzzTarget (SGSOFT_FUZZ_TARGET);
  target.run (data, size);
  return 0;
}

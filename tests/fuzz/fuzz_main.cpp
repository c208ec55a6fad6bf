// One libFuzzer binary per target: LIMBMPC_FUZZ_TARGET names its entry
// function (fuzz_targets.hpp). A broken promise aborts, so that libFuzzer
// keeps the input as a crash; other exceptions escape and abort too.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    limbmpc::fuzz::LIMBMPC_FUZZ_TARGET(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const limbmpc::fuzz::Violation& v) {
    std::fprintf(stderr, "limbmpc fuzz violation: %s\n", v.what());
    std::abort();
  }
  return 0;
}

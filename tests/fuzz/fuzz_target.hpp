#pragma once
/// What every fuzz target shares: the libFuzzer entry point, and a failure that the fuzzer (or
/// the corpus replay in the ordinary test suite) reports as a crash.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace mrtt::fuzz {

/// A broken invariant: print it and abort, so the input is kept as a crash.
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

inline void require(bool holds, const char* what) {
  if (!holds) broken(what);
}

}  // namespace mrtt::fuzz

#pragma once
/// The instruction set of the quality kernels, chosen at run time: every x86-64 runs the portable
/// kernels, and those with AVX2 or AVX-512 run kernels two or four times as wide. All do the same
/// arithmetic in the same order, so tables, assignments and simulations are bitwise identical
/// whichever runs.

#include <string_view>

namespace mrtt {

enum class VectorIsa {
  portable,  ///< 2 doubles per vector, the build's baseline (SSE2 on x86-64)
  avx2,      ///< 4 doubles per vector; x86-64 processors with AVX2 only
  avx512,    ///< 8 doubles per vector; x86-64 processors with AVX-512F only
};

std::string_view to_string(VectorIsa isa);

/// Whether this processor (and build) can run `isa`.
bool supported(VectorIsa isa);

/// The instruction set the kernels use now: the widest supported one unless set otherwise.
VectorIsa vector_isa();

/// Makes the kernels use `isa` from now on, process-wide (for benchmarks and tests that compare
/// the two). Throws Unsupported if this processor cannot run it.
void set_vector_isa(VectorIsa isa);

}  // namespace mrtt

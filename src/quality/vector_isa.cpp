#include "mrtt/quality/vector_isa.hpp"

#include <atomic>
#include <string>

#include "mrtt/error.hpp"

namespace mrtt {

namespace {

VectorIsa widest_supported() { return supported(VectorIsa::avx2) ? VectorIsa::avx2 : VectorIsa::portable; }

std::atomic<VectorIsa>& current() {
  static std::atomic<VectorIsa> isa{widest_supported()};
  return isa;
}

}  // namespace

std::string_view to_string(VectorIsa isa) { return isa == VectorIsa::avx2 ? "avx2" : "portable"; }

bool supported(VectorIsa isa) {
  if (isa == VectorIsa::portable) return true;
#if defined(__x86_64__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

VectorIsa vector_isa() { return current().load(std::memory_order_relaxed); }

void set_vector_isa(VectorIsa isa) {
  if (!supported(isa))
    throw InvalidInput("vector_isa", std::string("this processor cannot run ").append(to_string(isa)));
  current().store(isa, std::memory_order_relaxed);
}

}  // namespace mrtt

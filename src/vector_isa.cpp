#include "mrtt/vector_isa.hpp"

#include <atomic>
#include <string>

#include "enum_names.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

namespace {

VectorIsa widest_supported() {
  for (VectorIsa isa : {VectorIsa::avx512, VectorIsa::avx2})
    if (supported(isa)) return isa;
  return VectorIsa::portable;
}

std::atomic<VectorIsa>& current() {
  static std::atomic<VectorIsa> isa{widest_supported()};
  return isa;
}

}  // namespace

std::string_view to_string(VectorIsa isa) {
  constexpr detail::EnumNames<VectorIsa, 3> names{
      {{VectorIsa::portable, "portable"}, {VectorIsa::avx2, "avx2"}, {VectorIsa::avx512, "avx512"}}};
  return detail::name_of(names, isa);
}

bool supported(VectorIsa isa) {
  switch (isa) {
    case VectorIsa::portable: return true;
#if defined(__x86_64__)
    case VectorIsa::avx2: return __builtin_cpu_supports("avx2");
    case VectorIsa::avx512: return __builtin_cpu_supports("avx512f");
#endif
    default: return false;
  }
}

VectorIsa vector_isa() { return current().load(std::memory_order_relaxed); }

void set_vector_isa(VectorIsa isa) {
  if (!supported(isa))
    throw Unsupported(std::string("vector_isa: this processor cannot run ").append(to_string(isa)));
  current().store(isa, std::memory_order_relaxed);
}

}  // namespace mrtt

#pragma once
/// Fresh arrays of many MiB backed by transparent huge pages: a first call then faults in a few
/// 2 MiB pages instead of thousands of 4 KiB ones (each fault costs ~12 µs on a virtual machine
/// like the one docs/performance.md measures on). A hint only: contents and results never change.

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mrtt::detail {

/// Asks for huge pages over the whole 2 MiB pages inside [data, data + bytes).
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}

/// `v` with `size` elements whose values the caller overwrites: a buffer too small is replaced
/// by one advised huge pages before it is touched (the old values are not kept).
template <class T>
void resize_for_overwrite(std::vector<T>& v, std::size_t size) {
  if (size > v.capacity()) {
    std::vector<T>().swap(v);
    v.reserve(size);
    advise_huge_pages(v.data(), size * sizeof(T));
  }
  v.resize(size);
}

}  // namespace mrtt::detail

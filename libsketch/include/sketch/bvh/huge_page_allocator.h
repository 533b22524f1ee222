// An allocator for the large arrays a ray query walks at random (BVH nodes, leaf triangles):
// blocks of 2 MiB or more are aligned to 2 MiB and offered to the kernel for transparent huge
// pages (madvise MADV_HUGEPAGE on Linux), so a query's scattered loads do not each miss the TLB.
// Smaller blocks, and systems without the advice, get ordinary 64-byte aligned memory.
#pragma once

#include <cstddef>
#include <new>

namespace sketch {

namespace detail {
/// At least `bytes`, aligned to 64 bytes; huge-page backed where possible (see above).
void* allocate_query_memory(std::size_t bytes);
void free_query_memory(void* p, std::size_t bytes) noexcept;
}  // namespace detail

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(detail::allocate_query_memory(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { detail::free_query_memory(p, n * sizeof(T)); }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

}  // namespace sketch

// SPDX-License-Identifier: BSD-3-Clause
// An allocator for the large arrays a ray query walks at random (BVH nodes, leaf triangles):
// blocks of 2 MiB or more are aligned to 2 MiB and offered to the kernel for transparent huge
// pages (madvise MADV_HUGEPAGE on Linux), so a query's scattered loads do not each miss the TLB.
// Smaller blocks, and systems without the advice, get ordinary 64-byte aligned memory.
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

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

/// HugePageAllocator whose value-initialising construct() leaves the element unwritten: a
/// vector(n) is allocated, not filled, so that its fresh pages are first touched (and faulted in)
/// by the loop that writes them, which can poll a CancelToken. For trivially copyable and
/// destructible aggregates only (PrimRef, float: implicit-lifetime types, whose member
/// initialisers would otherwise write every element); the caller writes each element before it
/// reads it.
template <typename T>
struct UninitializedHugePageAllocator : HugePageAllocator<T> {
  using HugePageAllocator<T>::HugePageAllocator;
  template <typename U>
  struct rebind {
    using other = UninitializedHugePageAllocator<U>;
  };
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    if constexpr (!std::is_trivially_copyable_v<U> || !std::is_trivially_destructible_v<U> ||
                  !(std::is_aggregate_v<U> || std::is_arithmetic_v<U>))
      ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace sketch

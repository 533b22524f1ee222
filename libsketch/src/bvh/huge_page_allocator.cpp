// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/bvh/huge_page_allocator.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sketch::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kLine = 64;

std::size_t round_up(std::size_t bytes, std::size_t to) {
  return (bytes + to - 1) / to * to;
}

}  // namespace

void* allocate_query_memory(std::size_t bytes) {
  const bool huge = bytes >= kHugePage;
  const std::size_t align = huge ? kHugePage : kLine;
  // aligned_alloc wants a size that is a multiple of the alignment.
  const std::size_t size = round_up(bytes == 0 ? 1 : bytes, align);
  void* p = std::aligned_alloc(align, size);
  if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Advice only: a kernel without transparent huge pages ignores it or fails harmlessly.
  if (huge) (void)madvise(p, size, MADV_HUGEPAGE);
#endif
  return p;
}

void free_query_memory(void* p, std::size_t /*bytes*/) noexcept {
  std::free(p);  // NOLINT(cppcoreguidelines-no-malloc): pairs with aligned_alloc
}

}  // namespace sketch::detail

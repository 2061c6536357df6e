// SPDX-License-Identifier: BSD-3-Clause
#include "core/huge_page_allocator.hpp"

#include <sys/mman.h>

namespace hxs {
namespace {
constexpr size_t kHugePage = size_t(2) << 20;
constexpr size_t kLargeBlock = size_t(4) << 20;
}  // namespace

void* allocate_large_block(size_t bytes) {
  if (bytes < kLargeBlock) return ::operator new(bytes);
  const size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  // Aligned operator new (not aligned_alloc) so that programs that count allocations see it.
  void* p = ::operator new(rounded, std::align_val_t(kHugePage));
  madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure just means small pages
  return p;
}

void free_large_block(void* pointer, size_t bytes) noexcept {
  if (!pointer) return;
  if (bytes < kLargeBlock) ::operator delete(pointer);
  else ::operator delete(pointer, std::align_val_t(kHugePage));
}

}  // namespace hxs

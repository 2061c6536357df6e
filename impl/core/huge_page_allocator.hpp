// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace hxs {

/// An allocator for large derived arrays (topology, structure). Blocks of 4 MiB and more are
/// 2 MiB-aligned and advised as transparent huge pages: on a machine where THP is "madvise",
/// first-touch page faults then cost ~1/512 as many kernel entries, which measurably dominated
/// building the topology of a 1M-hex mesh (bench_topology). Small blocks use operator new.
void* allocate_large_block(size_t bytes);
void free_large_block(void* pointer, size_t bytes) noexcept;

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  T* allocate(size_t n) {
    if (n > static_cast<size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(allocate_large_block(n * sizeof(T)));
  }
  void deallocate(T* p, size_t n) noexcept { free_large_block(p, n * sizeof(T)); }
  /// resize() leaves new elements default-initialised (ints uninitialised): the builders
  /// write every element anyway, and zeroing first would touch every page twice.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept { return false; }
};

/// A std::vector whose large buffers use huge pages; resize() does not zero new elements.
template <class T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace hxs

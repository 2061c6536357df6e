// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

namespace hxs {

/// Items 0..n-1 equal to an earlier item, ascending. `hash(i)` and `equal(i, j)` define the
/// equality. Open addressing over item indices: expected linear time, 8 bytes per slot.
template <class Hash, class Equal>
std::vector<int64_t> find_duplicates(int64_t n, Hash hash, Equal equal) {
  std::vector<int64_t> duplicates;
  if (n <= 0) return duplicates;
  uint64_t capacity = 16;
  while (capacity < static_cast<uint64_t>(2 * n)) capacity *= 2;
  const uint64_t mask = capacity - 1;
  std::vector<int64_t> slots(capacity, -1);
  for (int64_t i = 0; i < n; ++i) {
    uint64_t s = static_cast<uint64_t>(hash(i)) & mask;
    for (;;) {
      const int64_t j = slots[s];
      if (j < 0) {
        slots[s] = i;
        break;
      }
      if (equal(i, j)) {
        duplicates.push_back(i);
        break;
      }
      s = (s + 1) & mask;
    }
  }
  return duplicates;
}

/// A 64-bit mix (splitmix64's finaliser) for building hashes.
inline uint64_t mix_hash(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace hxs

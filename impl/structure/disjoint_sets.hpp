// SPDX-License-Identifier: BSD-3-Clause
// Union-find over 0..n-1 with path halving; the representative of a set is its smallest element,
// so classes can be numbered deterministically by their smallest member.
#pragma once
#include <cstdint>
#include <numeric>
#include <vector>

namespace hxs {

class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int32_t find(int32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(int32_t a, int32_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent_[b] = a;
    else if (b < a) parent_[a] = b;
  }
  /// Class ids 0, 1, ... in the order of each class's smallest element.
  std::vector<int32_t> classes(int32_t* count) {
    std::vector<int32_t> id(parent_.size(), -1);
    int32_t next = 0;
    for (size_t x = 0; x < parent_.size(); ++x) {
      const int32_t r = find(static_cast<int32_t>(x));
      if (id[r] < 0) id[r] = next++;
      id[x] = id[r];
    }
    *count = next;
    return id;
  }

 private:
  std::vector<int32_t> parent_;
};

}  // namespace hxs

// SPDX-License-Identifier: BSD-3-Clause
// Union-find over 0..n-1 with path halving; the representative of a set is its smallest element,
// so classes can be numbered deterministically by their smallest member. The one disjoint-set
// structure of impl/: Index is int32_t for the structure's compact ids (DisjointSets), int64_t
// for mesh-sized sets (DisjointSets64).
#pragma once
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace hxs {

template <class Index>
class BasicDisjointSets {
 public:
  explicit BasicDisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), Index(0)); }
  Index find(Index x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a < b) parent_[b] = a;
    else if (b < a) parent_[a] = b;
  }
  /// Class ids 0, 1, ... in the order of each class's smallest element.
  std::vector<Index> classes(Index* count) {
    std::vector<Index> id(parent_.size(), -1);
    Index next = 0;
    for (size_t x = 0; x < parent_.size(); ++x) {
      const Index r = find(static_cast<Index>(x));
      if (id[r] < 0) id[r] = next++;
      id[x] = id[r];
    }
    *count = next;
    return id;
  }

 private:
  std::vector<Index> parent_;
};

using DisjointSets = BasicDisjointSets<int32_t>;
using DisjointSets64 = BasicDisjointSets<int64_t>;

}  // namespace hxs

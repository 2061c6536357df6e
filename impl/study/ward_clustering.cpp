// SPDX-License-Identifier: BSD-3-Clause
#include "study/ward_clustering.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace hxs {

WardTree ward_clustering(const Eigen::MatrixXd& features) {
  const int64_t n = features.rows();
  if (n < 1) throw Error(ErrorCode::InvalidArgument, "Ward clustering of no objects");
  if (!features.allFinite()) throw Error(ErrorCode::InvalidArgument, "Ward clustering: a feature is not finite");
  WardTree tree;
  tree.num_leaves = n;
  // Active clusters by slot; slot i starts as leaf i. d holds Eq. 7.4 between active slots.
  Eigen::MatrixXd d(n, n);
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < n; ++j) d(i, j) = 0.5 * (features.row(i) - features.row(j)).squaredNorm();
  std::vector<int64_t> size(static_cast<size_t>(n), 1), id(static_cast<size_t>(n));
  std::vector<bool> active(static_cast<size_t>(n), true);
  std::vector<std::vector<int64_t>> leaves(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) id[static_cast<size_t>(i)] = i, leaves[static_cast<size_t>(i)] = {i};
  for (int64_t m = 0; m + 1 < n; ++m) {
    int64_t bi = -1, bj = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int64_t i = 0; i < n; ++i) {
      if (!active[static_cast<size_t>(i)]) continue;
      for (int64_t j = i + 1; j < n; ++j)
        if (active[static_cast<size_t>(j)] && d(i, j) < best) best = d(i, j), bi = i, bj = j;
    }
    const double ni = static_cast<double>(size[static_cast<size_t>(bi)]), nj = static_cast<double>(size[static_cast<size_t>(bj)]);
    for (int64_t k = 0; k < n; ++k) {
      if (!active[static_cast<size_t>(k)] || k == bi || k == bj) continue;
      const double nk = static_cast<double>(size[static_cast<size_t>(k)]), t = ni + nj + nk;
      const double v = ((ni + nk) * d(bi, k) + (nj + nk) * d(bj, k) - nk * best) / t;  // Eq. 7.3
      d(bi, k) = d(k, bi) = v;
    }
    int64_t a = id[static_cast<size_t>(bi)], b = id[static_cast<size_t>(bj)];
    if (a > b) std::swap(a, b);
    tree.merges.push_back({a, b, best, static_cast<int64_t>(ni + nj)});
    auto& li = leaves[static_cast<size_t>(bi)];
    const auto& lj = leaves[static_cast<size_t>(bj)];
    // Left to right: the side holding the smaller cluster id first.
    if (id[static_cast<size_t>(bi)] < id[static_cast<size_t>(bj)]) {
      li.insert(li.end(), lj.begin(), lj.end());
    } else {
      std::vector<int64_t> merged = lj;
      merged.insert(merged.end(), li.begin(), li.end());
      li = std::move(merged);
    }
    leaves[static_cast<size_t>(bj)].clear();
    active[static_cast<size_t>(bj)] = false;
    size[static_cast<size_t>(bi)] += size[static_cast<size_t>(bj)];
    id[static_cast<size_t>(bi)] = n + m;
  }
  for (int64_t i = 0; i < n; ++i)
    if (active[static_cast<size_t>(i)]) tree.leaf_order = leaves[static_cast<size_t>(i)];
  return tree;
}

std::vector<int> cut_ward_tree(const WardTree& tree, int k) {
  const int64_t n = tree.num_leaves;
  if (k < 1 || k > n)
    throw Error(ErrorCode::InvalidArgument, "cut into " + std::to_string(k) + " groups of " + std::to_string(n) + " objects");
  // Union the first n − k merges; each leaf's root then names its group.
  std::vector<int64_t> parent(static_cast<size_t>(2 * n - 1));
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int64_t>(i);
  auto root = [&](int64_t x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)];
    return x;
  };
  for (int64_t m = 0; m < n - k; ++m) {
    const WardMerge& g = tree.merges[static_cast<size_t>(m)];
    parent[static_cast<size_t>(g.a)] = n + m;
    parent[static_cast<size_t>(g.b)] = n + m;
  }
  std::vector<int> group(static_cast<size_t>(n), -1);
  std::vector<int64_t> root_group(static_cast<size_t>(2 * n - 1), -1);
  int next = 0;
  for (int64_t leaf = 0; leaf < n; ++leaf) {
    const int64_t r = root(leaf);
    if (root_group[static_cast<size_t>(r)] < 0) root_group[static_cast<size_t>(r)] = next++;
    group[static_cast<size_t>(leaf)] = static_cast<int>(root_group[static_cast<size_t>(r)]);
  }
  return group;
}

}  // namespace hxs

// SPDX-License-Identifier: BSD-3-Clause
// Ward's minimum-variance agglomerative clustering (dissertation §7.1.2; F. Murtagh and P.
// Legendre, J. Classif. 31, 2014) of feature vectors — for the study the rows of |C|. The
// dissimilarity of two clusters is Eq. 7.4, d(i,j) = |i||j|/(|i|+|j|) ‖c_i − c_j‖² (c the
// centroids); after merging i and j it is updated by the Lance–Williams formula Eq. 7.3 with
// Ward's coefficients α_i = (|i|+|k|)/(|i|+|j|+|k|), α_j = (|j|+|k|)/(…), β = −|k|/(…), γ = 0
// (the dissertation's printed α's and β lose the |k| terms and the sign; these are the ones
// that reproduce Eq. 7.4, which the tests check).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hxs {

struct WardMerge {
  int64_t a = 0, b = 0;  ///< clusters merged: < n a leaf (row), n + m the result of merge m
  double height = 0;     ///< d(a, b) of Eq. 7.4 when merged (non-decreasing for Ward)
  int64_t size = 0;      ///< leaves in the merged cluster
};

struct WardTree {
  int64_t num_leaves = 0;
  std::vector<WardMerge> merges;   ///< n − 1 merges in order
  std::vector<int64_t> leaf_order;  ///< leaves left to right in the dendrogram
};

/// Rows of `features` are the objects. Ties merge the pair with the smallest (a, b) first, so
/// the tree is deterministic. O(n³), meant for tens of metrics. Throws Error(InvalidArgument)
/// for no rows or a value that is not finite.
WardTree ward_clustering(const Eigen::MatrixXd& features);

/// Cuts the tree into k groups (1 ≤ k ≤ n) by undoing its last k − 1 merges: group id per
/// leaf, groups numbered 0.. in order of their smallest leaf. Throws Error(InvalidArgument).
std::vector<int> cut_ward_tree(const WardTree& tree, int k);

}  // namespace hxs

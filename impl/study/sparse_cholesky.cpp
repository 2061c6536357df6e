// SPDX-License-Identifier: BSD-3-Clause
#include "study/sparse_cholesky.hpp"

#include <Eigen/Cholesky>
#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace hxs {
namespace {

using Matrix = Eigen::SparseMatrix<double>;

void check_square(const Matrix& matrix) {
  if (matrix.rows() != matrix.cols())
    throw Error(ErrorCode::InvalidArgument, "Cholesky factor of a " + std::to_string(matrix.rows()) + " x " +
                                                std::to_string(matrix.cols()) + " matrix");
}

// The lower triangle of P A Pᵀ (compressed columns) from A's lower triangle.
Matrix permuted_lower(const Matrix& matrix, const SparseCholesky::Ordering& p) {
  Matrix c(matrix.rows(), matrix.rows());
  c.selfadjointView<Eigen::Lower>() = matrix.selfadjointView<Eigen::Lower>().twistedBy(p);
  c.makeCompressed();
  return c;
}

// The elimination tree of the symmetric matrix whose upper triangle (compressed columns, rows
// <= column) is `upper` (Liu's algorithm with path compression, as CSparse's cs_etree).
std::vector<int> elimination_tree(const Matrix& upper) {
  const int n = static_cast<int>(upper.cols());
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int k = 0; k < n; ++k)
    for (Matrix::InnerIterator it(upper, k); it; ++it)
      for (int i = static_cast<int>(it.row()); i != -1 && i < k;) {
        const int next = ancestor[i];
        ancestor[i] = k;
        if (next == -1) parent[i] = k;
        i = next;
      }
  return parent;
}

// A postorder of the forest `parent` (children in increasing order): post[k] is the k-th node.
std::vector<int> postorder(const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> head(n, -1), next(n, -1), post, stack;
  for (int j = n - 1; j >= 0; --j)
    if (parent[j] != -1) next[j] = head[parent[j]], head[parent[j]] = j;
  post.reserve(n);
  for (int root = 0; root < n; ++root) {
    if (parent[root] != -1) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const int j = stack.back();
      if (head[j] == -1) {
        stack.pop_back();
        post.push_back(j);
      } else {
        stack.push_back(head[j]);
        head[j] = next[head[j]];
      }
    }
  }
  return post;
}

}  // namespace

// A supernodal multifrontal Cholesky factorisation. The symbolic analysis (once per pattern):
// the given fill-reducing ordering composed with a postorder of its elimination tree (the
// same fill; the columns of every subtree become contiguous), the column counts of L, and
// the fundamental supernodes — runs of columns j, j+1, … where j+1 is j's parent and L's
// column j+1 has the structure of column j less j — with their row sets. The numeric
// factorisation visits the supernodes children first: each assembles its frontal matrix
// from A and its children's update matrices (extend-add; they wait on a stack, in memory
// kept for every refactor, as does the frontal matrix), factors its diagonal block with a
// dense LLᵀ, solves for the block below and forms its own update matrix with a dense
// symmetric rank-k update (Eigen's blocked dense kernels: most of the flops of a 3D mesh's
// factor are in the few large separator fronts, where they run several times faster than a
// simplicial column-by-column factor). Solves sweep the supernodes with dense triangular
// solves and products on a block of right-hand sides.
struct SparseCholesky::Impl {
  int64_t n = 0;
  Ordering p;                         // fill-reducing ordering composed with the postorder
  std::vector<int> input_outer, input_inner;  // the pattern of the matrix analysed
  std::vector<int> source;            // value slot of P A Pᵀ's lower triangle in the input
  std::vector<int> lower_outer, lower_inner;  // that lower triangle's pattern
  std::vector<int> first;             // supernode s: columns [first[s], first[s + 1])
  std::vector<int> row_begin, rows;   // its rows (its columns first, then the rest, ascending)
  std::vector<int> child_begin, children;  // the supernodal elimination tree, children lists
  std::vector<int64_t> value_begin;   // its dense block (rows × columns, column-major)
  std::vector<double> values;
  // Workspace of the numeric factorisation, kept for refactor() (fresh memory per factor cost
  // page faults): the largest frontal matrix, and the update matrices not yet assembled into
  // their parent's front, as a stack (the supernodes are postordered, so a supernode's
  // children's updates are the top of the stack when it is reached).
  std::vector<double> front_buffer, update_stack;
  std::vector<int64_t> update_offset;

  int num_supernodes() const { return static_cast<int>(first.size()) - 1; }

  void analyse(const Matrix& matrix, const Ordering& ordering);
  void factor(const Matrix& matrix);
};

void SparseCholesky::Impl::analyse(const Matrix& matrix, const Ordering& ordering) {
  n = matrix.rows();
  const int size = static_cast<int>(n);
  // Postorder the ordering's elimination tree.
  {
    const Matrix c = permuted_lower(matrix, ordering);
    const std::vector<int> post = postorder(elimination_tree(Matrix(c.transpose())));
    std::vector<int> rank(size);
    for (int k = 0; k < size; ++k) rank[post[k]] = k;
    p.resize(size);
    for (int i = 0; i < size; ++i) p.indices()[i] = rank[ordering.indices()[i]];
  }
  // The permuted lower triangle, with each of its values' slot in the input (the input's
  // values replaced by their slot numbers, exact in a double, and permuted the same way).
  Matrix input = matrix;
  input.makeCompressed();
  input_outer.assign(input.outerIndexPtr(), input.outerIndexPtr() + size + 1);
  input_inner.assign(input.innerIndexPtr(), input.innerIndexPtr() + input.nonZeros());
  for (Eigen::Index q = 0; q < input.nonZeros(); ++q) input.valuePtr()[q] = static_cast<double>(q);
  const Matrix c = permuted_lower(input, p);
  lower_outer.assign(c.outerIndexPtr(), c.outerIndexPtr() + size + 1);
  lower_inner.assign(c.innerIndexPtr(), c.innerIndexPtr() + c.nonZeros());
  source.resize(static_cast<size_t>(c.nonZeros()));
  for (Eigen::Index q = 0; q < c.nonZeros(); ++q) source[q] = static_cast<int>(c.valuePtr()[q]);
  const Matrix upper = c.transpose();
  const std::vector<int> parent = elimination_tree(upper);

  // Column counts of L (diagonal included): row k of L is the union of the tree paths from
  // each i with A(k, i) != 0, i < k, up to k.
  std::vector<int> count(size, 1), mark(size, -1);
  for (int k = 0; k < size; ++k) {
    mark[k] = k;
    for (Matrix::InnerIterator it(upper, k); it; ++it)
      for (int j = static_cast<int>(it.row()); mark[j] != k; j = parent[j]) ++count[j], mark[j] = k;
  }

  // Fundamental supernodes.
  first.assign(1, 0);
  for (int j = 1; j < size; ++j)
    if (!(parent[j - 1] == j && count[j - 1] == count[j] + 1)) first.push_back(j);
  if (size > 0) first.push_back(size);
  const int ns = num_supernodes();
  std::vector<int> supernode_of(size);
  for (int s = 0; s < ns; ++s)
    for (int j = first[s]; j < first[s + 1]; ++j) supernode_of[j] = s;

  // Row sets, children first: a supernode's rows below its columns are those of A's columns
  // and of its children's row sets.
  std::vector<int> head(ns, -1), next(ns, -1), tail(ns, -1), sparent(ns, -1);
  std::fill(mark.begin(), mark.end(), -1);
  row_begin.assign(1, 0);
  rows.clear();
  value_begin.assign(1, 0);
  for (int s = 0; s < ns; ++s) {
    const int f = first[s], l = first[s + 1];
    for (int j = f; j < l; ++j) rows.push_back(j);
    const size_t below = rows.size();
    for (int j = f; j < l; ++j)
      for (int q = lower_outer[j]; q < lower_outer[j + 1]; ++q) {
        const int i = lower_inner[q];
        if (i >= l && mark[i] != s) mark[i] = s, rows.push_back(i);
      }
    for (int child = head[s]; child != -1; child = next[child])
      for (int q = row_begin[child] + (first[child + 1] - first[child]); q < row_begin[child + 1]; ++q) {
        const int i = rows[q];
        if (i >= l && mark[i] != s) mark[i] = s, rows.push_back(i);
      }
    std::sort(rows.begin() + static_cast<std::ptrdiff_t>(below), rows.end());
    const int m = static_cast<int>(rows.size()) - row_begin.back();
    if (m != count[f])
      throw Error(ErrorCode::Internal, "sparse Cholesky: supernode " + std::to_string(s) + " has " + std::to_string(m) +
                                           " rows, its first column " + std::to_string(count[f]));
    row_begin.push_back(static_cast<int>(rows.size()));
    value_begin.push_back(value_begin.back() + static_cast<int64_t>(m) * (l - f));
    if (m > l - f) {  // the parent: the supernode of the first row below the columns
      const int up = supernode_of[rows[row_begin[s] + (l - f)]];
      sparent[s] = up;
      if (head[up] == -1) head[up] = s; else next[tail[up]] = s;  // children in increasing order
      tail[up] = s;
    }
  }
  child_begin.assign(1, 0);
  children.clear();
  for (int s = 0; s < ns; ++s) {
    for (int child = head[s]; child != -1; child = next[child]) children.push_back(child);
    child_begin.push_back(static_cast<int>(children.size()));
  }
  values.assign(static_cast<size_t>(value_begin.back()), 0.0);
  size_t largest = 0;
  int64_t top = 0, peak = 0;
  update_offset.assign(ns, -1);
  std::vector<int> pending;  // the supernodes whose updates are on the stack, bottom first
  for (int s = 0; s < ns; ++s) {
    const int64_t m = row_begin[s + 1] - row_begin[s], below = m - (first[s + 1] - first[s]);
    largest = std::max(largest, static_cast<size_t>(m));
    const int num_children = child_begin[s + 1] - child_begin[s];
    if (num_children > static_cast<int>(pending.size()) ||
        !std::equal(children.begin() + child_begin[s], children.begin() + child_begin[s + 1],
                    pending.end() - num_children))
      throw Error(ErrorCode::Internal, "sparse Cholesky: supernode " + std::to_string(s) +
                                           "'s children are not the top of the update stack");
    if (num_children > 0) top = update_offset[children[child_begin[s]]];
    pending.resize(pending.size() - static_cast<size_t>(num_children));
    if (below > 0) update_offset[s] = top, top += below * below, peak = std::max(peak, top), pending.push_back(s);
  }
  front_buffer.assign(largest * largest, 0.0);
  update_stack.assign(static_cast<size_t>(peak), 0.0);
}

void SparseCholesky::Impl::factor(const Matrix& matrix) {
  const bool same_pattern =
      matrix.isCompressed() && matrix.rows() == n && matrix.nonZeros() == static_cast<Eigen::Index>(input_inner.size()) &&
      std::equal(input_outer.begin(), input_outer.end(), matrix.outerIndexPtr()) &&
      std::equal(input_inner.begin(), input_inner.end(), matrix.innerIndexPtr());
  if (!same_pattern)
    throw Error(ErrorCode::InvalidArgument, "sparse Cholesky refactor of a matrix with another sparsity pattern");
  const double* a = matrix.valuePtr();
  const int ns = num_supernodes();
  std::vector<int> position(static_cast<size_t>(n));
  for (int s = 0; s < ns; ++s) {
    const int f = first[s], width = first[s + 1] - f;
    const int* r = rows.data() + row_begin[s];
    const int m = row_begin[s + 1] - row_begin[s];
    for (int k = 0; k < m; ++k) position[r[k]] = k;
    // The frontal matrix: only its lower triangle is zeroed, assembled, factored and read.
    Eigen::Map<Eigen::MatrixXd> front(front_buffer.data(), m, m);
    for (int k = 0; k < m; ++k) std::fill(&front(k, k), &front(0, k) + m, 0.0);
    for (int j = f; j < f + width; ++j)
      for (int q = lower_outer[j]; q < lower_outer[j + 1]; ++q) front(position[lower_inner[q]], j - f) += a[source[q]];
    for (int q = child_begin[s]; q < child_begin[s + 1]; ++q) {
      const int child = children[q];
      const int* cr = rows.data() + row_begin[child] + (first[child + 1] - first[child]);
      const Eigen::Index mu = row_begin[child + 1] - row_begin[child] - (first[child + 1] - first[child]);
      const Eigen::Map<const Eigen::MatrixXd> u(update_stack.data() + update_offset[child], mu, mu);
      for (Eigen::Index b = 0; b < mu; ++b) {
        double* column = &front(0, position[cr[b]]);
        for (Eigen::Index i = b; i < mu; ++i) column[position[cr[i]]] += u(i, b);
      }
    }
    auto diagonal = front.topLeftCorner(width, width);
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(diagonal);
    if (llt.info() != Eigen::Success)
      throw Error(ErrorCode::NotConverged, "sparse Cholesky: the " + std::to_string(n) +
                                               "-row matrix is not numerically positive definite");
    if (m > width) {
      auto below = front.bottomLeftCorner(m - width, width);
      diagonal.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(below);
      // Onto the stack where its children's updates were (assembled above).
      Eigen::Map<Eigen::MatrixXd> u(update_stack.data() + update_offset[s], m - width, m - width);
      u = front.bottomRightCorner(m - width, m - width);
      u.selfadjointView<Eigen::Lower>().rankUpdate(below, -1.0);
    }
    Eigen::Map<Eigen::MatrixXd>(values.data() + value_begin[s], m, width) = front.leftCols(width);
  }
}

SparseCholesky::Ordering SparseCholesky::fill_reducing_ordering(const Matrix& matrix) {
  check_square(matrix);
  Matrix full;
  full = matrix.selfadjointView<Eigen::Lower>();
  Ordering inverse;
  Eigen::AMDOrdering<int>()(full, inverse);
  return inverse.inverse();
}

SparseCholesky::SparseCholesky(const Matrix& matrix) : SparseCholesky(matrix, fill_reducing_ordering(matrix)) {}

SparseCholesky::SparseCholesky(const Matrix& matrix, const Ordering& ordering) : impl_(std::make_unique<Impl>()) {
  check_square(matrix);
  if (ordering.size() != matrix.rows())
    throw Error(ErrorCode::InvalidArgument, "Cholesky ordering of " + std::to_string(ordering.size()) + " for " +
                                                std::to_string(matrix.rows()) + " rows");
  impl_->analyse(matrix, ordering);
  Matrix compressed = matrix;
  compressed.makeCompressed();
  impl_->factor(compressed);
}

void SparseCholesky::refactor(const Matrix& matrix) {
  if (matrix.rows() != impl_->n || matrix.cols() != impl_->n)
    throw Error(ErrorCode::InvalidArgument, "Cholesky refactor of a " + std::to_string(matrix.rows()) + " x " +
                                                std::to_string(matrix.cols()) + " matrix for " + std::to_string(impl_->n) +
                                                " rows");
  if (matrix.isCompressed()) {
    impl_->factor(matrix);
  } else {
    Matrix compressed = matrix;
    compressed.makeCompressed();
    impl_->factor(compressed);
  }
}

SparseCholesky::~SparseCholesky() = default;

int64_t SparseCholesky::size() const { return impl_->n; }

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  const Eigen::MatrixXd x = solve_block(Eigen::MatrixXd(b));
  return x.col(0);
}

Eigen::MatrixXd SparseCholesky::solve_block(const Eigen::MatrixXd& b) const {
  const Impl& f = *impl_;
  if (b.rows() != f.n)
    throw Error(ErrorCode::InvalidArgument, "sparse Cholesky solve with " + std::to_string(b.rows()) + " values for " +
                                                std::to_string(f.n) + " rows");
  // Nothing to solve; Eigen's triangular solves would bind references into an empty block.
  if (b.cols() == 0 || f.n == 0) return Eigen::MatrixXd(b.rows(), b.cols());
  const int* order = f.p.indices().data();  // row i of b is row order[i] of the permuted system
  Eigen::MatrixXd w(b.rows(), b.cols());
  for (Eigen::Index i = 0; i < b.rows(); ++i) w.row(order[i]) = b.row(i);
  const int ns = f.num_supernodes();
  Eigen::MatrixXd part;
  for (int s = 0; s < ns; ++s) {  // L y = b
    const int c = f.first[s], width = f.first[s + 1] - c;
    const int* r = f.rows.data() + f.row_begin[s];
    const int m = f.row_begin[s + 1] - f.row_begin[s];
    const Eigen::Map<const Eigen::MatrixXd> l(f.values.data() + f.value_begin[s], m, width);
    auto ws = w.middleRows(c, width);
    l.topRows(width).triangularView<Eigen::Lower>().solveInPlace(ws);
    if (m == width) continue;
    part.noalias() = l.bottomRows(m - width) * ws;
    for (int k = width; k < m; ++k) w.row(r[k]) -= part.row(k - width);
  }
  for (int s = ns; s-- > 0;) {  // Lᵀ x = y
    const int c = f.first[s], width = f.first[s + 1] - c;
    const int* r = f.rows.data() + f.row_begin[s];
    const int m = f.row_begin[s + 1] - f.row_begin[s];
    const Eigen::Map<const Eigen::MatrixXd> l(f.values.data() + f.value_begin[s], m, width);
    auto ws = w.middleRows(c, width);
    if (m > width) {
      part.resize(m - width, b.cols());
      for (int k = width; k < m; ++k) part.row(k - width) = w.row(r[k]);
      ws.noalias() -= l.bottomRows(m - width).transpose() * part;
    }
    l.topRows(width).triangularView<Eigen::Lower>().transpose().solveInPlace(ws);
  }
  Eigen::MatrixXd x(b.rows(), b.cols());
  for (Eigen::Index i = 0; i < b.rows(); ++i) x.row(i) = w.row(order[i]);
  return x;
}

}  // namespace hxs

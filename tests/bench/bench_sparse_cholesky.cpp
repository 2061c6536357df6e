// SPDX-License-Identifier: BSD-3-Clause
// The study's sparse Cholesky factors on one mesh's three FEM matrices (elasticity A + δI, the
// Laplacian L + δI of Poisson and Stokes, Stokes' BBᵀ of Eq. 7.5): CPU seconds of the AMD
// ordering, the first factorisation (symbolic analysis included), a refactorisation in place,
// and solves with 1, 4 and 12 right-hand sides at once; then the products LOBPCG and the
// Stokes projection apply.
//   bench_sparse_cholesky MESH
#include <cstdio>
#include <ctime>
#include "core/io/mesh_io.hpp"
#include "study/hex_fem_operators.hpp"
#include "study/sparse_cholesky.hpp"
using namespace hxs;
static double cpu() { return double(std::clock()) / CLOCKS_PER_SEC; }
static void probe(const char* name, const FemMatrix& a) {
  double t = cpu();
  auto ord = SparseCholesky::fill_reducing_ordering(a);
  double tamd = cpu() - t; t = cpu();
  SparseCholesky f(a, ord);
  double tf = cpu() - t; t = cpu();
  f.refactor(a);
  double trf = cpu() - t;
  std::printf("%s n %ld: amd %.3f first %.3f refactor %.3f\n", name, (long)a.rows(), tamd, tf, trf);
  for (int k : {1, 4, 12}) {
    Eigen::MatrixXd b = Eigen::MatrixXd::Random(a.rows(), k);
    int reps = 6;
    t = cpu();
    for (int i = 0; i < reps; ++i) b = f.solve_block(b) / b.norm();
    std::printf("   solve k=%2d %.4f s (%.4f per column)\n", k, (cpu() - t) / reps, (cpu() - t) / reps / k);
  }
}
int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_sparse_cholesky MESH\n");
    return 2;
  }
  const HexMesh mesh = read_hex_mesh(argv[1]).mesh;
  FemMatrix k = assemble_elasticity(mesh, {});
  FemMatrix id(k.rows(), k.rows()); id.setIdentity();
  probe("elasticity", FemMatrix(k + 1e-6 * (k.diagonal().sum() / k.rows()) * id));
  FemMatrix lap = assemble_laplacian(mesh);
  FemMatrix idl(lap.rows(), lap.rows()); idl.setIdentity();
  probe("laplacian", FemMatrix(lap + 1e-6 * (lap.diagonal().sum() / lap.rows()) * idl));
  FemMatrix bd = assemble_divergence(mesh);
  probe("bbt", FemMatrix(bd * FemMatrix(bd.transpose())));
  FemMatrix e = expand_components(lap);
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(e.rows(), 4);
  double t = cpu();
  for (int i = 0; i < 10; ++i) { Eigen::MatrixXd y = e * x; x = y / y.norm(); }
  std::printf("expanded L matvec x4 %.4f\n", (cpu() - t) / 10);
  t = cpu();
  for (int i = 0; i < 10; ++i) { Eigen::MatrixXd y = bd.transpose() * Eigen::MatrixXd(bd * x); x = y / y.norm(); }
  std::printf("Bt B x4 %.4f\n", (cpu() - t) / 10);
}

// SPDX-License-Identifier: BSD-3-Clause
// Finite-element operators of trilinear hexahedra (Q1) with 2×2×2 Gauss quadrature, the
// discretisation of dissertation §7.2.2: the Laplacian (Poisson, and component-wise for the
// Stokes velocity), linear elasticity with Lamé parameters, the Q0 divergence (one pressure per
// hex) of the Stokes constraint, and the consistent mass matrix. No boundary conditions are
// built in: the operators are those of the free (natural) problem, whose null spaces are the
// constants (Laplacian), the rigid-body motions (elasticity) and the constant velocities
// (Stokes, which are divergence free).
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>

#include "core/hex_mesh.hpp"

namespace hxs {

using FemMatrix = Eigen::SparseMatrix<double>;  ///< column-major, symmetric ones stored full

/// Lamé coefficients of isotropic linear elasticity: energy ∫ μ ε:ε + λ/2 tr²(ε).
struct LameParameters {
  double lambda = 1.0;
  double mu = 1.0;
};

/// Element matrices of hex h (2×2×2 Gauss), local dof 3a + c (elasticity) or a for corner a;
/// assembled by FemPattern. Each throws like the assemblies below.
Eigen::Matrix<double, 8, 8> laplacian_element(const HexMesh& mesh, int64_t h);
Eigen::Matrix<double, 8, 8> mass_element(const HexMesh& mesh, int64_t h);
/// Does not check `lame` (check_lame does).
Eigen::Matrix<double, 24, 24> elasticity_element(const HexMesh& mesh, int64_t h, const LameParameters& lame);
/// Throws Error(InvalidArgument) unless mu > 0 and lambda >= 0, both finite.
void check_lame(const LameParameters& lame);

/// Every assembly throws Error(InvalidMesh) naming the first hex whose Jacobian determinant is
/// not positive at a Gauss point (the study never makes one).
///
/// #vertices × #vertices: K_ab = ∫ ∇N_a·∇N_b.
FemMatrix assemble_laplacian(const HexMesh& mesh);

/// #vertices × #vertices: M_ab = ∫ N_a N_b.
FemMatrix assemble_mass(const HexMesh& mesh);

/// 3#vertices × 3#vertices, dof 3v+c (c = x, y, z): the Hessian of ∫ μ ε:ε + λ/2 tr²(ε).
FemMatrix assemble_elasticity(const HexMesh& mesh, const LameParameters& lame);

/// #hexes × 3#vertices: B_{h,3a+c} = ∫_h ∂N_a/∂x_c, the divergence tested with the Q0
/// pressure of hex h. Constant velocities are in its kernel.
FemMatrix assemble_divergence(const HexMesh& mesh);

/// A ⊗ I_3 with interleaved dofs (3v+c): the component-wise operator of a vector field.
FemMatrix expand_components(const FemMatrix& scalar);

/// 3#vertices × 6: the rigid-body motions (3 translations, 3 rotations about the centroid of
/// the vertices), not orthonormalised.
Eigen::MatrixXd rigid_body_modes(const HexMesh& mesh);

/// components·#vertices × components: the constant fields, one per component.
Eigen::MatrixXd constant_modes(int64_t num_vertices, int components);

/// #vertices: F_a = ∫ f N_a, with `quadrature_points`³ Gauss points per hex (2 or 3).
Eigen::VectorXd assemble_load(const HexMesh& mesh, const std::function<double(double, double, double)>& f,
                              int quadrature_points = 2);

/// The L2 norm of u_h − u over the mesh, u_h trilinear with vertex values `values`
/// (#vertices × components, interleaved), u the exact field (writes `components` values),
/// with 3×3×3 Gauss points per hex.
double l2_error(const HexMesh& mesh, const Eigen::VectorXd& values, int components,
                const std::function<void(double, double, double, double*)>& exact);

}  // namespace hxs

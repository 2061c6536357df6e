// SPDX-License-Identifier: BSD-3-Clause
#include "study/fem_eigenvalues.hpp"

#include <string>

#include "core/error.hpp"
#include "study/fem_eigen_model.hpp"

namespace hxs {

const char* fem_application_name(FemApplication app) {
  switch (app) {
    case FemApplication::Elasticity:
      return "elasticity";
    case FemApplication::Poisson:
      return "poisson";
    case FemApplication::Stokes:
      return "stokes";
  }
  throw Error(ErrorCode::OutOfRange, "unknown FEM application " + std::to_string(static_cast<int>(app)));
}

// One mesh is a model of its own: solved cold, with its own preconditioner (fem_eigen_model.hpp).
FemEigenvalues fem_eigenvalues(const HexMesh& mesh, FemApplication app, const FemEigenOptions& options) {
  return FemEigenModel(mesh, app, options).reference();
}

}  // namespace hxs

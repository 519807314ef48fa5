#pragma once
// Eigenvectors of test meshes for the Morse–Smale tests (generalized problem L e = λ M e).
#include <Eigen/Core>
#include <vector>

#include "ssq/laplacian/mass.h"
#include "ssq/laplacian/stiffness.h"
#include "ssq/mesh/tri_mesh.h"
#include "ssq/spectral/eigs.h"

namespace ssq::test {

inline Eigen::MatrixXd low_eigenvectors(const mesh::TriMesh& mesh, int k) {
  const auto L = laplacian::stiffness_matrix(mesh);
  const Eigen::SparseMatrix<double> M = laplacian::mass_matrix(mesh);
  spectral::EigsOptions options;
  options.k = k;
  return spectral::solve_eigenpairs(L, &M, options).vectors;
}

inline std::vector<double> column(const Eigen::MatrixXd& vectors, int i) {
  return std::vector<double>(vectors.col(i).data(), vectors.col(i).data() + vectors.rows());
}

}  // namespace ssq::test

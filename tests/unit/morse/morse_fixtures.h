#pragma once
// Eigenvectors of test meshes for the Morse–Smale, band and selection tests (generalized problem L e = λ M e).
#include <Eigen/Core>
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/laplacian/mass.h"
#include "ssq/laplacian/stiffness.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/mesh/tri_mesh.h"
#include "ssq/spectral/eigen_file.h"
#include "ssq/spectral/eigs.h"

namespace ssq::test {

inline Eigen::MatrixXd low_eigenvectors(const mesh::TriMesh& mesh, int k) {
  const auto L = laplacian::stiffness_matrix(mesh);
  const Eigen::SparseMatrix<double> M = laplacian::mass_matrix(mesh);
  spectral::EigsOptions options;
  options.k = k;
  return spectral::solve_eigenpairs(L, &M, options).vectors;
}

// The same pairs as an eigen file of the mesh (as ssq-eigs writes for the k smallest).
inline spectral::EigenFile smallest_eigen_file(const mesh::TriMesh& mesh, int k) {
  const auto L = laplacian::stiffness_matrix(mesh);
  const Eigen::SparseMatrix<double> M = laplacian::mass_matrix(mesh);
  spectral::EigsOptions options;
  options.k = k;
  const spectral::EigsResult result = spectral::solve_eigenpairs(L, &M, options);
  spectral::EigenFile file;
  file.mesh_fingerprint = mesh::fingerprint(mesh);
  file.problem = "generalized";
  file.which = "smallest";
  file.eigenvalues = result.eigenvalues;
  file.vectors = result.vectors;
  file.residuals = result.residuals;
  return file;
}

inline std::vector<double> column(const Eigen::MatrixXd& vectors, int i) {
  return std::vector<double>(vectors.col(i).data(), vectors.col(i).data() + vectors.rows());
}

// Mesh edges whose ends lie on no arc yet belong to different patches: 0 when
// every patch is a region cut out by the arcs.
inline int ownership_violations(const mesh::TriMesh& mesh, const complex::Complex& c) {
  std::vector<char> on_arc(mesh.num_vertices(), 0);
  for (const auto& a : c.arcs)
    for (int v : a.path) on_arc[v] = 1;
  int violations = 0;
  for (int h = 0; h < mesh.num_halfedges(); ++h) {
    const int u = mesh.tail(h), v = mesh.head(h);
    if (!on_arc[u] && !on_arc[v] && c.vertex_patch[u] != c.vertex_patch[v]) ++violations;
  }
  return violations;
}

}  // namespace ssq::test

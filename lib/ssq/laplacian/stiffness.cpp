#include "ssq/laplacian/stiffness.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

namespace ssq::laplacian {

double cotangent_opposite(const mesh::TriMesh& mesh, int h) {
  const Eigen::Vector3d o = mesh.position(mesh.opposite(h));
  const Eigen::Vector3d a = mesh.position(mesh.tail(h)) - o, b = mesh.position(mesh.head(h)) - o;
  const double cosine = a.dot(b), sine = a.cross(b).norm();
  // cot = cos/sin with sin floored relative to |a||b|: a sliver cannot produce
  // an infinite weight, only a large one (|cot| ≤ 1e8).
  const double floor = 1e-8 * a.norm() * b.norm();
  return cosine / std::max(sine, floor);
}

SparseMatrix stiffness_matrix(const mesh::TriMesh& mesh, Weights weights) {
  const int n = mesh.num_vertices();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(mesh.num_halfedges()) * 2 + n);
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(n);
  for (int h = 0; h < mesh.num_halfedges(); ++h) {
    const int i = mesh.tail(h), j = mesh.head(h);
    double w;
    if (weights == Weights::Cotan) {
      w = 0.5 * cotangent_opposite(mesh, h);  // each half-edge carries one of the two angles of Eq. 2
    } else {
      // Unit weight per edge, split over its half-edges (one on the boundary).
      w = mesh.is_boundary_halfedge(h) ? 1.0 : 0.5;
    }
    triplets.emplace_back(i, j, -w);
    triplets.emplace_back(j, i, -w);
    diagonal[i] += w;
    diagonal[j] += w;
  }
  for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, diagonal[i]);
  SparseMatrix L(n, n);
  L.setFromTriplets(triplets.begin(), triplets.end());
  L.makeCompressed();
  return L;
}

}  // namespace ssq::laplacian

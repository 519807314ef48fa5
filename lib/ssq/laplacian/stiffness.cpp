#include "ssq/laplacian/stiffness.h"

#include "ssq/laplacian/intrinsic_delaunay.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

namespace ssq::laplacian {

double clamped_cotangent(double scaled_cosine, double scaled_sine, double a, double b) {
  return scaled_cosine / std::max(scaled_sine, 1e-8 * a * b);
}

double cotangent_opposite(const mesh::TriMesh& mesh, int h) {
  const Eigen::Vector3d o = mesh.position(mesh.opposite(h));
  const Eigen::Vector3d a = mesh.position(mesh.tail(h)) - o, b = mesh.position(mesh.head(h)) - o;
  return clamped_cotangent(a.dot(b), a.cross(b).norm(), a.norm(), b.norm());
}

namespace {

struct Assembly {
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd diagonal;
  void add(int i, int j, double w) {
    if (i == j) return;  // an intrinsic edge from a vertex to itself adds w − w to L_ii
    triplets.emplace_back(i, j, -w);
    triplets.emplace_back(j, i, -w);
    diagonal[i] += w;
    diagonal[j] += w;
  }
};

}  // namespace

SparseMatrix stiffness_matrix(const mesh::TriMesh& mesh, Weights weights) {
  const int n = mesh.num_vertices();
  Assembly assembly;
  assembly.triplets.reserve(static_cast<std::size_t>(mesh.num_halfedges()) * 2 + n);
  assembly.diagonal = Eigen::VectorXd::Zero(n);
  if (weights == Weights::IntrinsicDelaunay) {
    const IntrinsicTriangulation t = intrinsic_delaunay(mesh);
    for (int h = 0; h < t.num_halfedges(); ++h) assembly.add(t.tail[h], t.head(h), 0.5 * cotangent_opposite(t, h));
  } else {
    for (int h = 0; h < mesh.num_halfedges(); ++h) {
      // Cotan: each half-edge carries one of the two angles of Eq. 2. Graph: unit
      // weight per edge, split over its half-edges (one on the boundary).
      const double w = weights == Weights::Cotan      ? 0.5 * cotangent_opposite(mesh, h)
                       : mesh.is_boundary_halfedge(h) ? 1.0
                                                      : 0.5;
      assembly.add(mesh.tail(h), mesh.head(h), w);
    }
  }
  auto& triplets = assembly.triplets;
  for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, assembly.diagonal[i]);
  SparseMatrix L(n, n);
  L.setFromTriplets(triplets.begin(), triplets.end());
  L.makeCompressed();
  return L;
}

}  // namespace ssq::laplacian

#include "ssq/laplacian/feature_shift.h"

#include <algorithm>
#include <cmath>

namespace ssq::laplacian {

std::vector<int> feature_vertices_by_dihedral(const mesh::TriMesh& mesh, double angle_degrees) {
  const double threshold = std::cos(angle_degrees * M_PI / 180.0);
  std::vector<char> is_feature(mesh.num_vertices(), 0);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int h = mesh.edge_halfedge(e), t = mesh.twin(h);
    if (t < 0) continue;
    // The angle between the face normals: 0 on a flat region, large on a crease.
    if (mesh.face_normal(mesh.face(h)).dot(mesh.face_normal(mesh.face(t))) < threshold) {
      is_feature[mesh.tail(h)] = 1;
      is_feature[mesh.head(h)] = 1;
    }
  }
  std::vector<int> vertices;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (is_feature[v]) vertices.push_back(v);
  return vertices;
}

void apply_feature_shift(Eigen::SparseMatrix<double>& L, const std::vector<int>& vertices, double sigma) {
  for (int v : vertices) L.coeffRef(v, v) += sigma;
}

}  // namespace ssq::laplacian

#include "ssq/quality/surface_projector.h"

#include <cmath>

namespace ssq::quality {
std::vector<Triangle> triangles_of(const mesh::TriMesh& mesh) {
  std::vector<Triangle> triangles(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) triangles[f] = {mesh.F()(f, 0), mesh.F()(f, 1), mesh.F()(f, 2)};
  return triangles;
}

std::vector<Eigen::Vector3d> vertex_normals(const mesh::TriMesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.num_vertices(), Eigen::Vector3d::Zero());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d n = mesh.face_normal(f);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = mesh.position(mesh.F()(f, k));
      const Eigen::Vector3d e1 = mesh.position(mesh.F()(f, (k + 1) % 3)) - p;
      const Eigen::Vector3d e2 = mesh.position(mesh.F()(f, (k + 2) % 3)) - p;
      normals[mesh.F()(f, k)] += std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * n;
    }
  }
  for (auto& n : normals)
    if (n.norm() > 0) n.normalize();
  return normals;
}

SurfaceProjector::SurfaceProjector(const mesh::TriMesh& mesh)
    : mesh_(mesh), bvh_(mesh.V(), triangles_of(mesh)), vertex_normals_(vertex_normals(mesh)) {}

Eigen::Vector3d SurfaceProjector::normal_at(const ClosestPoint& c) const {
  constexpr double kOnEdge = 1e-6;  // barycentric coordinate below which the point is on the opposite edge
  int zero_corner = -1, zeros = 0;
  for (int k = 0; k < 3; ++k)
    if (c.barycentric[k] <= kOnEdge) {
      zero_corner = k;
      ++zeros;
    }
  Eigen::Vector3d n = mesh_.face_normal(c.triangle);
  if (zeros == 1) {
    const int h = 3 * c.triangle + (zero_corner + 1) % 3;  // runs along the edge opposite zero_corner
    if (mesh_.twin(h) >= 0) n += mesh_.face_normal(mesh::TriMesh::face(mesh_.twin(h)));
  } else if (zeros >= 2) {
    int corner = 0;
    c.barycentric.maxCoeff(&corner);
    n = vertex_normals_[mesh_.F()(c.triangle, corner)];
  }
  const double length = n.norm();
  return length > 1e-12 ? Eigen::Vector3d(n / length) : mesh_.face_normal(c.triangle);
}

bool SurfaceProjector::opposes(const mesh::Vertices& V, const std::vector<int>& face) const {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int v : face) centroid += V.row(v).transpose();
  centroid /= static_cast<double>(face.size());
  // Newell's normal about the centroid: Σ p_k × p_k+1 of the positions themselves
  // cancels catastrophically far from the origin (spot moved 10⁴ times its size
  // away had 42 of its quads judged flipped).
  Eigen::Vector3d newell = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < face.size(); ++k)
    newell += (V.row(face[k]).transpose() - centroid).cross(V.row(face[(k + 1) % face.size()]).transpose() - centroid);
  return newell.dot(normal_at(closest_point(centroid))) < 0;
}

}  // namespace ssq::quality

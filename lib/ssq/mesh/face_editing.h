#pragma once
// For algorithms that edit a mesh's faces step by step (bisection, flips):
// the faces as a plain list and one 64-bit key per undirected edge, for hash
// maps of edges while the faces change, where a TriMesh's half-edges would
// have to be rebuilt after every step.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

using FaceList = std::vector<std::array<int, 3>>;

inline FaceList face_list(const TriMesh& mesh) {
  FaceList faces;
  faces.reserve(static_cast<std::size_t>(mesh.num_faces()));
  for (int f = 0; f < mesh.num_faces(); ++f) faces.push_back({mesh.F()(f, 0), mesh.F()(f, 1), mesh.F()(f, 2)});
  return faces;
}

inline Faces to_faces(const FaceList& faces) {
  Faces F(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) F(static_cast<Eigen::Index>(f), k) = faces[f][k];
  return F;
}

inline std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

}  // namespace ssq::mesh

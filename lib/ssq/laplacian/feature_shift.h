#pragma once
// The feature shift of §3.2 (Fig. 17): adding σ to the diagonal of L at
// feature vertices pulls extrema, and so the complex, onto the features.
#include <Eigen/SparseCore>
#include <vector>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::laplacian {

// Vertices on an edge whose dihedral angle (angle between the two face
// normals) exceeds `angle_degrees`, sorted.
std::vector<int> feature_vertices_by_dihedral(const mesh::TriMesh& mesh, double angle_degrees);

// L += σ · diag(1 on `vertices`). \pre every index is in [0, L.rows()).
void apply_feature_shift(Eigen::SparseMatrix<double>& L, const std::vector<int>& vertices, double sigma);

}  // namespace ssq::laplacian

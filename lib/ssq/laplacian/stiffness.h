#pragma once
// The stiffness matrix L of Eq. 3: L_ii = Σ_k w_ik, L_ij = −w_ij.
#include <Eigen/SparseCore>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::laplacian {

using SparseMatrix = Eigen::SparseMatrix<double>;

enum class Weights {
  Cotan,  // w_ij = ½(cot α_ij + cot β_ij), Eq. 2 (Pinkall & Polthier)
  Graph,  // w_ij = 1: L = D − A; with the degree mass D this is the 1/deg(i) operator of §3.1
  IntrinsicDelaunay,  // Eq. 2 on the intrinsic Delaunay triangulation (intrinsic_delaunay.h):
                      // w_ij ≥ 0, and i, j may be joined by a geodesic that is no mesh edge
};

// Symmetric, positive semi-definite for Graph, IntrinsicDelaunay and for Cotan on Delaunay meshes,
// L·1 = 0. Cotangents of angles in obtuse triangles are negative and kept
// (the operator stays symmetric); in near-degenerate triangles each cotangent
// is computed as cos/sin with sin clamped below at 1e-8 so that no weight is
// infinite (|cot| ≤ 1e8).
SparseMatrix stiffness_matrix(const mesh::TriMesh& mesh, Weights weights = Weights::Cotan);

// Cotangent of the angle opposite half-edge h (clamped as above).
double cotangent_opposite(const mesh::TriMesh& mesh, int h);

// cot = cosine / sine for a corner between sides of lengths a and b, both
// given scaled by a·b, the sine floored at 1e-8·a·b: a sliver gives a large
// weight, never an infinite one (|cot| ≤ 1e8).
double clamped_cotangent(double scaled_cosine, double scaled_sine, double a, double b);

}  // namespace ssq::laplacian

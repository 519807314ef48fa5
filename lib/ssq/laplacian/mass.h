#pragma once
// Lumped (diagonal) mass matrices.
#include <Eigen/SparseCore>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::laplacian {

enum class MassKind {
  VoronoiMixed,  // Meyer, Desbrun, Schröder, Barr 2003: Voronoi areas, with the
                 // obtuse-triangle fallback (½ area to the obtuse corner, ¼ to the others)
  Barycentric,   // one third of each incident triangle's area
  Degree,        // vertex degree, the mass that pairs with Weights::Graph
};

// Diagonal, strictly positive on a prepared mesh; Σ diag = surface area for the area kinds.
Eigen::SparseMatrix<double> mass_matrix(const mesh::TriMesh& mesh, MassKind kind = MassKind::VoronoiMixed);

}  // namespace ssq::laplacian

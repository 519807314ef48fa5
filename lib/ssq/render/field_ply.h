#pragma once
// A per-vertex field (an eigenvector) on its mesh as a PLY file MeshLab and
// Blender show: the value as vertex quality, and a diverging colour (blue =
// most negative, near-white = 0, red = most positive, symmetric about 0).
#include <Eigen/Core>
#include <string>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::render {

// \pre values has one entry per vertex of mesh.
std::string format_field_ply(const mesh::TriMesh& mesh, const Eigen::VectorXd& values);

}  // namespace ssq::render

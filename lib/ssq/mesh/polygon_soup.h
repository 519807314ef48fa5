#pragma once
// What a mesh file holds before any checking: positions and polygons.
#include <vector>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

struct PolygonSoup {
  Vertices V;
  std::vector<std::vector<int>> faces;  // vertex indices, 0-based, any arity
};

// True when every face is a triangle.
bool is_triangle_soup(const PolygonSoup& soup);

}  // namespace ssq::mesh

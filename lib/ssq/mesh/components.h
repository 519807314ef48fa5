#pragma once
// A mesh's connected components as meshes of their own, and polygon meshes
// put together again: ssq-quadrangulate remeshes each component of an
// assembly on its own (every stage needs one connected surface) and joins
// the results.
#include <vector>

#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

struct Component {
  PolygonSoup soup;  // vertices in ascending order of their index in the mesh
  double area = 0;
};

// The components in order of their lowest vertex index; faces keep their
// order and orientation. Concatenated in that order they give back the mesh
// up to that renumbering (exactly when each component's vertices and faces
// are contiguous in the mesh, as in a file written part after part).
std::vector<Component> split_components(const TriMesh& mesh);

// One soup holding every part's vertices and faces, in order.
PolygonSoup concatenate(const std::vector<PolygonSoup>& parts);

}  // namespace ssq::mesh

#pragma once
// Which way a closed surface's faces point. Every format and viewer takes
// counter-clockwise faces seen from outside as the outward side; a surface
// turned inside out encloses a negative volume. The remesh keeps the input's
// orientation, so an inside-out input gives inside-out quads, and the driver
// says so instead of leaving a user to find dark faces in a viewer.
#include <vector>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

// The volume each connected component encloses (indexed as TriMesh::component),
// signed by its faces' orientation: positive when they point outward. The sum
// of the signed tetrahedra from one of the component's vertices to each face,
// which on a closed component does not depend on that vertex.
std::vector<double> component_signed_volumes(const TriMesh& mesh);

// The components turned inside out: a negative enclosed volume, and not inside
// another component, where a negative volume is right (the shell of a cavity,
// its faces pointing into the void). Inside: the other components' winding
// number at one of its vertices (van Oosterom and Strackee's solid angles)
// is at least 1/2. Sorted.
std::vector<int> inside_out_components(const TriMesh& mesh);

}  // namespace ssq::mesh

#pragma once
// A defect of an otherwise manifold face list that has one reading, so that a
// file showing a closed surface is read as one rather than refused.
#include "ssq/mesh/face_editing.h"

namespace ssq::mesh {

// Faces on the same three vertices: copies in one orientation are one face
// written twice, and a pair in opposite orientations is a two-sided sliver
// glued to nothing but itself. Each set is reduced to its net orientation:
// one face of the orientation more of them have (the first of those), or
// none when the two orientations are as many. The other faces keep their
// order. Returns the number of faces dropped.
int remove_duplicate_faces(FaceList& faces);
}  // namespace ssq::mesh

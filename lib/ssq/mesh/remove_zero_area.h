#pragma once
// Zero-area triangles removed without moving the surface.
//
// A CAD export or a T-junction repair leaves triangles whose corners are
// collinear: a cap, its middle corner on the opposite side, or a needle, two
// corners at one point. Their angles of 0 and π make cotangent weights
// infinite. Flipping a cap's longest side splits the triangle beyond it at
// the middle corner instead (two halves of that triangle: the same surface);
// collapsing a needle's shortest side merges its coincident corners. Each is
// done only where the mesh stays manifold (the flipped edge is not an edge
// already; the link condition of the collapse) and no triangle becomes
// degenerate or turns over.
#include "ssq/mesh/face_editing.h"

namespace ssq::mesh {

// Twice the area at most 1e-12 times the squared longest side (collinear corners, to rounding).
bool is_zero_area(const Vertices& V, const std::array<int, 3>& triangle);

struct ZeroAreaRemoval {
  int flips = 0;
  int collapses = 0;    // each leaves one vertex unreferenced
  int remaining = -1;   // a zero-area triangle that neither removes (its index in faces), or -1
};

// Edits `faces` in place: flipped triangles keep their indices, collapsed ones
// become {-1, -1, -1} for the caller to drop. Positions are not changed.
// Deterministic. \pre faces is edge-manifold and consistently oriented where
// its zero-area triangles are.
ZeroAreaRemoval remove_zero_area_triangles(const Vertices& V, FaceList& faces);

}  // namespace ssq::mesh

#pragma once
// Tangential smoothing of a quad mesh on the surface it was sampled from.
//
// The grid samples of §5.3 are only as well placed as the parameterization:
// around a node whose patch corners open unevenly (a valence-3 node at
// 90°/90°/180°) the quads get straight or reflex corners. Each sweep moves
// the vertices within 2 edges of a quad with an inverted corner, in index
// order, half way towards the mean of their edge neighbours within the
// tangent plane and projects them back onto the input surface; a move is kept
// if it lowers the number of inverted corners of the quads around the vertex,
// or keeps it and leaves their worst scaled Jacobian at least 0.5 (or no
// worse than it was). Sweeps stop when no inverted corner is left.
// Connectivity is untouched: the mesh stays conforming, and extraordinary
// vertices stay at the complex's nodes.
#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::remesh {

struct SmoothingResult {
  long moves = 0;             // vertex moves kept, over all sweeps
  long inverted_before = 0;   // quad corners with scaled Jacobian ≤ 0 before ...
  long inverted_after = 0;    // ... and after
};

// \pre quads: faces of 4 vertices lying on (or near) `surface`.
// Deterministic: the sweeps visit vertices in index order.
SmoothingResult smooth_on_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps,
                                  double step = 0.5);

}  // namespace ssq::remesh

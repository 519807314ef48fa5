#pragma once
// Tangential smoothing of a quad mesh on the surface it was sampled from.
//
// The grid samples of §5.3 are only as well placed as the parameterization:
// around a node whose patch corners open unevenly (a valence-3 node at
// 90°/90°/180°) the quads get straight or reflex corners, and where a fold
// of the charts comes through, flipped ones. Each sweep visits the vertices
// within 2 edges of a defective quad (an inverted corner or a flipped face,
// judged against the input's normal as ssq-quality judges them) in index
// order and tries, within the tangent plane and projected back onto the input
// surface: half, all and a quarter of the way to the mean of its edge
// neighbours, and half way to each neighbour. It takes the first move that
// lowers the defects of the quads around the vertex, or keeps them and leaves
// their worst scaled Jacobian at least 0.5 (or no worse than it was), unless
// a later one lowers them further. Sweeps stop when no defect is left.
// Connectivity is untouched: the mesh stays conforming, and extraordinary
// vertices stay at the complex's nodes.
#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::remesh {

struct SmoothingResult {
  long moves = 0;           // vertex moves kept, over all sweeps
  long defects_before = 0;  // inverted corners (scaled Jacobian ≤ 0) + flipped faces, as ssq-quality counts them, before ...
  long defects_after = 0;   // ... and after
};

// \pre quads: faces of 4 vertices lying on (or near) `surface`.
// Deterministic: the sweeps visit vertices in index order.
SmoothingResult smooth_on_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps,
                                  double step = 0.5);

}  // namespace ssq::remesh

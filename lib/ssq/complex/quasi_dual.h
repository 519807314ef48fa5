#pragma once
// The quasi-dual complex of §4.3: the extrema of a primal Morse–Smale complex
// become the nodes, the min–max diagonal of every primal patch becomes an
// arc, and every primal saddle becomes a quadrilateral patch whose corners are
// the four extrema around it. (ssq-msc splits multi-saddles into simple ones,
// so the polygon around a saddle is always a quadrilateral.)
//
// Geometry: the diagonal of a primal patch is the shortest mesh-edge path from
// its min to its max through the vertices the patch owns (falling back to the
// patch's boundary arcs when a degenerate patch owns too few vertices). The
// dual patches are the regions of the surface cut along the diagonals: the
// region around a saddle's vertex is that saddle's patch (a region holding no
// saddle, in degenerate cases, is named by flooding each primal patch from its
// two saddle sides), and every vertex goes to the patch covering most of the
// angle around it, as in the primal complex. A primal saddle's vertex thus
// belongs to its own dual patch.
#include "ssq/complex/complex.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::complex {

// \pre primal.kind == Primal and validate_complex(mesh, primal) holds.
// \throw InputError when the complex is not a valid primal complex of the mesh.
Complex quasi_dual_complex(const mesh::TriMesh& mesh, const Complex& primal);

}  // namespace ssq::complex

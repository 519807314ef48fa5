#pragma once
// Refinement of a quad complex by anti-cancellation (§5.2.3): where r ≥ 2
// consecutive arcs of a node X run together along a stretch of mesh edges
// and diverge at a branch point, X is split there. A new node E of X's type
// takes the branch point and those r arcs (cut to end there), so the stretch
// is no longer shared by them:
//  * primal complex — the inverse of a saddle–extremum cancellation (Fig. 6):
//    a new saddle S on the stretch joins X and E along it and, through the
//    patches on either side of the stretch, the extrema opposite X in them;
//    those two patches become four.
//  * quasi-dual complex — the vertex split the primal one induces (§4.3): E
//    is joined through the patch on the right of the stretch (seen from X) to
//    that patch's corner after X, and X through the patch on the left to the
//    far end of the last merged arc; one new patch [X, y0, E, yr] lies
//    between them.
// Either way X keeps k − r + 1 of its k arcs and E gets r + 1; both must keep
// at least 3. New arcs are shortest mesh-edge paths through vertices on no
// arc, so they merge with nothing.
//
// Vertex ownership of the result: the new node vertices belong to no patch;
// every other vertex keeps its patch (a split patch keeps its id for the part
// at X), so ownership is valid but coarse; derive it again from the arcs
// (param::Atlas does) where it matters.
#include <optional>
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::complex {

// Arcs of one node running together: the shared mesh path from the node's
// vertex to the branch point where they part.
struct MergedStretch {
  int node = -1;
  std::vector<int> path;  // path.front() = the node's vertex, path.back() = the branch point
};

// Every stretch where two arcs of a node leave it along the same edge: for
// each node and every two of its arcs, the path they share from the node's
// vertex (2 vertices at least), each stretch once, ordered by node and, per
// node, longest first. `paths` holds one path per arc (the complex's own or,
// during relaxation, re-traced ones).
std::vector<MergedStretch> merged_stretches(const Complex& c, const std::vector<std::vector<int>>& paths);

// The complex refined at `stretch`, or nothing when it cannot be split there:
// fewer than 2 arcs (or all but one) run along the whole stretch, they are not
// consecutive around the node, the stretch is shorter than two edges or meets
// another node, other arcs pass through where the new nodes go, a patch has
// two corners at the node, or a patch beside the stretch has no free vertex
// to route a new arc through.
// \pre validate_complex(mesh, c) holds.
std::optional<Complex> split_at_branch(const mesh::TriMesh& mesh, const Complex& c, const MergedStretch& stretch);

}  // namespace ssq::complex

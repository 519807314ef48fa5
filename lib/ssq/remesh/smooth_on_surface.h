#pragma once
// Tangential smoothing of a quad mesh on the surface it was sampled from:
// repair of inverted corners and flipped faces, fitting onto features the
// grid steps over, then fairing of the angles.
//
// The grid samples of §5.3 are only as well placed as the parameterization:
// around a node whose patch corners open unevenly (a valence-3 node at
// 90°/90°/180°) the quads get straight or reflex corners, and where a fold
// of the charts comes through, flipped ones. Each sweep visits the vertices
// within 2 edges of a defective quad (an inverted corner or a flipped face,
// judged against the input's normal as ssq-quality judges them) in index
// order and tries, within the tangent plane and projected back onto the input
// surface: half, all and a quarter of the way to the mean of its edge
// neighbours, and half way to each neighbour (and the surface point nearest
// the mean itself, for vertices collapsed onto a spine tip). It takes the first move that
// lowers the defects of the quads around the vertex, or keeps them and leaves
// their worst scaled Jacobian at least 0.5 (or no worse than it was), unless
// a later one lowers them further. Sweeps stop when no defect is left or no
// vertex moved (the moves that keep the defects let vertices wander out of a
// stuck configuration, which can take tens of sweeps).
// Where single moves are stuck (each would worsen a quad before the next
// could mend it), each cluster of defective quads is smoothed as a whole:
// the vertices within 2, 4 or 8 edges of it step to their neighbours' mean,
// kept for the smallest region that leaves fewer defects; then the sweeps
// run again (up to 3 times).
// Before all that, long spokes: at an extraordinary vertex (a node of the
// complex) whose edges are over 1.5 times as long as the edges one ring out
// (a harmonic chart squeezes the surface round a node of high valence into
// its corner, and the grid's first ring lands far out), the vertices within
// 2, 3 or 4 edges of it are smoothed together likewise, kept for the smallest
// region that shortens its edges without adding a defect.
// Degenerate quads (a side collapsed, quality::kDegenerateSideRatio) count
// as defects too, and no move leaves a quad's shortest side below that
// fraction of its longest (fitting: 0.02, fairing: 0.25) unless it already
// was, nor lower then: angles and scaled Jacobians do not see a side
// collapsing, and fairing's angle energy drops by collapsing one.
// Connectivity is untouched: the mesh stays conforming, and extraordinary
// vertices stay at the complex's nodes.
#include <optional>

#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::remesh {

struct SmoothingResult {
  long moves = 0;           // vertex moves kept, over all sweeps
  long defects_before = 0;  // inverted corners (scaled Jacobian ≤ 0) + flipped faces + degenerate quads, as ssq-quality counts them, before ...
  long defects_after = 0;   // ... and after
};

// \pre quads: faces of 4 vertices lying on (or near) `surface`.
// Deterministic: the sweeps visit vertices in index order (only the first
// count of defects is shared out among `threads`).
SmoothingResult smooth_on_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps,
                                  int threads = 1, double step = 0.5);

// Fitting: where a quad, or an input vertex, edge midpoint or face centroid answering to it,
// lies further than 0.2 × the quad's mean edge length from the other surface
// (a horn tip or a crease the grid steps over, not the sagitta of sampling a
// smooth surface), each vertex of that quad (in block order, below) tries to move onto
// the furthest input point among its quads, or onto the surface half or a
// quarter of the way there, and makes the move that brings the furthest
// point or quad around it (both ways, as fairing measures them) nearest,
// provided that is nearer than before, it makes no new defect and it leaves
// no corner worse than min(before, scaled Jacobian 0.2): a vertex pulled
// onto a feature stands steeply over its neighbours. Later sweeps visit only
// the stray quads around a moved vertex; they stop when no vertex moves.
// A second pass of up to `sweeps` sweeps then allows the moved vertex's own
// corners down to min(before, 0.02), the others still to min(before, 0.2):
// what a vertex on the tip of a horn narrower than a quad needs.
// Connectivity is untouched.
struct FittingResult {
  long moves = 0;
  int sweeps = 0;  // over both passes
  double largest_before = 0;  // largest distance between the quads and the input, both ways, before ...
  double largest_after = 0;   // ... and after
};

// Block order: blocks of about 512 vertices grown along the edges, the
// vertices whose quads reach no other block visited first, a block per
// thread and each in index order, then likewise for the vertices left (three
// levels, then the rest in index order). Vertices of two blocks share no
// quad, so the result does not depend on the number of threads.
// \pre as smooth_on_surface. Deterministic, whatever `threads`.
FittingResult fit_to_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps, int threads = 1);

// Fairing: greedy descent of the corner-angle energy Σ (angle − 90°)² (the
// quantity whose mean ssq-quality reports as angle σ² when the mean angle is
// 90°) over every vertex, with the same tangent-plane moves, one towards
// (and half way to) the point that makes its quads parallelograms, and the
// Newton step of the energy around the vertex (and half of it: the only move
// that straightens a shear spread evenly over many quads, where every vertex
// is already at its neighbours' mean), in block order; later sweeps revisit
// only the vertices around a moved one. Of the moves that lower the energy
// around a vertex by more than 10⁻⁵ rad² per corner without a new defect or a
// corner worse than min(before, scaled Jacobian 0.5) — and, tried first, the
// lowest of them stretched 1.8 times (over-relaxation), if it also does — the
// lowest is made that keeps the quads close to the input both ways: no quad's edge midpoints, split
// diagonal midpoint or triangle centroids (split as ssq-quality splits them)
// further from the surface, and no input vertex, edge midpoint or face centroid (each
// answering to its nearest quad) further from the quads, than before or
// than 0.2 × the mean edge length at the vertex — the latter never beyond the
// furthest such distance before fairing, so the Hausdorff distance ssq-quality
// measures stays within sampling of what it was. Connectivity is untouched.
struct FairingResult {
  long moves = 0;
  int sweeps = 0;
  double angle_rms_before = 0;  // root mean square of (corner angle − 90°), degrees, before ...
  double angle_rms_after = 0;   // ... and after
};

// Fairing sweeps when none are asked for: 40 on up to 5,000 quads, then
// 200,000 / quads, at least 10. Fairing is a local descent and converges
// slowly (on the bunny's 19,728 quads the angle σ is 5.80° after 10 sweeps,
// 4.87° after 40), and its sweeps cost about the same from first to last, so
// small meshes get closer to convergence for the work 10 sweeps of 20,000
// quads take (spot: 1,872 quads, σ 7.42° → 6.71°, 0.6 → 1.5 s).
int default_fairing_sweeps(long quads);

// \pre as smooth_on_surface. Deterministic, whatever `threads`.
FairingResult fair_on_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps, int threads = 1);

// The three in order — repair, fitting, fairing — and then the least-squares
// offset off the surface, as ssq-remesh runs them on its grid and ssq-fair on
// any quad mesh, each step's outcome a line on stderr. A sweep count of 0
// skips its step.
struct FinishingOptions {
  int smooth_sweeps = 30;
  int fit_sweeps = 10;
  std::optional<int> fair_sweeps;  // default_fairing_sweeps(quads) when unset
  int threads = 0;                 // 0: all cores
  int offset_sweeps = 3;           // least-squares offset (offset_fit.h), after fairing
};

// \pre as smooth_on_surface. Deterministic, whatever `threads`.
void finish_on_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, const FinishingOptions& options);

}  // namespace ssq::remesh

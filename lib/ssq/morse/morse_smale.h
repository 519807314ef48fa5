#pragma once
// The primal Morse–Smale complex of a per-vertex scalar field (§4.1) with
// topological noise removal (§4.2), as a quadrangular base complex.
//
// Pipeline: discrete gradient by lower stars (discrete_gradient.h: simulation
// of simplicity, multi-saddles split) → combinatorial complex → greedy
// cancellation of saddle–extremum pairs joined by exactly one arc, by
// increasing persistence |f(saddle) − f(extremum)| / (max f − min f), up to the
// threshold → the chosen cancellations are applied to the gradient by V-path
// reversal, so the arcs of the simplified complex are again V-paths and hence
// embedded along mesh edges, merging but never crossing → cancellation of
// every valence-1 extremum (always possible; such a node would make a patch
// with a slit) → anti-cancellations for extrema of valence 2 (and, on
// request, splits of extrema of high valence) → those still
// of valence 2 cancelled with a saddle whatever their persistence, and the
// complex rebuilt, kept if that leaves fewer of them (two patches sharing two
// sides make a straight or inverted corner in any grid) → geometry, patches
// and vertex ownership.
//
// Geometry of the result (complex.h for the format). An arc touches nodes
// only at its ends, so nodes avoid the vertices other arcs pass through:
//  * a minimum is its vertex; a maximum (critical triangle) is the highest of
//    its vertices that no descending path crosses (else its highest vertex
//    free of other extrema); a saddle (critical edge) is its higher endpoint,
//    else its lower one, else a vertex opposite the edge, preferring one that
//    no other saddle's descending path passes through; simple saddles split
//    from one multi-saddle share its vertex;
//  * descending arcs are the V-paths along mesh edges; ascending arcs are dual
//    V-paths (triangle strips), written as the chain of strip vertices on the
//    strip's left seen going up (so arcs sharing triangles share edges in the
//    order of their strips), stepping to the right side past another node's
//    vertex, loops cut;
//  * patches are the faces of the arc graph, with merged arcs ordered as the
//    V-paths they are; vertex ownership follows complex.h (by corner regions,
//    then made constant on every set of vertices joined without crossing an arc).
#include <optional>
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::morse {

struct MorseSmaleOptions {
  // Fixed persistence threshold as a fraction of the range (0.002 = 0.2 %);
  // none: chosen automatically in [min_threshold, max_threshold] as the
  // smallest that leaves the fewest extrema of valence ≤ 2 (the paper's rule).
  std::optional<double> persistence;
  double min_threshold = 0.0005;
  double max_threshold = 0.005;
  // Cancel valence-1 extrema and anti-cancel the highest-valence neighbour
  // (valence ≥ 4) of each remaining extremum of valence 2 (§4.2, last
  // paragraph), in up to 8 rounds; cancel those left (up to 4 rebuilds).
  // Independently of this flag, a complex
  // without saddles (e.g. the height function of a sphere) always gets one
  // saddle by anti-cancellation, so that it has patches.
  bool fix_low_valence = true;
  // Split every extremum of at least this valence (≥ 6) in two by
  // anti-cancellation, parts of valence 4 or more, up to 8 rounds (0: never):
  // its sectors are narrow and its arcs tend to leave it merged, which
  // relaxation does not always part, leaving needle quads at the node. Off by
  // default: at eigenvector 32 of the shared meshes, split at 6, the remeshes
  // are valid on 14 of 18 complexes instead of 8, but the driver, which picks
  // among candidates, got a worse angle σ or distance on four meshes and lost
  // fertility's valid result.
  int split_valence = 0;
};

// \pre mesh closed and connected.
// \throw InputError when f has the wrong size or a non-finite value, or the mesh
//        has a boundary or several components; std::logic_error if an internal
//        invariant fails (a bug).
complex::Complex morse_smale_complex(const mesh::TriMesh& mesh, const std::vector<double>& f,
                                     const MorseSmaleOptions& options = {});

}  // namespace ssq::morse

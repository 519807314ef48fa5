#pragma once
// The arcs of a relaxed complex, read off its parameterization: each arc is
// the side of a patch's unit square, traced through the charts and snapped
// to a chain of mesh edges (§5.2.2 relocates nodes along these chains).
#include <vector>

#include "ssq/mesh/tri_mesh.h"
#include "ssq/param/atlas.h"
#include "ssq/param/chart_locator.h"

namespace ssq::param {

// Traces every arc's parametric boundary (the side of its left patch's square)
// over the mesh and snaps it to a chain of mesh edges between its nodes'
// vertices. Returns one path per arc.
std::vector<std::vector<int>> trace_arcs(const Atlas& atlas, const ChartLocator& locator);
// Arcs that snap onto one first edge at a node although the parameterization
// separates them (they leave it within one triangle's angle) get distinct
// first neighbours in their cyclic order, moving each as little as possible.
void separate_at_nodes(const Atlas& atlas, std::vector<std::vector<int>>& paths);
// Mesh edges used by more than one of the paths (merged paths).
int count_merged_edges(const mesh::TriMesh& mesh, const std::vector<std::vector<int>>& paths);

}  // namespace ssq::param

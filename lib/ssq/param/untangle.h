#pragma once
// Untangling of the charts of a relaxed parameterization. The harmonic
// system of Eqs. 6–7 is a convex-combination map only where every weight is
// positive and the patch boundaries are convex; around irregular nodes,
// along merged or crooked arcs and on slivers, triangles fold over their
// neighbours. A folded chart puts grid samples out of order.
//
// Each sweep visits the regular vertices of flipped triangles in index order
// and moves each, in its own chart (its neighbours brought in through the
// transitions), to the point furthest from every line on which a triangle
// of its fan degenerates (util::largest_inscribed_disc, within its
// neighbours' bounding box): inside the fan's kernel when that exists. A
// move is kept when it leaves fewer flipped triangles in the fan, or as many
// with a larger margin. Only vertices of folds move, so the rest of the
// parameterization stays harmonic. Sweeps stop when no triangle is flipped
// or no vertex moved.
#include "ssq/param/atlas.h"

namespace ssq::param {

struct UntangleResult {
  int flipped_before = 0;  // triangles with non-positive area in their frame, before ...
  int flipped_after = 0;   // ... and after
  long moves = 0;
  int sweeps = 0;
};

UntangleResult untangle_charts(Atlas& atlas, int max_sweeps = 20);

}  // namespace ssq::param

#pragma once
// Stretch-minimizing reweighting of the harmonic system (Yoshizawa, Belyaev
// and Seidel, "A fast and simple stretch-minimizing mesh parameterization",
// SMI 2004). A harmonic chart is nearly conformal, and a conformal map
// shrinks a protrusion (a head, an ear, a horn inside one patch)
// exponentially towards its middle: the grid of §5.3 then samples it with
// few, large quads. Dividing each weight w̄_ij by the stretch at v_j pulls the
// neighbours of a stretched vertex less towards it, so the charts open up
// where the surface is stretched, and the quads even out in size.
#include <vector>

#include "ssq/param/atlas.h"
#include "ssq/param/param_solver.h"

namespace ssq::param {

// L2 stretch of the map from the charts to the surface (Sander et al. 2001):
// per triangle sqrt((Γ² + γ²) / 2), Γ and γ the singular values of the
// Jacobian of (s, t) ↦ surface; per vertex the root mean square over its
// triangles weighted by their surface area. Flipped or degenerate triangles
// are left out (a vertex with none left has stretch 1), and a triangle's
// stretch is capped at 10 times the median triangle's.
struct Stretch {
  std::vector<double> vertex;  // per vertex
  double mean = 0;             // root mean square over all triangles, area-weighted
};
Stretch measure_stretch(const Atlas& atlas);

// w̄_ij / σ_j^exponent, normalised per vertex to sum to 1. Yoshizawa et al.
// divide by σ_j itself (exponent 1) for charts with a fixed convex boundary,
// where positive weights cannot fold them; charts glued by transitions along
// free sides can fold, and a smaller exponent is a shorter step.
EdgeWeights divide_by_stretch(const mesh::TriMesh& mesh, const EdgeWeights& weights, const std::vector<double>& stretch,
                              double exponent = 1);

}  // namespace ssq::param

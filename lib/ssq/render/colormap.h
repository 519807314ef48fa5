#pragma once
// The colours of the pictures: a diverging map for scalar fields, one tint per
// patch id, and the colours of critical-point types.
#include "ssq/render/image.h"

namespace ssq::render {

// Blue (t = 0) through near-white (t = 0.5) to red (t = 1), after ColorBrewer
// RdBu; t is clamped to [0, 1].
Color diverging(double t);

// A light, well-separated tint for patch (or chart) `id` ≥ 0: golden-ratio
// hue steps so that neighbouring ids differ. Grey for id < 0.
Color patch_tint(int id);

enum class NodeType { Minimum, Maximum, Saddle };
// Minimum blue, maximum red, saddle yellow-green.
Color node_color(NodeType type);

}  // namespace ssq::render

#pragma once
// A fingerprint of a polygon file as read, in the style of mesh::fingerprint,
// so that a quality report names exactly which quad mesh it measured.
#include <string>

#include "ssq/mesh/polygon_soup.h"

namespace ssq::quality {

// "fnv1a64:" followed by 16 hex digits: FNV-1a over the vertex and face
// counts, the IEEE-754 bits of every coordinate (−0 taken as +0), then for
// each face its vertex count followed by its vertex indices, all as 64-bit
// little-endian integers. A triangle soup therefore does not get the same
// value as mesh::fingerprint of the same triangles (that one omits arities).
std::string soup_fingerprint(const mesh::PolygonSoup& soup);

}  // namespace ssq::quality

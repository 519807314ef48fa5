#pragma once
// One 64-bit key per undirected edge of an indexed mesh, for hash maps of
// edges while the faces change (bisection, flips), where a TriMesh's
// half-edges would have to be rebuilt after every step.
#include <algorithm>
#include <cstdint>

namespace ssq::mesh {

inline std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

}  // namespace ssq::mesh

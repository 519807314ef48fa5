#pragma once
// A mesh fingerprint: a hash of connectivity and exact positions, written into
// every derived file so that a later stage can refuse a file made from another mesh.
#include <cstdint>
#include <string>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

// FNV-1a 64 over 64-bit little-endian words, the hash behind every
// fingerprint of the suite (meshes here, polygon files in ssq-quality).
class FingerprintHasher {
 public:
  void add_u64(std::uint64_t x);
  void add_coordinate(double x);  // IEEE-754 bits, −0 taken as +0
  std::string text() const;       // "fnv1a64:" followed by 16 hex digits

 private:
  std::uint64_t state_ = 1469598103934665603ull;
};

// "fnv1a64:" followed by 16 hex digits; FNV-1a over the vertex and face counts,
// the IEEE-754 bits of every coordinate and every face index, in order.
std::string fingerprint(const TriMesh& mesh);

// \throw InputError "<file>: made from mesh X, but the mesh given is Y" when they differ.
void require_same_mesh(const std::string& expected, const std::string& found_in_file, const std::string& file);

}  // namespace ssq::mesh

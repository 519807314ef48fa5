#include "ssq/mesh/fingerprint.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "ssq/util/errors.h"

namespace ssq::mesh {

void FingerprintHasher::add_u64(std::uint64_t x) {
  for (int i = 0; i < 8; ++i) {
    state_ ^= static_cast<unsigned char>(x >> (8 * i));
    state_ *= 1099511628211ull;
  }
}

void FingerprintHasher::add_coordinate(double x) {
  if (x == 0) x = 0;  // +0 and -0 are the same position
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  add_u64(bits);
}

std::string FingerprintHasher::text() const {
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(state_));
  return text;
}

std::string fingerprint(const TriMesh& mesh) {
  FingerprintHasher h;
  h.add_u64(static_cast<std::uint64_t>(mesh.num_vertices()));
  h.add_u64(static_cast<std::uint64_t>(mesh.num_faces()));
  for (int v = 0; v < mesh.num_vertices(); ++v)
    for (int c = 0; c < 3; ++c) h.add_coordinate(mesh.V()(v, c));
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) h.add_u64(static_cast<std::uint64_t>(mesh.F()(f, k)));
  return h.text();
}

void require_same_mesh(const std::string& expected, const std::string& found_in_file, const std::string& file) {
  if (expected != found_in_file)
    throw InputError(file + ": made from another mesh (fingerprint " + found_in_file + ", but the mesh given has " +
                     expected + ")");
}

}  // namespace ssq::mesh

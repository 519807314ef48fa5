#include "ssq/mesh/fingerprint.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "ssq/util/errors.h"

namespace ssq::mesh {
namespace {

struct Fnv1a64 {
  std::uint64_t state = 1469598103934665603ull;
  void add(const void* data, std::size_t n) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      state ^= bytes[i];
      state *= 1099511628211ull;
    }
  }
  void add_u64(std::uint64_t x) {  // little-endian, independent of the host
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(x >> (8 * i));
    add(b, 8);
  }
};

}  // namespace

std::string fingerprint(const TriMesh& mesh) {
  Fnv1a64 h;
  h.add_u64(static_cast<std::uint64_t>(mesh.num_vertices()));
  h.add_u64(static_cast<std::uint64_t>(mesh.num_faces()));
  for (int v = 0; v < mesh.num_vertices(); ++v)
    for (int c = 0; c < 3; ++c) {
      double x = mesh.V()(v, c);
      if (x == 0) x = 0;  // +0 and -0 are the same position
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h.add_u64(bits);
    }
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) h.add_u64(static_cast<std::uint64_t>(mesh.F()(f, k)));
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h.state));
  return text;
}

void require_same_mesh(const std::string& expected, const std::string& found_in_file, const std::string& file) {
  if (expected != found_in_file)
    throw InputError(file + ": made from another mesh (fingerprint " + found_in_file + ", but the mesh given has " +
                     expected + ")");
}

}  // namespace ssq::mesh

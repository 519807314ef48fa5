#include "ssq/quality/soup_fingerprint.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace ssq::quality {
namespace {

struct Fnv1a64 {
  std::uint64_t state = 1469598103934665603ull;
  void add_u64(std::uint64_t x) {  // little-endian, independent of the host
    for (int i = 0; i < 8; ++i) {
      state ^= static_cast<unsigned char>(x >> (8 * i));
      state *= 1099511628211ull;
    }
  }
};

}  // namespace

std::string soup_fingerprint(const mesh::PolygonSoup& soup) {
  Fnv1a64 h;
  h.add_u64(static_cast<std::uint64_t>(soup.V.rows()));
  h.add_u64(static_cast<std::uint64_t>(soup.faces.size()));
  for (Eigen::Index v = 0; v < soup.V.rows(); ++v)
    for (int c = 0; c < 3; ++c) {
      double x = soup.V(v, c);
      if (x == 0) x = 0;  // +0 and -0 are the same position
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h.add_u64(bits);
    }
  for (const auto& face : soup.faces) {
    h.add_u64(static_cast<std::uint64_t>(face.size()));
    for (int v : face) h.add_u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h.state));
  return text;
}

}  // namespace ssq::quality

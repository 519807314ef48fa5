#include "ssq/quality/soup_fingerprint.h"

#include "ssq/mesh/fingerprint.h"

namespace ssq::quality {

std::string soup_fingerprint(const mesh::PolygonSoup& soup) {
  mesh::FingerprintHasher h;
  h.add_u64(static_cast<std::uint64_t>(soup.V.rows()));
  h.add_u64(static_cast<std::uint64_t>(soup.faces.size()));
  for (Eigen::Index v = 0; v < soup.V.rows(); ++v)
    for (int c = 0; c < 3; ++c) h.add_coordinate(soup.V(v, c));
  for (const auto& face : soup.faces) {
    h.add_u64(static_cast<std::uint64_t>(face.size()));
    for (int v : face) h.add_u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
  }
  return h.text();
}

}  // namespace ssq::quality

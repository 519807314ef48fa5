#include "ssq/mesh/manifold_repair.h"

#include <map>

namespace ssq::mesh {

int remove_duplicate_faces(FaceList& faces) {
  // Per vertex set, its faces with their orientation relative to the sorted order (+1 or −1).
  std::map<std::array<int, 3>, std::vector<std::pair<std::size_t, int>>> sets;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    std::array<int, 3> sorted = faces[f];
    std::sort(sorted.begin(), sorted.end());
    // A rotation of the sorted triple has its orientation; a rotation of its reverse the other.
    const auto& t = faces[f];
    const bool same = (t[0] == sorted[0] && t[1] == sorted[1]) || (t[1] == sorted[0] && t[2] == sorted[1]) ||
                      (t[2] == sorted[0] && t[0] == sorted[1]);
    sets[sorted].emplace_back(f, same ? 1 : -1);
  }
  std::vector<char> dropped(faces.size(), 0);
  int count = 0;
  for (const auto& [vertices, copies] : sets) {
    if (copies.size() < 2) continue;
    int net = 0;
    for (const auto& copy : copies) net += copy.second;
    bool kept = false;
    for (const auto& [f, orientation] : copies) {
      if (!kept && net != 0 && orientation == (net > 0 ? 1 : -1)) {
        kept = true;
        continue;
      }
      dropped[f] = 1;
      ++count;
    }
  }
  if (count == 0) return 0;
  FaceList kept;
  kept.reserve(faces.size() - static_cast<std::size_t>(count));
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (!dropped[f]) kept.push_back(faces[f]);
  faces = std::move(kept);
  return count;
}

}  // namespace ssq::mesh

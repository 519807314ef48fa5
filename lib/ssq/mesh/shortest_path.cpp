#include "ssq/mesh/shortest_path.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

namespace ssq::mesh {

ShortestPaths::ShortestPaths(const TriMesh& mesh)
    : mesh_(mesh),
      distance_(mesh.num_vertices(), std::numeric_limits<double>::infinity()),
      previous_(mesh.num_vertices(), -1) {}

std::vector<int> ShortestPaths::find(const std::vector<int>& sources, int to, const std::vector<char>& allowed) {
  return find(sources, to, [&](int h) {
    const int u = mesh_.head(h);
    return allowed[u] ? (mesh_.position(u) - mesh_.position(mesh_.tail(h))).norm()
                      : std::numeric_limits<double>::infinity();
  });
}

std::vector<int> ShortestPaths::find(const std::vector<int>& sources, int to, const std::function<double(int h)>& length) {
  for (int v : touched_) {
    distance_[v] = std::numeric_limits<double>::infinity();
    previous_[v] = -1;
  }
  touched_.clear();
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int s : sources) {
    if (distance_[s] == 0) continue;
    distance_[s] = 0;
    touched_.push_back(s);
    queue.push({0, s});
  }
  bool reached = false;
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance_[v]) continue;
    if (v == to) {
      reached = true;
      break;
    }
    for (int h : mesh_.outgoing_halfedges(v)) {
      const int u = mesh_.head(h);
      const double du = d + length(h);
      if (!(du < std::numeric_limits<double>::infinity())) continue;
      if (du < distance_[u]) {
        if (distance_[u] == std::numeric_limits<double>::infinity()) touched_.push_back(u);
        distance_[u] = du;
        previous_[u] = v;
        queue.push({du, u});
      }
    }
  }
  if (!reached) return {};
  std::vector<int> path{to};
  while (previous_[path.back()] >= 0) path.push_back(previous_[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace ssq::mesh

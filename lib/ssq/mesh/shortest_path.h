#pragma once
// Shortest mesh-edge paths (Dijkstra by edge length) through a subset of the
// vertices, with buffers kept between queries so that many short searches on
// a large mesh cost only what they visit.
#include <functional>
#include <vector>

#include "ssq/mesh/tri_mesh.h"

namespace ssq::mesh {

class ShortestPaths {
 public:
  explicit ShortestPaths(const TriMesh& mesh);
  // The shortest path from any of `sources` to `to` that enters only vertices
  // v with allowed[v] != 0 (`to` included); from the source it starts at to
  // `to`. Empty when there is none.
  std::vector<int> find(const std::vector<int>& sources, int to, const std::vector<char>& allowed);
  // The same with a length per half-edge h (tail → head): infinite where the
  // path may not go.
  std::vector<int> find(const std::vector<int>& sources, int to, const std::function<double(int h)>& length);

 private:
  const TriMesh& mesh_;
  std::vector<double> distance_;
  std::vector<int> previous_;
  std::vector<int> touched_;
};

}  // namespace ssq::mesh

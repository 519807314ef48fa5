#pragma once
// Shared helpers for the unit tests.
#include <cstdlib>
#include <string>

#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::test {

// Path of a mesh in ../shared/meshes, or "" when the shared folder is absent
// (tests then skip that mesh).
inline std::string shared_mesh(const std::string& name) {
  std::string path = std::string(SSQ_SHARED_DIR) + "/meshes/" + name;
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return "";
  std::fclose(f);
  return path;
}

inline std::string test_data(const std::string& name) { return std::string(SSQ_TEST_DATA) + "/" + name; }

// A regular tetrahedron, outward oriented.
inline mesh::PolygonSoup tetrahedron_soup(double offset = 0) {
  mesh::PolygonSoup soup;
  soup.V.resize(4, 3);
  soup.V << 1, 1, 1, -1, -1, 1, -1, 1, -1, 1, -1, -1;
  soup.V.array() += offset;
  soup.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return soup;
}

}  // namespace ssq::test

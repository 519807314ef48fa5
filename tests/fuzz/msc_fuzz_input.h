#pragma once
// How fuzz_msc reads its input, shared with the unit test that replays the
// saved findings (tests/fuzz/corpus/msc/regression-*): byte 0 picks one of
// four small closed meshes, byte 1 the value scale; each further byte is one
// vertex value (few distinct values: plateaus and ties abound).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ssq/mesh/generate.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::fuzz {

struct MscInput {
  const mesh::TriMesh* mesh = nullptr;  // null: the input is too short to use
  std::vector<double> values;
};

inline MscInput decode_msc_input(const std::uint8_t* data, std::size_t size) {
  static const std::vector<mesh::TriMesh> meshes = {mesh::make_icosphere(1), mesh::make_torus(9, 6),
                                                    mesh::make_genus_surface(2, 2), mesh::make_icosphere(2)};
  MscInput input;
  if (size < 2) return input;
  input.mesh = &meshes[data[0] % meshes.size()];
  const double scale = 1.0 + data[1] % 7;
  input.values.assign(input.mesh->num_vertices(), 0.0);
  for (int v = 0; v < input.mesh->num_vertices(); ++v)
    if (2 + static_cast<std::size_t>(v) < size) input.values[v] = std::int8_t(data[2 + v]) / scale;
  return input;
}

}  // namespace ssq::fuzz

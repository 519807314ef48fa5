// libFuzzer target: any bytes through the mesh readers (OBJ, OFF, PLY, STL) and the mesh checks.
// Only ssq::InputError may come out; anything else (or a crash) is a finding.
#include <cstdint>
#include <string>

#include "ssq/io/mesh_io.h"
#include "ssq/mesh/prepare.h"
#include "ssq/util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (auto format : {ssq::io::MeshFormat::Auto, ssq::io::MeshFormat::Obj, ssq::io::MeshFormat::Off,
                      ssq::io::MeshFormat::Ply, ssq::io::MeshFormat::Stl}) {
    try {
      auto soup = ssq::io::parse_polygon_soup(bytes, "fuzz", format);
      ssq::mesh::PreparePolicy policy;
      policy.allow_boundary = true;
      policy.allow_components = true;
      auto mesh = ssq::mesh::prepare_mesh(soup, "fuzz", policy);
      (void)mesh.boundary_loops();
    } catch (const ssq::InputError&) {
    }
  }
  return 0;
}

// libFuzzer target: ssq-msc and ssq-dual on arbitrary scalar fields over small
// closed meshes. Byte 0 picks the mesh, byte 1 the value scale; each further
// byte is one vertex value (few distinct values: plateaus and ties abound).
// The complex must satisfy every invariant; anything thrown is a finding.
#include <cstdint>
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/mesh/generate.h"
#include "ssq/morse/morse_smale.h"

namespace {
const std::vector<ssq::mesh::TriMesh>& meshes() {
  static const std::vector<ssq::mesh::TriMesh> all = {
      ssq::mesh::make_icosphere(1), ssq::mesh::make_torus(9, 6), ssq::mesh::make_genus_surface(2, 2),
      ssq::mesh::make_icosphere(2)};
  return all;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const ssq::mesh::TriMesh& mesh = meshes()[data[0] % meshes().size()];
  const double scale = 1.0 + data[1] % 7;
  std::vector<double> f(mesh.num_vertices(), 0.0);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    f[v] = 2 + static_cast<std::size_t>(v) < size ? std::int8_t(data[2 + v]) / scale : 0.0;
  const ssq::complex::Complex primal = ssq::morse::morse_smale_complex(mesh, f);
  ssq::complex::validate_complex(mesh, primal, "fuzz primal");
  const ssq::complex::Complex dual = ssq::complex::quasi_dual_complex(mesh, primal);
  ssq::complex::validate_complex(mesh, dual, "fuzz dual");
  return 0;
}

#include "ssq/render/field_ply.h"

#include <algorithm>

#include "ssq/io/mesh_io.h"
#include "ssq/render/colormap.h"
#include "ssq/render/image.h"

namespace ssq::render {

std::string format_field_ply(const mesh::TriMesh& mesh, const Eigen::VectorXd& values) {
  io::MeshAttributes attributes;
  const double extent = std::max(values.cwiseAbs().maxCoeff(), 1e-300);
  for (Eigen::Index v = 0; v < values.size(); ++v) {
    attributes.vertex_scalar.push_back(values(v));
    const Color c = diverging(0.5 + 0.5 * values(v) / extent);
    attributes.vertex_color.push_back({to_byte(c.r), to_byte(c.g), to_byte(c.b)});
  }
  return io::format_ply(io::to_soup(mesh), attributes);
}

}  // namespace ssq::render

#include "ssq/complex/inspect.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "ssq/io/file.h"
#include "ssq/util/errors.h"

namespace ssq::complex {

std::string format_stats(const Complex& c) {
  std::ostringstream out;
  const CriticalCounts n = c.counts();
  out << to_string(c.kind) << " complex: " << c.nodes.size() << " nodes (" << n.min << " min, " << n.max << " max, "
      << n.saddle << " saddle), " << c.arcs.size() << " arcs, " << c.patches.size() << " patches\n";
  std::map<int, int> histogram;
  const std::vector<int> valence = c.node_valences();
  for (std::size_t i = 0; i < c.nodes.size(); ++i)
    if (c.nodes[i].type != NodeType::Saddle) ++histogram[valence[i]];
  out << "extremum valences:";
  for (auto [v, count] : histogram) out << " " << v << ":" << count;
  out << "\n";
  const Simplification& s = c.simplification;
  char threshold[64];
  std::snprintf(threshold, sizeof threshold, "%.4g%%", 100 * s.threshold);
  out << "persistence threshold " << threshold << (s.automatic ? " (automatic)" : " (fixed)") << ", "
      << s.cancellations << " cancellations, " << s.anticancellations << " anti-cancellations\n";
  out << "critical points before: " << s.before.min << " min, " << s.before.max << " max, " << s.before.saddle
      << " saddle; after: " << s.after.min << " min, " << s.after.max << " max, " << s.after.saddle << " saddle\n";
  out << "extrema of valence <= 2: " << s.low_valence_before << " before, " << s.low_valence_after << " after\n";
  return out.str();
}

std::string format_arcs_obj(const mesh::TriMesh& mesh, const Complex& c) {
  std::ostringstream out;
  out.precision(17);
  out << "# " << to_string(c.kind) << " complex: " << c.arcs.size() << " arcs as polylines\n";
  for (int v = 0; v < mesh.num_vertices(); ++v)
    out << "v " << mesh.V()(v, 0) << " " << mesh.V()(v, 1) << " " << mesh.V()(v, 2) << "\n";
  for (const Arc& a : c.arcs) {
    out << "l";
    for (int v : a.path) out << " " << v + 1;
    out << "\n";
  }
  return out.str();
}

io::MeshAttributes patch_attributes(const mesh::TriMesh& mesh, const Complex& c) {
  io::MeshAttributes attributes;
  attributes.vertex_color.resize(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const int p = c.vertex_patch[v];
    if (p < 0) {
      attributes.vertex_color[v] = {0, 0, 0};
      continue;
    }
    // Golden-ratio hues keep neighbouring patch ids apart.
    const double hue = std::fmod(p * 0.6180339887498949, 1.0) * 6;
    const int sector = static_cast<int>(hue);
    const double x = hue - sector;
    double r = 0, g = 0, b = 0;
    switch (sector) {
      case 0: r = 1, g = x; break;
      case 1: r = 1 - x, g = 1; break;
      case 2: g = 1, b = x; break;
      case 3: g = 1 - x, b = 1; break;
      case 4: r = x, b = 1; break;
      default: r = 1, b = 1 - x; break;
    }
    auto channel = [](double value) { return static_cast<unsigned char>(40 + 200 * value); };
    attributes.vertex_color[v] = {channel(r), channel(g), channel(b)};
  }
  attributes.face_label.resize(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    int label = -1, votes = 0;
    for (int k = 0; k < 3 && votes < 2; ++k) {
      const int p = c.vertex_patch[mesh.F()(f, k)];
      if (p < 0) continue;
      int count = 0;
      for (int j = 0; j < 3; ++j) count += c.vertex_patch[mesh.F()(f, j)] == p;
      if (count > votes) label = p, votes = count;
    }
    attributes.face_label[f] = label;
  }
  return attributes;
}

void export_complex(const std::string& path, const mesh::TriMesh& mesh, const Complex& c) {
  auto ends_with = [&](const std::string& suffix) {
    return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".obj")) io::write_file_atomically(path, format_arcs_obj(mesh, c));
  else if (ends_with(".ply")) io::write_mesh(path, io::to_soup(mesh), patch_attributes(mesh, c), io::MeshFormat::Ply);
  else throw UsageError("--export " + path + ": the name must end in .obj (arc polylines) or .ply (mesh coloured by patch)");
}

}  // namespace ssq::complex

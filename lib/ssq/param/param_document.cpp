#include "ssq/param/param_document.h"

#include "ssq/io/file.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/util/errors.h"

namespace ssq::param {
namespace {

io::Json distortion_json(const Distortion& d) {
  return {{"measure", "area-weighted mean over triangles of s1/s2 + s2/s1 (singular values of the chart map), "
                      "flipped or degenerate triangles and larger values counted as 100; 2 is conformal"},
          {"mean", d.mean},
          {"max", d.max},
          {"flipped_triangles", d.flipped}};
}

}  // namespace

io::Json to_json(const mesh::TriMesh& mesh, const RelaxResult& result, const io::Json& header, const io::Json& source) {
  const Atlas& atlas = *result.atlas;
  io::Json doc = header;
  doc["mesh_fingerprint"] = mesh::fingerprint(mesh);
  doc["mesh_vertices"] = mesh.num_vertices();
  doc["mesh_faces"] = mesh.num_faces();
  doc["source"] = source;
  io::Json c = complex::to_json(result.relaxed, io::Json::object());
  c["mesh_fingerprint"] = mesh::fingerprint(mesh);
  c["mesh_vertices"] = mesh.num_vertices();
  doc["complex"] = std::move(c);
  doc["vertex_patch"] = atlas.vertex_patches();
  io::Json uv = io::Json::array();
  for (int v = 0; v < mesh.num_vertices(); ++v) uv.push_back({atlas.uv(v).x(), atlas.uv(v).y()});
  doc["uv"] = std::move(uv);
  const FaceCharts charts = face_charts(atlas);
  doc["face_patch"] = charts.face_patch;
  io::Json face_uv = io::Json::array();
  for (const auto& q : charts.face_uv) face_uv.push_back({q[0].x(), q[0].y(), q[1].x(), q[1].y(), q[2].x(), q[2].y()});
  doc["face_uv"] = std::move(face_uv);
  io::Json transitions = io::Json::array();
  for (int p = 0; p < atlas.num_patches(); ++p)
    for (int k = 0; k < 4; ++k) {
      const PatchSide& s = atlas.side(p, k);
      transitions.push_back({{"patch", p},
                             {"side", k},
                             {"arc", result.relaxed.patches[p].arcs[k]},
                             {"forward", s.forward},
                             {"neighbour", s.neighbour},
                             {"neighbour_side", s.neighbour_side},
                             {"rotation", s.to_this.rotation},
                             {"translation", {s.to_this.translation.x(), s.to_this.translation.y()}}});
    }
  doc["transitions"] = std::move(transitions);
  io::Json iterations = io::Json::array();
  for (const IterationRecord& r : result.iterations)
    iterations.push_back({{"iteration", r.iteration},
                          {"distortion", r.distortion.mean},
                          {"flipped_triangles", r.distortion.flipped},
                          {"swaps", r.swaps},
                          {"relocations", r.relocations},
                          {"refinements", r.refinements},
                          {"merged_edges", r.merged_edges},
                          {"reused_symbolic", r.reused_symbolic}});
  doc["iterations"] = std::move(iterations);
  doc["distortion"] = distortion_json(result.distortion);
  doc["relaxed_distortion"] = distortion_json(result.relaxed_distortion);
  doc["parametric_distortion"] = result.distortion.mean;
  doc["converged"] = result.converged;
  doc["merged_edges"] = result.merged_edges;
  doc["mean_value_vertices"] = result.mean_value_vertices;
  doc["unknowns"] = result.unknowns;
  doc["chart_defects"] = result.chart_defects;
  doc["stretch"] = {
      {"rounds", result.stretch_rounds}, {"before", result.stretch_before}, {"after", result.stretch_after}};
  return doc;
}

ParamDocument read_param(const std::string& path, const mesh::TriMesh& mesh) {
  const std::string name = io::display_name(path);
  const io::Json doc = io::read_document(path, "param");
  mesh::require_same_mesh(mesh::fingerprint(mesh), doc.at("mesh_fingerprint").get<std::string>(), name);
  ParamDocument out;
  try {
    io::Json c = doc.at("complex");
    out.complex = complex::from_json(c, name);
    out.vertex_patch = doc.at("vertex_patch").get<std::vector<int>>();
    for (const auto& x : doc.at("uv")) out.uv.emplace_back(x[0].get<double>(), x[1].get<double>());
    out.charts.face_patch = doc.at("face_patch").get<std::vector<int>>();
    for (const auto& q : doc.at("face_uv"))
      out.charts.face_uv.push_back({Eigen::Vector2d(q[0].get<double>(), q[1].get<double>()),
                                    Eigen::Vector2d(q[2].get<double>(), q[3].get<double>()),
                                    Eigen::Vector2d(q[4].get<double>(), q[5].get<double>())});
    const int num_patches = static_cast<int>(out.complex.patches.size());
    out.sides.assign(4 * num_patches, {});
    out.side_forward.assign(4 * num_patches, 0);
    std::vector<char> seen(4 * num_patches, 0);
    for (const auto& t : doc.at("transitions")) {
      const int p = t.at("patch").get<int>(), k = t.at("side").get<int>();
      if (p < 0 || p >= num_patches || k < 0 || k > 3) throw InputError(name + ": transition of a missing patch side");
      const int i = 4 * p + k;
      seen[i] = 1;
      out.sides[i].neighbour = t.at("neighbour").get<int>();
      out.sides[i].to_this.rotation = t.at("rotation").get<int>();
      out.sides[i].to_this.translation = {t.at("translation")[0].get<double>(), t.at("translation")[1].get<double>()};
      out.side_forward[i] = t.at("forward").get<bool>();
      if (out.sides[i].neighbour < 0 || out.sides[i].neighbour >= num_patches)
        throw InputError(name + ": patch " + std::to_string(p) + " side " + std::to_string(k) +
                         " names a missing neighbour");
    }
    for (int i = 0; i < 4 * num_patches; ++i)
      if (!seen[i]) throw InputError(name + ": no transition for side " + std::to_string(i % 4) + " of patch " +
                                     std::to_string(i / 4));
    out.distortion = doc.at("distortion").at("mean").get<double>();
    out.flipped = doc.at("distortion").at("flipped_triangles").get<int>();
  } catch (const io::Json::exception& e) {
    throw InputError(name + ": not a parameterization document (" + e.what() + ")");
  }
  const auto nv = static_cast<std::size_t>(mesh.num_vertices()), nf = static_cast<std::size_t>(mesh.num_faces());
  if (out.vertex_patch.size() != nv || out.uv.size() != nv)
    throw InputError(name + ": vertex_patch and uv need one entry per mesh vertex (" + std::to_string(nv) + ")");
  if (out.charts.face_patch.size() != nf || out.charts.face_uv.size() != nf)
    throw InputError(name + ": face_patch and face_uv need one entry per mesh face (" + std::to_string(nf) + ")");
  const int num_patches = static_cast<int>(out.complex.patches.size());
  for (int p : out.charts.face_patch)
    if (p < 0 || p >= num_patches) throw InputError(name + ": face_patch names a missing patch " + std::to_string(p));
  for (const auto& patch : out.complex.patches)
    for (int k = 0; k < 4; ++k) {
      if (patch.nodes[k] < 0 || patch.nodes[k] >= static_cast<int>(out.complex.nodes.size()) || patch.arcs[k] < 0 ||
          patch.arcs[k] >= static_cast<int>(out.complex.arcs.size()))
        throw InputError(name + ": a patch names a missing node or arc");
    }
  for (const auto& n : out.complex.nodes)
    if (n.vertex < 0 || n.vertex >= mesh.num_vertices()) throw InputError(name + ": a node names a missing vertex");
  return out;
}

}  // namespace ssq::param

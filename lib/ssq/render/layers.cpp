#include "ssq/render/layers.h"

#include <algorithm>
#include <cmath>

#include "ssq/io/file.h"
#include "ssq/io/text_format.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/spectral/eigen_file.h"
#include "ssq/util/errors.h"

namespace ssq::render {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
  throw InputError(source + ": " + problem);
}

int vertex_index(const io::Json& value, const std::string& source, const std::string& where, int num_vertices) {
  if (!value.is_number_integer()) fail(source, where + " is not an integer vertex index");
  long long v = value.get<long long>();
  if (v < 0 || v >= num_vertices)
    fail(source, where + " = " + std::to_string(v) + " is not a vertex of the mesh (it has " +
                     std::to_string(num_vertices) + ")");
  return static_cast<int>(v);
}

std::vector<int> read_vertex_patch(const io::Json& array, const std::string& source, const std::string& where,
                                   int num_vertices) {
  if (!array.is_array() || static_cast<int>(array.size()) != num_vertices)
    fail(source, where + " must list one patch per mesh vertex (" + std::to_string(num_vertices) + ")");
  std::vector<int> patch(num_vertices);
  for (int v = 0; v < num_vertices; ++v) {
    if (!array[v].is_number_integer()) fail(source, where + "[" + std::to_string(v) + "] is not an integer");
    patch[v] = std::max(-1, array[v].get<int>());
  }
  return patch;
}

void check_fingerprint(const io::Json& document, const std::string& source, const std::string& fingerprint,
                       bool required) {
  auto it = document.find("mesh_fingerprint");
  if (it == document.end() || !it->is_string()) {
    if (required) fail(source, "has no mesh_fingerprint");
    return;
  }
  mesh::require_same_mesh(fingerprint, it->get<std::string>(), source);
}

// The object holding both "vertex_patch" and "uv": the document itself or one of its members.
const io::Json* find_chart_table(const io::Json& document) {
  auto holds = [](const io::Json& j) { return j.is_object() && j.contains("vertex_patch") && j.contains("uv"); };
  if (holds(document)) return &document;
  for (const auto& [key, member] : document.items())
    if (holds(member)) return &member;
  return nullptr;
}

}  // namespace

void fit_scalar_range(ScalarLayer& layer, bool symmetric) {
  if (layer.value.empty()) return;
  auto [lo, hi] = std::minmax_element(layer.value.begin(), layer.value.end());
  if (symmetric) {
    double m = std::max(std::abs(*lo), std::abs(*hi));
    if (m == 0) m = 1;
    layer.low = -m;
    layer.high = m;
  } else {
    layer.low = *lo;
    layer.high = *hi;
    if (!(layer.high > layer.low)) {
      layer.low -= 0.5;
      layer.high += 0.5;
    }
  }
}

ScalarSource read_scalar_source(const std::string& path, int vector, const std::function<std::string()>& fingerprint,
                                std::size_t file_vertices) {
  const std::string source = io::display_name(path);
  const std::string bytes = io::read_file(path);
  ScalarSource result;
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  result.eigen_file = first != std::string::npos && bytes[first] == '{';
  if (result.eigen_file) {
    if (vector < 0) throw UsageError(source + " is an eigen file: choose a column with --vector");
    const spectral::EigenFile eigs = spectral::parse_eigen_file(bytes, source);
    const Eigen::VectorXd column = spectral::eigenvector(eigs, vector, fingerprint(), source);
    result.values.assign(column.data(), column.data() + column.size());
    return result;
  }
  if (vector >= 0) throw UsageError("--vector needs an eigen file, but " + source + " is a value list");
  io::TextScanner in(bytes, source);
  while (!in.at_end()) {
    if (result.values.size() == file_vertices)
      in.fail("more than the " + std::to_string(file_vertices) + " values expected (one per vertex)");
    const double x = in.real("scalar value");
    if (!std::isfinite(x)) in.fail("non-finite value");
    result.values.push_back(x);
  }
  if (result.values.size() != file_vertices)
    fail(source, std::to_string(result.values.size()) + " values, but the mesh has " + std::to_string(file_vertices) +
                     " vertices");
  return result;
}

ComplexLayer complex_layer_from_document(const io::Json& document, const std::string& source,
                                         const std::string& fingerprint, int num_vertices) {
  check_fingerprint(document, source, fingerprint, true);
  ComplexLayer layer;
  const io::Json& nodes = document.at("nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    std::string where = "nodes[" + std::to_string(i) + "]";
    int v = vertex_index(nodes[i].at("vertex"), source, where + ".vertex", num_vertices);
    std::string type = nodes[i].at("type").get<std::string>();
    NodeType t = type == "min" ? NodeType::Minimum : type == "max" ? NodeType::Maximum : NodeType::Saddle;
    if (type != "min" && type != "max" && type != "saddle") fail(source, where + ".type '" + type + "' is unknown");
    layer.nodes.push_back({v, t});
  }
  const io::Json& arcs = document.at("arcs");
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    std::string where = "arcs[" + std::to_string(a) + "]";
    std::vector<int> path;
    const io::Json& p = arcs[a].at("path");
    for (std::size_t k = 0; k < p.size(); ++k)
      path.push_back(vertex_index(p[k], source, where + ".path[" + std::to_string(k) + "]", num_vertices));
    const io::Json& ends = arcs[a].at("nodes");
    for (int e = 0; e < 2; ++e) {
      long long n = ends.at(e).get<long long>();
      if (n < 0 || n >= static_cast<long long>(layer.nodes.size()))
        fail(source, where + ".nodes[" + std::to_string(e) + "] = " + std::to_string(n) + " is not a node");
      int expected = e == 0 ? path.front() : path.back();
      if (path.empty() || layer.nodes[n].vertex != expected)
        fail(source, where + " path does not " + (e == 0 ? "start" : "end") + " at node " + std::to_string(n));
    }
    layer.arc_paths.push_back(std::move(path));
  }
  if (document.contains("vertex_patch"))
    layer.vertex_patch = read_vertex_patch(document.at("vertex_patch"), source, "vertex_patch", num_vertices);
  else
    layer.vertex_patch.assign(num_vertices, -1);
  return layer;
}

ComplexLayer read_complex_layer(const std::string& path, const std::string& fingerprint, int num_vertices) {
  const std::string source = io::display_name(path);
  const std::string bytes = io::read_file(path);
  // An ssq-param document carries the relaxed complex as its member "complex".
  const io::Json peek = io::Json::parse(bytes, nullptr, false);
  const bool param = peek.is_object() && peek.value("format", "") == "ssq-param";
  const io::Json document = io::parse_document(bytes, source, param ? "param" : "complex");
  try {
    return complex_layer_from_document(param ? document.at("complex") : document, source, fingerprint, num_vertices);
  } catch (const io::Json::exception& e) {  // a shape the schema let through but we cannot use
    fail(source, e.what());
  }
}

ParamLayer param_layer_from_document(const io::Json& document, const std::string& source,
                                     const std::string& fingerprint, int num_vertices, int num_triangles) {
  if (!document.is_object()) fail(source, "is not a JSON object");
  check_fingerprint(document, source, fingerprint, false);
  const io::Json* table = find_chart_table(document);
  if (!table) fail(source, "holds no per-vertex chart coordinates (\"vertex_patch\" and \"uv\")");
  ParamLayer layer;
  layer.vertex_patch = read_vertex_patch(table->at("vertex_patch"), source, "vertex_patch", num_vertices);
  const io::Json& uv = table->at("uv");
  if (!uv.is_array() || static_cast<int>(uv.size()) != num_vertices)
    fail(source, "uv must list one [s, t] per mesh vertex (" + std::to_string(num_vertices) + ")");
  layer.uv.assign(num_vertices, {0, 0});
  for (int v = 0; v < num_vertices; ++v) {
    const io::Json& st = uv[v];
    if (st.is_null()) {
      layer.vertex_patch[v] = -1;
      continue;
    }
    if (!st.is_array() || st.size() != 2 || !st[0].is_number() || !st[1].is_number())
      fail(source, "uv[" + std::to_string(v) + "] is not [s, t]");
    layer.uv[v] = {st[0].get<double>(), st[1].get<double>()};
    if (!std::isfinite(layer.uv[v][0]) || !std::isfinite(layer.uv[v][1]))
      fail(source, "uv[" + std::to_string(v) + "] is not finite");
  }
  auto face_patch = table->find("face_patch");
  auto face_uv = table->find("face_uv");
  if (face_patch == table->end() || face_uv == table->end()) return layer;
  if (!face_patch->is_array() || !face_uv->is_array() || static_cast<int>(face_patch->size()) != num_triangles ||
      static_cast<int>(face_uv->size()) != num_triangles)
    fail(source, "face_patch and face_uv must list one entry per mesh triangle (" + std::to_string(num_triangles) + ")");
  layer.face_chart.resize(num_triangles);
  layer.face_uv.resize(num_triangles);
  for (int f = 0; f < num_triangles; ++f) {
    const io::Json& chart = (*face_patch)[f];
    const io::Json& corners = (*face_uv)[f];
    if (!chart.is_number_integer() || chart.get<int>() < 0)
      fail(source, "face_patch[" + std::to_string(f) + "] is not a patch id");
    if (!corners.is_array() || corners.size() != 6)
      fail(source, "face_uv[" + std::to_string(f) + "] is not six numbers");
    layer.face_chart[f] = chart.get<int>();
    for (int k = 0; k < 6; ++k) {
      if (!corners[k].is_number()) fail(source, "face_uv[" + std::to_string(f) + "] is not six numbers");
      layer.face_uv[f][k] = corners[k].get<double>();
      if (!std::isfinite(layer.face_uv[f][k])) fail(source, "face_uv[" + std::to_string(f) + "] is not finite");
    }
  }
  return layer;
}

ParamLayer read_param_layer(const std::string& path, const std::string& fingerprint, int num_vertices,
                            int num_triangles) {
  std::string source = io::display_name(path);
  io::Json document;
  try {
    document = io::Json::parse(io::read_file(path));
  } catch (const io::Json::parse_error& e) {
    fail(source, std::string("not JSON: ") + e.what());
  }
  return param_layer_from_document(document, source, fingerprint, num_vertices, num_triangles);
}

}  // namespace ssq::render

#include "ssq/io/mesh_io.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>

#include "ssq/io/file.h"
#include "ssq/io/text_format.h"
#include "ssq/util/errors.h"

namespace ssq::io {
namespace {

using mesh::PolygonSoup;

[[noreturn]] void malformed(const std::string& source, const std::string& what) {
  throw InputError(source + ": " + what);
}

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

// A binary STL is an 80-byte header, a triangle count and 50 bytes per triangle.
// \pre bytes.size() >= 84.
std::uint32_t binary_stl_count(const std::string& bytes) {
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  return count;
}
std::uint64_t binary_stl_size(std::uint32_t count) { return 84 + 50 * static_cast<std::uint64_t>(count); }
bool is_binary_stl(const std::string& bytes) {
  return bytes.size() >= 84 && bytes.size() == binary_stl_size(binary_stl_count(bytes));
}

MeshFormat sniff(const std::string& bytes, const std::string& path) {
  if (ends_with(path, ".obj")) return MeshFormat::Obj;
  if (ends_with(path, ".off")) return MeshFormat::Off;
  if (ends_with(path, ".ply")) return MeshFormat::Ply;
  if (ends_with(path, ".stl")) return MeshFormat::Stl;
  // Before "solid": many binary STL headers begin with that word too.
  if (is_binary_stl(bytes)) return MeshFormat::Stl;
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  if (bytes.compare(i, 4, "ply\n") == 0 || bytes.compare(i, 5, "ply\r\n") == 0) return MeshFormat::Ply;
  if (bytes.compare(i, 3, "OFF") == 0 || bytes.compare(i, 4, "COFF") == 0 || bytes.compare(i, 4, "NOFF") == 0)
    return MeshFormat::Off;
  if (bytes.compare(i, 5, "solid") == 0) return MeshFormat::Stl;
  // OBJ has no magic; accept it when the first statement looks like one.
  std::size_t end = bytes.find('\n', i);
  std::string first = bytes.substr(i, end == std::string::npos ? std::string::npos : end - i);
  for (const char* key : {"v ", "vt ", "vn ", "f ", "o ", "g ", "#", "mtllib", "s ", "usemtl"})
    if (first.compare(0, std::strlen(key), key) == 0) return MeshFormat::Obj;
  malformed(path, "cannot tell the mesh format (expected OBJ, OFF, PLY or STL; use --format)");
}

// ---- OBJ ------------------------------------------------------------------
// tinyobjloader's number parser is not correctly rounded, so positions would
// differ from the file's text in the last bits (and a written OBJ would not
// read back exactly). Re-read the "v" lines with std::from_chars; if they
// cannot be matched one-to-one with tinyobjloader's vertices, keep its values.
void reread_obj_positions(const std::string& bytes, mesh::Vertices& V) {
  mesh::Vertices exact(V.rows(), 3);
  int count = 0;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    std::size_t p = pos;
    while (p < end && (bytes[p] == ' ' || bytes[p] == '\t')) ++p;
    if (p + 1 < end && bytes[p] == 'v' && (bytes[p + 1] == ' ' || bytes[p + 1] == '\t')) {
      if (count >= V.rows()) return;
      p += 2;
      for (int c = 0; c < 3; ++c) {
        while (p < end && (bytes[p] == ' ' || bytes[p] == '\t')) ++p;
        if (p < end && bytes[p] == '+') ++p;
        double x;
        auto result = std::from_chars(bytes.data() + p, bytes.data() + end, x);
        if (result.ec != std::errc()) return;
        exact(count, c) = x;
        p = static_cast<std::size_t>(result.ptr - bytes.data());
      }
      ++count;
    }
    pos = end + 1;
  }
  if (count == V.rows()) V = exact;
}

PolygonSoup parse_obj(const std::string& bytes, const std::string& source) {
  for (unsigned char c : bytes.substr(0, 4096))
    if (c == 0) malformed(source, "binary data where OBJ text was expected");
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(bytes, "", config)) {
    std::string why = reader.Error();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    std::replace(why.begin(), why.end(), '\n', ' ');
    malformed(source, "malformed OBJ: " + why);
  }
  const auto& attrib = reader.GetAttrib();
  PolygonSoup soup;
  const int nv = static_cast<int>(attrib.vertices.size() / 3);
  soup.V.resize(nv, 3);
  for (int v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) soup.V(v, c) = attrib.vertices[3 * v + c];
  reread_obj_positions(bytes, soup.V);
  for (const auto& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const int arity = shape.mesh.num_face_vertices[f];
      std::vector<int> face(arity);
      for (int k = 0; k < arity; ++k) face[k] = shape.mesh.indices[offset + k].vertex_index;
      offset += arity;
      soup.faces.push_back(std::move(face));
    }
  }
  return soup;
}

// ---- OFF ------------------------------------------------------------------
PolygonSoup parse_off(const std::string& bytes, const std::string& source) {
  TextScanner in(bytes, source);
  std::string magic = in.word();
  bool has_colour = false;
  if (magic == "COFF") has_colour = true;
  else if (magic != "OFF" && magic != "NOFF") in.fail("not an OFF file (header '" + magic.substr(0, 20) + "')");
  // NOFF carries a normal per vertex; COFF a colour. Either way the extra
  // numbers sit on the vertex line, which we read as a whole.
  const long long nv = in.integer("vertex count"), nf = in.integer("face count");
  in.integer("edge count");
  // Each vertex needs at least 6 bytes and each face 8: refuse counts the file cannot hold.
  if (nv < 0 || nf < 0 || nv > static_cast<long long>(bytes.size() / 6) ||
      nf > static_cast<long long>(bytes.size() / 8))
    in.fail("header counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
            " faces) do not fit a file of " + std::to_string(bytes.size()) + " bytes");
  PolygonSoup soup;
  soup.V.resize(nv, 3);
  const bool extra_per_vertex = has_colour || magic == "NOFF";
  for (long long v = 0; v < nv; ++v) {
    for (int c = 0; c < 3; ++c) soup.V(v, c) = in.real("vertex coordinate");
    if (extra_per_vertex) in.skip_line();
  }
  soup.faces.reserve(nf);
  for (long long f = 0; f < nf; ++f) {
    const long long arity = in.integer("face size");
    if (arity < 3 || arity > 1000) in.fail("face " + std::to_string(f) + " has " + std::to_string(arity) + " vertices");
    std::vector<int> face(arity);
    for (auto& index : face) index = static_cast<int>(in.integer("face index", -1, (1ll << 31) - 1));
    in.skip_line();  // optional face colour
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

// ---- STL ------------------------------------------------------------------
// STL stores every triangle's corners apart: corners at exactly the same
// position are one vertex (an exporter writes a shared vertex's floats the same
// way each time), numbered in order of first appearance.
class CornerWelder {
 public:
  explicit CornerWelder(const std::string& source) : source_(source) {}
  // \throw InputError for a non-finite position (which no order could weld).
  int vertex(const Eigen::Vector3d& p, std::size_t facet) {
    if (!p.allFinite()) malformed(source_, "facet " + std::to_string(facet) + " has a non-finite coordinate");
    const auto [it, added] = index_.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(positions_.size()));
    if (added) positions_.push_back(p);
    return it->second;
  }
  mesh::Vertices positions() const {
    mesh::Vertices V(static_cast<long>(positions_.size()), 3);
    for (std::size_t v = 0; v < positions_.size(); ++v) V.row(static_cast<long>(v)) = positions_[v].transpose();
    return V;
  }

 private:
  const std::string& source_;
  std::map<std::array<double, 3>, int> index_;
  std::vector<Eigen::Vector3d> positions_;
};

PolygonSoup parse_binary_stl(const std::string& bytes, const std::string& source) {
  const std::uint32_t count = binary_stl_count(bytes);
  CornerWelder welder(source);
  PolygonSoup soup;
  soup.faces.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + 84 + 50 * static_cast<std::size_t>(t);
    std::vector<int> face(3);
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, record + 12 * (k + 1), 12);  // after the facet normal, which we recompute
      face[k] = welder.vertex(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]), t);
    }
    soup.faces.push_back(std::move(face));
  }
  soup.V = welder.positions();
  return soup;
}

PolygonSoup parse_ascii_stl(const std::string& bytes, const std::string& source) {
  TextScanner in(bytes, source, 0);
  if (in.word() != "solid") in.fail("not an STL file (no 'solid' at the start, and not the size of a binary one)");
  in.skip_line();  // the solid's name
  CornerWelder welder(source);
  PolygonSoup soup;
  std::vector<int> face;
  bool in_facet = false, ended = false;
  for (std::string key = in.word(); !key.empty(); key = in.word()) {
    if (key == "facet") {
      if (in_facet) in.fail("'facet' inside a facet");
      in_facet = true;
      face.clear();
      in.skip_line();  // its normal, which we recompute
    } else if (key == "vertex") {
      if (!in_facet) in.fail("'vertex' outside a facet");
      Eigen::Vector3d p;
      for (int c = 0; c < 3; ++c) p[c] = in.real("vertex coordinate");
      face.push_back(welder.vertex(p, soup.faces.size()));
    } else if (key == "endfacet") {
      if (!in_facet) in.fail("'endfacet' outside a facet");
      if (face.size() != 3)
        in.fail("facet " + std::to_string(soup.faces.size()) + " has " + std::to_string(face.size()) + " vertices, not 3");
      soup.faces.push_back(face);
      in_facet = false;
    } else if (key == "endsolid") {
      if (in_facet) in.fail("'endsolid' inside a facet");
      ended = true;
      in.skip_line();
    } else if (key == "solid") {
      in.skip_line();  // another solid of the same file
    } else if (key != "outer" && key != "loop" && key != "endloop") {
      in.fail("unexpected '" + key.substr(0, 20) + "' in an ASCII STL file");
    }
  }
  if (in_facet || !ended) in.fail("ASCII STL file ends inside its solid (truncated?)");
  soup.V = welder.positions();
  return soup;
}

PolygonSoup parse_stl(const std::string& bytes, const std::string& source) {
  if (is_binary_stl(bytes)) return parse_binary_stl(bytes, source);
  if (bytes.compare(0, 5, "solid") == 0 && bytes.find("facet") != std::string::npos)
    return parse_ascii_stl(bytes, source);
  if (bytes.size() >= 84) {
    const std::uint32_t count = binary_stl_count(bytes);
    malformed(source, "binary STL of " + std::to_string(count) + " triangles needs " +
                          std::to_string(binary_stl_size(count)) + " bytes, the file has " +
                          std::to_string(bytes.size()) + " (truncated?)");
  }
  return parse_ascii_stl(bytes, source);
}

// ---- PLY ------------------------------------------------------------------
enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

PlyType ply_type(const std::string& name, TextScanner& in) {
  if (name == "char" || name == "int8") return PlyType::Int8;
  if (name == "uchar" || name == "uint8") return PlyType::UInt8;
  if (name == "short" || name == "int16") return PlyType::Int16;
  if (name == "ushort" || name == "uint16") return PlyType::UInt16;
  if (name == "int" || name == "int32") return PlyType::Int32;
  if (name == "uint" || name == "uint32") return PlyType::UInt32;
  if (name == "float" || name == "float32") return PlyType::Float32;
  if (name == "double" || name == "float64") return PlyType::Float64;
  in.fail("unknown PLY property type '" + name.substr(0, 20) + "'");
}

int ply_size(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  PlyType type;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

// Reads values of a binary little-endian body.
class BinaryReader {
 public:
  BinaryReader(const std::string& bytes, std::size_t pos, const std::string& source)
      : bytes_(bytes), pos_(pos), source_(source) {}
  double read(PlyType t) {
    const int n = ply_size(t);
    if (pos_ + n > bytes_.size()) malformed(source_, "truncated binary PLY data");
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, n);
    pos_ += n;
    std::uint64_t u = 0;
    for (int i = n - 1; i >= 0; --i) u = (u << 8) | b[i];
    switch (t) {
      case PlyType::Int8: return static_cast<std::int8_t>(u);
      case PlyType::UInt8: return static_cast<std::uint8_t>(u);
      case PlyType::Int16: return static_cast<std::int16_t>(u);
      case PlyType::UInt16: return static_cast<std::uint16_t>(u);
      case PlyType::Int32: return static_cast<std::int32_t>(u);
      case PlyType::UInt32: return static_cast<std::uint32_t>(u);
      case PlyType::Float32: {
        std::uint32_t w = static_cast<std::uint32_t>(u);
        float f;
        std::memcpy(&f, &w, 4);
        return f;
      }
      case PlyType::Float64: {
        double d;
        std::memcpy(&d, &u, 8);
        return d;
      }
    }
    return 0;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  const std::string& bytes_;
  std::size_t pos_;
  const std::string& source_;
};

PolygonSoup parse_ply(const std::string& bytes, const std::string& source) {
  TextScanner in(bytes, source);
  if (in.word() != "ply") in.fail("not a PLY file");
  std::string format;
  std::vector<PlyElement> elements;
  for (;;) {
    std::string key = in.word();
    if (key.empty()) in.fail("PLY header has no end_header");
    if (key == "format") {
      format = in.word();
      in.skip_line();
    } else if (key == "comment" || key == "obj_info") {
      in.skip_line();
    } else if (key == "element") {
      PlyElement e;
      e.name = in.word();
      e.count = in.integer("element count");
      if (e.count < 0) in.fail("negative element count");
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) in.fail("property before any element");
      PlyProperty p;
      std::string type = in.word();
      if (type == "list") {
        p.is_list = true;
        p.count_type = ply_type(in.word(), in);
        p.type = ply_type(in.word(), in);
      } else {
        p.type = ply_type(type, in);
      }
      p.name = in.word();
      elements.back().properties.push_back(p);
    } else if (key == "end_header") {
      in.skip_line();
      break;
    } else {
      in.fail("unexpected PLY header keyword '" + key.substr(0, 20) + "'");
    }
  }
  const bool binary = format == "binary_little_endian";
  if (format == "binary_big_endian") in.fail("binary big-endian PLY is not supported (convert it to little-endian)");
  if (!binary && format != "ascii") in.fail("unknown PLY format '" + format.substr(0, 30) + "'");

  // Counts must fit the remaining bytes: at least one byte (binary: the fixed
  // part of a record) per element, so absurd headers do not allocate.
  const std::size_t body = bytes.size() - in.position();
  for (const auto& e : elements) {
    std::size_t min_record = 0;
    for (const auto& p : e.properties) min_record += binary ? ply_size(p.is_list ? p.count_type : p.type) : 2;
    if (min_record > 0 && static_cast<unsigned long long>(e.count) > body / min_record)
      in.fail("element '" + e.name + "' claims " + std::to_string(e.count) + " records, more than the file holds");
  }

  PolygonSoup soup;
  BinaryReader bin(bytes, in.position(), source);
  bool have_vertices = false, have_faces = false;
  for (const auto& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, iface = -1;
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
      const auto& n = e.properties[i].name;
      if (is_vertex && n == "x") ix = static_cast<int>(i);
      if (is_vertex && n == "y") iy = static_cast<int>(i);
      if (is_vertex && n == "z") iz = static_cast<int>(i);
      if (is_face && e.properties[i].is_list && (n == "vertex_indices" || n == "vertex_index")) iface = static_cast<int>(i);
    }
    if (is_vertex) {
      if (ix < 0 || iy < 0 || iz < 0) in.fail("vertex element lacks x, y or z");
      soup.V.resize(e.count, 3);
      have_vertices = true;
    }
    if (is_face) {
      if (iface < 0) in.fail("face element lacks a vertex_indices list");
      soup.faces.reserve(e.count);
      have_faces = true;
    }
    for (long long r = 0; r < e.count; ++r) {
      for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const auto& p = e.properties[i];
        if (p.is_list) {
          double count = binary ? bin.read(p.count_type) : in.real("list count");
          if (!(count >= 0 && count <= 1000)) in.fail("list of " + std::to_string(count) + " entries in '" + e.name + "'");
          std::vector<int> values(static_cast<int>(count));
          for (auto& value : values) {
            double x = binary ? bin.read(p.type) : in.real("list entry");
            if (!(x >= -1 && x < 2147483647.0)) in.fail("index " + std::to_string(x) + " out of range");
            value = static_cast<int>(x);
          }
          if (static_cast<int>(i) == iface) soup.faces.push_back(std::move(values));
        } else {
          double x = binary ? bin.read(p.type) : in.real("property value");
          if (static_cast<int>(i) == ix) soup.V(r, 0) = x;
          if (static_cast<int>(i) == iy) soup.V(r, 1) = x;
          if (static_cast<int>(i) == iz) soup.V(r, 2) = x;
        }
      }
    }
  }
  if (!have_vertices) in.fail("no vertex element");
  if (!have_faces) in.fail("no face element");
  return soup;
}

template <typename T>
void append_le(std::string& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));  // the suite targets little-endian hosts (checked at build time)
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

void check_attributes(const PolygonSoup& soup, const MeshAttributes& a) {
  if (!a.vertex_scalar.empty() && a.vertex_scalar.size() != static_cast<std::size_t>(soup.V.rows()))
    throw InputError("per-vertex scalar has " + std::to_string(a.vertex_scalar.size()) + " values for " +
                     std::to_string(soup.V.rows()) + " vertices");
  if (!a.vertex_color.empty() && a.vertex_color.size() != static_cast<std::size_t>(soup.V.rows()))
    throw InputError("per-vertex colour count does not match the vertex count");
  if (!a.face_label.empty() && a.face_label.size() != soup.faces.size())
    throw InputError("per-face label count does not match the face count");
}

}  // namespace

MeshFormat parse_mesh_format(const std::string& name) {
  if (name == "auto") return MeshFormat::Auto;
  if (name == "obj") return MeshFormat::Obj;
  if (name == "off") return MeshFormat::Off;
  if (name == "ply") return MeshFormat::Ply;
  if (name == "stl") return MeshFormat::Stl;
  throw UsageError("unknown mesh format '" + name + "' (expected obj, off, ply, stl or auto)");
}

PolygonSoup parse_polygon_soup(const std::string& bytes, const std::string& source, MeshFormat format) {
  if (bytes.empty()) malformed(source, "empty file");
  if (format == MeshFormat::Auto) format = sniff(bytes, source);
  switch (format) {
    case MeshFormat::Obj: return parse_obj(bytes, source);
    case MeshFormat::Off: return parse_off(bytes, source);
    case MeshFormat::Ply: return parse_ply(bytes, source);
    case MeshFormat::Stl: return parse_stl(bytes, source);
    case MeshFormat::Auto: break;
  }
  malformed(source, "unknown format");
}

PolygonSoup read_polygon_soup(const std::string& path, MeshFormat format) {
  return parse_polygon_soup(read_file(path), display_name(path), format);
}

mesh::TriMesh load_mesh(const std::string& path, const mesh::PreparePolicy& policy, MeshFormat format) {
  return mesh::prepare_mesh(read_polygon_soup(path, format), display_name(path), policy);
}

PolygonSoup to_soup(const mesh::TriMesh& mesh) {
  PolygonSoup soup;
  soup.V = mesh.V();
  soup.faces.resize(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) soup.faces[f] = {mesh.F()(f, 0), mesh.F()(f, 1), mesh.F()(f, 2)};
  return soup;
}

std::string format_obj(const PolygonSoup& soup, const MeshAttributes& attributes) {
  check_attributes(soup, attributes);
  std::string out;
  out.reserve(static_cast<std::size_t>(soup.V.rows()) * 60 + soup.faces.size() * 24);
  for (int v = 0; v < soup.V.rows(); ++v) {
    out += "v ";
    append_shortest(out, soup.V(v, 0));
    out += ' ';
    append_shortest(out, soup.V(v, 1));
    out += ' ';
    append_shortest(out, soup.V(v, 2));
    if (!attributes.vertex_color.empty()) {  // the "v x y z r g b" extension MeshLab and Blender read
      for (int c = 0; c < 3; ++c) {
        out += ' ';
        append_shortest(out, attributes.vertex_color[v][c] / 255.0);
      }
    }
    out += '\n';
  }
  int current_label = -1;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    if (!attributes.face_label.empty() && (f == 0 || attributes.face_label[f] != current_label)) {
      current_label = attributes.face_label[f];
      out += "g patch_" + std::to_string(current_label) + "\n";
    }
    out += 'f';
    for (int v : soup.faces[f]) out += ' ' + std::to_string(v + 1);
    out += '\n';
  }
  return out;
}

std::string format_ply(const PolygonSoup& soup, const MeshAttributes& attributes, bool ascii) {
  check_attributes(soup, attributes);
  const bool scalar = !attributes.vertex_scalar.empty(), colour = !attributes.vertex_color.empty(),
             label = !attributes.face_label.empty();
  std::string out = "ply\nformat ";
  out += ascii ? "ascii 1.0\n" : "binary_little_endian 1.0\n";
  out += "comment written by ssq\n";
  out += "element vertex " + std::to_string(soup.V.rows()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  if (scalar) out += "property double quality\n";
  if (colour) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(soup.faces.size()) + "\n";
  out += "property list uchar int vertex_indices\n";
  if (label) out += "property int label\n";
  out += "end_header\n";
  for (int v = 0; v < soup.V.rows(); ++v) {
    if (ascii) {
      for (int c = 0; c < 3; ++c) {
        if (c) out += ' ';
        append_shortest(out, soup.V(v, c));
      }
      if (scalar) {
        out += ' ';
        append_shortest(out, attributes.vertex_scalar[v]);
      }
      if (colour)
        for (int c = 0; c < 3; ++c) out += ' ' + std::to_string(attributes.vertex_color[v][c]);
      out += '\n';
    } else {
      for (int c = 0; c < 3; ++c) append_le<double>(out, soup.V(v, c));
      if (scalar) append_le<double>(out, attributes.vertex_scalar[v]);
      if (colour)
        for (int c = 0; c < 3; ++c) append_le<unsigned char>(out, attributes.vertex_color[v][c]);
    }
  }
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    if (face.size() > 255) throw InputError("face " + std::to_string(f) + " has more than 255 vertices");
    if (ascii) {
      out += std::to_string(face.size());
      for (int v : face) out += ' ' + std::to_string(v);
      if (label) out += ' ' + std::to_string(attributes.face_label[f]);
      out += '\n';
    } else {
      append_le<unsigned char>(out, static_cast<unsigned char>(face.size()));
      for (int v : face) append_le<std::int32_t>(out, v);
      if (label) append_le<std::int32_t>(out, attributes.face_label[f]);
    }
  }
  return out;
}

void write_mesh(const std::string& path, const PolygonSoup& soup, const MeshAttributes& attributes, MeshFormat format,
                bool ascii_ply) {
  if (format == MeshFormat::Auto) format = ends_with(path, ".ply") ? MeshFormat::Ply : MeshFormat::Obj;
  if (format == MeshFormat::Off || format == MeshFormat::Stl) throw UsageError("writing OFF or STL is not supported; use .obj or .ply");
  write_file_atomically(path, format == MeshFormat::Ply ? format_ply(soup, attributes, ascii_ply)
                                                        : format_obj(soup, attributes));
}

}  // namespace ssq::io

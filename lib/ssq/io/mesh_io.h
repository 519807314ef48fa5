#pragma once
// Mesh files: OBJ (tinyobjloader), OFF, PLY (ASCII and binary little-endian)
// and STL (ASCII and binary; corners at exactly the same position welded) in;
// OBJ and PLY out. The format is taken from the extension, or sniffed from
// the first bytes for "-" and unknown extensions, or forced by `format`.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/prepare.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::io {

enum class MeshFormat { Auto, Obj, Off, Ply, Stl };

// Parses "obj", "off", "ply", "stl" or "auto". \throw UsageError otherwise.
MeshFormat parse_mesh_format(const std::string& name);

// Reads polygons as stored. \throw InputError naming the file and the problem
// (truncated, malformed, absurd header counts), IoError when unreadable.
mesh::PolygonSoup read_polygon_soup(const std::string& path, MeshFormat format = MeshFormat::Auto);
mesh::PolygonSoup parse_polygon_soup(const std::string& bytes, const std::string& source,
                                     MeshFormat format = MeshFormat::Auto);

// read_polygon_soup + mesh::prepare_mesh.
mesh::TriMesh load_mesh(const std::string& path, const mesh::PreparePolicy& policy = {},
                        MeshFormat format = MeshFormat::Auto);

// Optional per-vertex and per-face attributes written alongside the geometry.
struct MeshAttributes {
  std::vector<double> vertex_scalar;  // PLY property "quality" (MeshLab) and "scalar"
  std::vector<std::array<unsigned char, 3>> vertex_color;  // PLY red/green/blue
  std::vector<int> face_label;        // PLY face property "label"; OBJ groups "g patch_<id>"
};

// Writes OBJ (v/f lines, 17 significant digits) or PLY (binary little-endian
// unless ascii is set). The format is chosen from the extension of `path`
// (".ply" → PLY, else OBJ) unless given. Atomic: nothing is left on failure.
void write_mesh(const std::string& path, const mesh::PolygonSoup& soup, const MeshAttributes& attributes = {},
                MeshFormat format = MeshFormat::Auto, bool ascii_ply = false);
std::string format_obj(const mesh::PolygonSoup& soup, const MeshAttributes& attributes = {});
std::string format_ply(const mesh::PolygonSoup& soup, const MeshAttributes& attributes = {}, bool ascii = false);

mesh::PolygonSoup to_soup(const mesh::TriMesh& mesh);

}  // namespace ssq::io

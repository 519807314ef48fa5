#include <catch2/catch.hpp>

#include "ssq/io/mesh_io.h"
#include "ssq/mesh/generate.h"
#include "ssq/util/errors.h"
#include "test_support.h"

using namespace ssq;

namespace {

void require_same_soup(const mesh::PolygonSoup& a, const mesh::PolygonSoup& b) {
  REQUIRE(a.V.rows() == b.V.rows());
  REQUIRE(a.V == b.V);  // exact: 17 significant digits / binary doubles round-trip
  REQUIRE(a.faces == b.faces);
}

std::string refusal(const std::string& bytes, io::MeshFormat format = io::MeshFormat::Auto) {
  try {
    io::parse_polygon_soup(bytes, "bad.mesh", format);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("OBJ and PLY round-trip positions exactly", "[io]") {
  auto soup = io::to_soup(mesh::make_torus(9, 7, 1.0 / 3.0, 0.1));
  soup.V(0, 0) = 1e-300;
  soup.V(1, 1) = -123456.78901234567;
  require_same_soup(soup, io::parse_polygon_soup(io::format_obj(soup), "a.obj"));
  require_same_soup(soup, io::parse_polygon_soup(io::format_ply(soup, {}, false), "a.ply"));
  require_same_soup(soup, io::parse_polygon_soup(io::format_ply(soup, {}, true), "a.ply"));

  io::MeshAttributes attributes;
  attributes.vertex_scalar.assign(soup.V.rows(), 0.5);
  attributes.vertex_color.assign(soup.V.rows(), {10, 20, 30});
  attributes.face_label.assign(soup.faces.size(), 3);
  require_same_soup(soup, io::parse_polygon_soup(io::format_ply(soup, attributes), "a.ply"));
  require_same_soup(soup, io::parse_polygon_soup(io::format_ply(soup, attributes, true), "a.ply"));
  require_same_soup(soup, io::parse_polygon_soup(io::format_obj(soup, attributes), "a.obj"));
}

TEST_CASE("formats are sniffed from content when the name does not tell", "[io]") {
  auto soup = test::tetrahedron_soup();
  const std::string off = "OFF\n# comment\n4 4 6\n1 1 1\n-1 -1 1\n-1 1 -1\n1 -1 -1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  require_same_soup(soup, io::parse_polygon_soup(off, "-"));
  require_same_soup(soup, io::parse_polygon_soup(io::format_ply(soup), "-"));
  require_same_soup(soup, io::parse_polygon_soup(io::format_obj(soup), "-"));
  // Quads survive as quads.
  auto quads = io::parse_polygon_soup("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "q.obj");
  REQUIRE(quads.faces.size() == 1);
  CHECK(quads.faces[0].size() == 4);
}

TEST_CASE("malformed mesh files are refused with the file and the problem", "[io]") {
  CHECK(refusal("").find("bad.mesh: empty file") == 0);
  CHECK(refusal(std::string("\x7f\x45LF\x02\x01\x00\x00", 8)).find("bad.mesh:") == 0);
  CHECK(refusal("OFF\n2 1 0\n1 1 1\n").find("unexpected end of file") != std::string::npos);
  CHECK(refusal("OFF\n999999999 999999999 0\n0 0 0\n").find("do not fit") != std::string::npos);
  CHECK(refusal("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 x\n").find("expected an integer") != std::string::npos);
  CHECK(refusal("ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
                "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n")
            .find("more than the file holds") != std::string::npos);
  CHECK(refusal("ply\nformat binary_big_endian 1.0\nend_header\n").find("big-endian") != std::string::npos);
  CHECK(refusal("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n").find("end_header") != std::string::npos);
  // Binary PLY cut in the middle of its face list.
  const std::string ply = io::format_ply(test::tetrahedron_soup());
  CHECK(refusal(ply.substr(0, ply.size() - 5)).find("truncated") != std::string::npos);
  CHECK(refusal("v 0 0 0\nv 1 0 0\nf 1 2 zz\n", io::MeshFormat::Obj).find("bad.mesh:") == 0);
  CHECK(refusal("hello world\n").find("cannot tell the mesh format") != std::string::npos);
}

TEST_CASE("an unreadable path is an I/O error", "[io]") {
  CHECK_THROWS_AS(io::read_polygon_soup("/nonexistent/dir/mesh.obj"), IoError);
}

namespace {

// Every triangle with its own three corners, as STL stores them (positions in float).
std::string binary_stl(const mesh::PolygonSoup& soup, const std::string& header) {
  std::string out = header;
  out.resize(80, ' ');
  const auto count = static_cast<std::uint32_t>(soup.faces.size());
  out.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& face : soup.faces) {
    float record[12] = {0, 0, 1};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) record[3 + 3 * k + c] = static_cast<float>(soup.V(face[k], c));
    out.append(reinterpret_cast<const char*>(record), sizeof record);
    out.append(2, '\0');
  }
  return out;
}

std::string ascii_stl(const mesh::PolygonSoup& soup) {
  std::string out = "solid part\n";
  char line[128];
  for (const auto& face : soup.faces) {
    out += " facet normal 0 0 1\n  outer loop\n";
    for (int v : face) {
      std::snprintf(line, sizeof line, "   vertex %.17g %.17g %.17g\n", soup.V(v, 0), soup.V(v, 1), soup.V(v, 2));
      out += line;
    }
    out += "  endloop\n endfacet\n";
  }
  return out + "endsolid part\n";
}

// The same surface: as many vertices, and each face's corners at the same
// positions (rounded to float in a binary file; ASCII keeps what is written).
void require_same_surface(const mesh::PolygonSoup& stored, const mesh::PolygonSoup& read, bool in_float) {
  REQUIRE(read.V.rows() == stored.V.rows());
  REQUIRE(read.faces.size() == stored.faces.size());
  for (std::size_t f = 0; f < stored.faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) {
        const double x = stored.V(stored.faces[f][k], c);
        REQUIRE(read.V(read.faces[f][k], c) == (in_float ? static_cast<double>(static_cast<float>(x)) : x));
      }
}

}  // namespace

TEST_CASE("STL, binary and ASCII, is read with coincident corners welded", "[io]") {
  const auto soup = io::to_soup(mesh::make_torus(9, 7, 1.0 / 3.0, 0.1));
  // A binary header may begin with "solid" too: the size tells them apart.
  for (const std::string& header : {std::string("made by a CAD exporter"), std::string("solid part, binary")}) {
    const std::string bytes = binary_stl(soup, header);
    require_same_surface(soup, io::parse_polygon_soup(bytes, "part.stl"), true);
    require_same_surface(soup, io::parse_polygon_soup(bytes, "-"), true);
  }
  require_same_surface(soup, io::parse_polygon_soup(ascii_stl(soup), "part.stl"), false);
  require_same_surface(soup, io::parse_polygon_soup(ascii_stl(soup), "-"), false);
  require_same_surface(soup, io::parse_polygon_soup(ascii_stl(soup), "part.txt", io::MeshFormat::Stl), false);
  // Welded, it is the closed torus again.
  const auto torus = mesh::prepare_mesh(io::parse_polygon_soup(binary_stl(soup, "x"), "part.stl"), "part.stl");
  CHECK(torus.genus() == 1);
  CHECK(torus.is_closed());
}

TEST_CASE("malformed STL files are refused with the problem", "[io]") {
  const auto soup = test::tetrahedron_soup();
  const std::string binary = binary_stl(soup, "binary");
  CHECK(refusal(binary.substr(0, binary.size() - 7), io::MeshFormat::Stl).find("truncated") != std::string::npos);
  const std::string ascii = ascii_stl(soup);
  CHECK(refusal(ascii.substr(0, ascii.rfind('\n', ascii.size() / 2) + 1), io::MeshFormat::Stl).find("truncated") !=
        std::string::npos);
  std::string four_corners = ascii;
  four_corners.insert(four_corners.find("  endloop"), "   vertex 0 0 0\n");
  CHECK(refusal(four_corners).find("has 4 vertices, not 3") != std::string::npos);
  CHECK(refusal("solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zz\n", io::MeshFormat::Stl)
            .find("bad.mesh:") == 0);
  std::string not_finite = ascii;
  not_finite.replace(not_finite.find("vertex ") + 7, 1, "nan ");
  CHECK(refusal(not_finite).find("facet 0 has a non-finite coordinate") != std::string::npos);
}

// ssq-fair: a quad mesh on its triangle surface → the same quads, repaired, fitted and faired on that surface.
#include "cli.h"
#include "finishing_options.h"
#include "ssq/io/file.h"
#include "ssq/io/mesh_io.h"
#include "ssq/quality/polygon_topology.h"
#include "ssq/remesh/smooth_on_surface.h"
#include "ssq/util/errors.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path, quads_path = "-", output = "-", format = "auto";
  bool ascii = false;
  remesh::FinishingOptions finishing;

  auto app = cli::make_app("ssq-fair",
                           "Moves the vertices of a quad mesh on the triangle surface it was made from: inverted "
                           "corners repaired, features fitted, angles faired; connectivity unchanged");
  app->add_option("mesh", mesh_path, "The triangle surface the quads lie on (OBJ, OFF, PLY, STL)")->required();
  app->add_option("quads", quads_path, "Quad mesh (OBJ, OFF, PLY, STL), e.g. from ssq-remesh; - for stdin")
      ->capture_default_str();
  cli::output(app->add_option("-o,--output", output, "Quad mesh (OBJ, or PLY by extension or --format); - for stdout"))
      ->capture_default_str();
  app->add_option("--format", format, "Output format: auto (from the extension), obj, ply")
      ->check(CLI::IsMember({"auto", "obj", "ply"}))
      ->capture_default_str();
  app->add_flag("--ascii", ascii, "Write PLY as ASCII");
  cli::add_finishing_options(*app, finishing);

  return cli::run(*app, argc, argv, [&] {
    if (mesh_path == "-" && quads_path == "-") throw UsageError("only one input can be standard input");
    const mesh::TriMesh surface = io::load_mesh(mesh_path);
    mesh::PolygonSoup quads = io::read_polygon_soup(quads_path);
    const std::string source = io::display_name(quads_path);
    quality::check_polygon_soup(quads, source);
    for (std::size_t f = 0; f < quads.faces.size(); ++f)
      if (quads.faces[f].size() != 4)
        throw InputError(source + ": face " + std::to_string(f + 1) + " has " +
                         std::to_string(quads.faces[f].size()) + " vertices; ssq-fair moves pure quad meshes only");
    remesh::finish_on_surface(surface, quads, finishing);
    io::write_mesh(output, quads, {}, io::parse_mesh_format(format), ascii);
  });
}

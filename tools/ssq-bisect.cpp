// ssq-bisect: longest-edge bisection of long triangles, then Delaunay flips where flat; the surface unchanged.
#include <cstdio>

#include "cli.h"
#include "ssq/io/mesh_io.h"
#include "ssq/mesh/flat_delaunay_flips.h"
#include "ssq/mesh/split_long_edges.h"
#include "ssq/pipeline/quadrangulate.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path = "-", output = "-", format = "auto";
  std::optional<double> max_edge;
  std::optional<long> target_faces;
  double factor = 2.0, max_dihedral_degrees = 0.01;
  bool if_coarse = false, allow_boundary = false;

  auto app = cli::make_app("ssq-bisect",
                           "Splits every edge longer than a length at its midpoint, longest first: the same surface "
                           "in better-shaped triangles");
  app->add_option("mesh", mesh_path, "Input mesh; - for stdin")->capture_default_str();
  cli::output(app->add_option("-o,--output", output, "Refined mesh (.obj or .ply); - for stdout (OBJ)"))->capture_default_str();
  auto* length_option =
      app->add_option("--max-edge", max_edge, "Split edges longer than this (mesh units)")->check(CLI::PositiveNumber);
  app->add_option("--target-faces", target_faces,
                  "Or derive the length from the quad count the mesh will be remeshed to: --factor times the "
                  "edge of a square of area (surface area / F) [default: ssq-quadrangulate's, 0.6 × the input's "
                  "vertices]")
      ->check(CLI::PositiveNumber)
      ->excludes(length_option);
  app->add_option("--factor", factor, "With --target-faces: the length in quad edges")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app->add_option("--max-dihedral", max_dihedral_degrees,
                  "Then flip edges to Delaunay where their two triangles' normals differ by at most this (degrees; "
                  "0: exactly coplanar ones only)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  app->add_flag("--if-coarse", if_coarse,
                "Only when triangles longer than the length cover a quarter of the surface or more (as "
                "ssq-quadrangulate decides); otherwise write the mesh as it is");
  app->add_flag("--allow-boundary", allow_boundary, "Accept meshes with boundary (boundary edges are split too)");
  app->add_option("--format", format, "Input format: auto, obj, off, ply, stl")->capture_default_str();

  return cli::run(*app, argc, argv, [&] {
    mesh::PreparePolicy policy;
    policy.allow_boundary = allow_boundary;
    const mesh::TriMesh mesh = io::load_mesh(mesh_path, policy, io::parse_mesh_format(format));
    const double length =
        max_edge ? *max_edge
                 : mesh::long_edge_length(mesh, target_faces ? *target_faces
                                                             : pipeline::default_target_faces(mesh.num_vertices()),
                                          factor);
    if (if_coarse && !mesh::is_coarse_tessellation(mesh, length)) {
      char line[160];
      std::snprintf(line, sizeof line, "triangles longer than %g cover %.1f %% of the surface, under a quarter: nothing split",
                    length, 100 * mesh::long_triangle_area_fraction(mesh, length));
      log::info(line);
      io::write_mesh(output, io::to_soup(mesh));
      return;
    }
    const mesh::SplitResult split = mesh::split_long_edges(mesh, length);
    const mesh::FlipResult flipped =
        mesh::flip_flat_edges_to_delaunay(split.mesh, max_dihedral_degrees);
    char line[240];
    std::snprintf(line, sizeof line,
                  "%d edges longer than %g split: %d -> %d vertices, %d -> %d faces; %d flat edges flipped to Delaunay",
                  split.splits, length, mesh.num_vertices(), split.mesh.num_vertices(), mesh.num_faces(),
                  split.mesh.num_faces(), flipped.flips);
    log::info(line);
    io::write_mesh(output, io::to_soup(flipped.mesh));
  });
}

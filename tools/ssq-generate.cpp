// ssq-generate: meshes with known answers (spheres, tori, grids, genus-g slabs).
#include "cli.h"
#include "ssq/io/mesh_io.h"
#include "ssq/mesh/generate.h"
#include "ssq/util/errors.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string shape, output = "-";
  int subdivisions = 4, n_major = 40, n_minor = 40, n = 15, genus = 2, resolution = 6;
  double radius = 1.0, major_radius = 1.0, minor_radius = 0.35;

  auto app = cli::make_app("ssq-generate", "Generate test meshes: sphere, torus, grid, genus");
  app->add_option("shape", shape, "sphere | torus | grid | genus")
      ->required()
      ->check(CLI::IsMember({"sphere", "torus", "grid", "genus"}));
  cli::output(app->add_option("-o,--output", output, "Output mesh (.obj or .ply); - for stdout (OBJ)"))->capture_default_str();
  app->add_option("--subdivisions", subdivisions, "sphere: icosahedron subdivisions (10·4^s+2 vertices)")
      ->capture_default_str();
  app->add_option("--radius", radius, "sphere: radius")->capture_default_str();
  app->add_option("--major", n_major, "torus: samples around the axis")->capture_default_str();
  app->add_option("--minor", n_minor, "torus: samples around the tube")->capture_default_str();
  app->add_option("--major-radius", major_radius, "torus: R")->capture_default_str();
  app->add_option("--minor-radius", minor_radius, "torus: r")->capture_default_str();
  app->add_option("-n", n, "grid: vertices per side")->capture_default_str();
  app->add_option("--genus", genus, "genus: number of handles")->capture_default_str();
  app->add_option("--resolution", resolution, "genus: vertices per unit cell")->capture_default_str();

  return cli::run(*app, argc, argv, [&] {
    mesh::TriMesh mesh;
    if (shape == "sphere") mesh = mesh::make_icosphere(subdivisions, radius);
    else if (shape == "torus") mesh = mesh::make_torus(n_major, n_minor, major_radius, minor_radius);
    else if (shape == "grid") mesh = mesh::make_grid(n);
    else mesh = mesh::make_genus_surface(genus, resolution);
    io::write_mesh(output, io::to_soup(mesh));
  });
}

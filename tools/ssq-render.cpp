// ssq-render: pictures of a mesh and its layers (eigenfunction, complex,
// parameterization, wireframe), and the spectrum plot of Fig. 4.
#include <cmath>
#include <cstdio>
#include <optional>

#include "cli.h"
#include "ssq/io/file.h"
#include "ssq/io/mesh_io.h"
#include "ssq/render/scene.h"
#include "ssq/render/spectrum.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace {

using namespace ssq;

std::pair<double, double> parse_pair(const std::string& text, char separator, const std::string& option) {
  double a, b;
  char sep, rest;
  if (std::sscanf(text.c_str(), "%lf%c%lf%c", &a, &sep, &b, &rest) != 3 || sep != separator)
    throw UsageError(option + " '" + text + "' is not of the form A" + separator + "B");
  return {a, b};
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string mesh_path, output = "-", scalar_path, complex_path, param_path, spectrum_path, counts_path;
  std::string size = "1024x1024", view, focus, range, background = "white", format, mesh_format = "auto";
  int vector = -1, isolines = 0, views = 1, antialias = 2, checker = 8;
  double line_width = 0;
  bool wire = false, flat = false, unlit = false, mass_adjusted = false;

  auto app = cli::make_app("ssq-render", "Pictures of a mesh with its eigenfunction, complex, parameterization "
                                         "or wireframe (PNG), and spectrum plots (SVG or PNG)");
  app->add_option("mesh", mesh_path, "Input mesh (OBJ, OFF, PLY, STL; triangles or polygons); - for stdin");
  cli::output(app->add_option("-o,--output", output, "Picture: .png, or .svg for --spectrum; - for stdout"))->capture_default_str();
  app->add_option("--scalar", scalar_path, "Per-vertex field: an ssq-eigs file (with --vector) or one value per line");
  app->add_option("--vector", vector, "Eigenvector index in the --scalar eigen file (0-based)");
  app->add_option("--isolines", isolines, "Draw this many evenly spaced isolines of the scalar field")
      ->check(CLI::Range(0, 1000));
  app->add_option("--range", range, "Colour-map range LO,HI [default: symmetric about 0 for eigenvectors, "
                                    "min,max for value files]");
  app->add_option("--complex", complex_path, "Complex (ssq-complex JSON): arcs, nodes by type, patches tinted");
  app->add_option("--param", param_path, "Parameterization (ssq-param JSON of ssq-relax): (s,t) checkers of every chart, flips in red");
  app->add_option("--checker", checker, "Checker cells per unit of the chart coordinates s and t")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app->add_flag("--wire", wire, "Draw the mesh edges (polygon edges, not triangulation diagonals)");
  app->add_option("--size", size, "Picture size WxH in pixels")->capture_default_str();
  app->add_option("--view", view, "Viewer direction AZ,EL in degrees (azimuth about +y from +z, elevation) "
                                  "[default: 30,20]");
  app->add_option("--focus", focus, "Close-up X,Y,Z,R: only the faces with a vertex within R of the point (X,Y,Z), "
                                    "framed on that ball");
  app->add_option("--views", views, "1, or 4 for a 2x2 contact sheet from four tetrahedral directions")
      ->check(CLI::IsMember({1, 4}))
      ->capture_default_str();
  app->add_option("--background", background, "white, black, grey, transparent, #rrggbb or #rrggbbaa")
      ->capture_default_str();
  app->add_option("--antialias", antialias, "Supersampling factor per axis (1 to 4)")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  app->add_option("--line-width", line_width, "Arc width in pixels [default: from the picture size]")
      ->check(CLI::Range(0.0, 100.0));
  app->add_flag("--flat", flat, "Flat shading with face normals instead of interpolated vertex normals");
  app->add_flag("--unlit", unlit, "No lighting: layer colours exactly as mapped");
  app->add_option("--spectrum", spectrum_path, "Plot eigenvalue against index from an ssq-eigs file or a band "
                                               "table (CSV index,eigenvalue,critical_points or JSON)");
  app->add_option("--counts", counts_path, "With --spectrum: band table whose critical_points are plotted too");
  app->add_flag("--mass-adjusted", mass_adjusted, "With --spectrum: plot the band table's mass-adjusted eigenvalues");
  app->add_option("--format", format, "Output format png or svg [default: from the extension of -o, else png]")
      ->check(CLI::IsMember({"png", "svg"}));
  app->add_option("--mesh-format", mesh_format, "Input mesh format: auto, obj, off, ply, stl")->capture_default_str();

  return cli::run(*app, argc, argv, [&] {
    auto [w, h] = parse_pair(size, 'x', "--size");
    if (w < 1 || h < 1 || w > 16384 || h > 16384 || w != static_cast<int>(w) || h != static_cast<int>(h))
      throw UsageError("--size '" + size + "' must be whole pixels between 1 and 16384");
    const render::Color background_color = render::parse_color(background);
    if (format.empty()) format = ends_with(output, ".svg") ? "svg" : "png";

    if (!spectrum_path.empty()) {
      if (!mesh_path.empty() || !scalar_path.empty() || !complex_path.empty() || !param_path.empty() || wire)
        throw UsageError("--spectrum draws a plot, not a mesh: give no mesh or layers with it");
      render::SpectrumTable table = render::read_spectrum_table(spectrum_path);
      if (mass_adjusted) render::use_mass_adjusted(table, io::display_name(spectrum_path));
      if (!counts_path.empty()) render::merge_counts(table, render::read_spectrum_table(counts_path));
      io::write_file_atomically(output, format == "svg" ? render::spectrum_svg(table, int(w), int(h), background_color)
                                                        : render::encode_png(render::spectrum_image(
                                                              table, int(w), int(h), background_color)));
      return;
    }
    if (!counts_path.empty() || mass_adjusted) throw UsageError("--counts and --mass-adjusted need --spectrum");
    if (mesh_path.empty()) throw UsageError("a mesh (or --spectrum) is required");
    if (format == "svg") throw UsageError("mesh pictures are PNG only; SVG is for --spectrum");
    if (vector >= 0 && scalar_path.empty()) throw UsageError("--vector needs --scalar EIGS.json");
    if (isolines > 0 && scalar_path.empty()) throw UsageError("--isolines needs --scalar");

    render::RenderOptions options;
    options.width = int(w);
    options.height = int(h);
    options.background = background_color;
    options.supersample = antialias;
    options.lighting = !unlit;
    options.smooth_shading = !flat;
    options.line_width = line_width;
    options.checker = checker;
    if (views == 4) {
      if (!view.empty()) throw UsageError("--view and --views 4 exclude each other");
      options.views = render::contact_sheet_views();
    } else if (!view.empty()) {
      auto [az, el] = parse_pair(view, ',', "--view");
      options.views = {{az, el}};
    }

    if (!focus.empty()) {
      double x, y, z, r;
      char rest;
      if (std::sscanf(focus.c_str(), "%lf,%lf,%lf,%lf%c", &x, &y, &z, &r, &rest) != 4 || !(r > 0) ||
          !std::isfinite(x + y + z + r))
        throw UsageError("--focus '" + focus + "' is not of the form X,Y,Z,R with a radius R > 0");
      options.focus = render::Focus{{x, y, z}, r};
    }

    const mesh::PolygonSoup soup = io::read_polygon_soup(mesh_path, io::parse_mesh_format(mesh_format));
    const std::string mesh_name = io::display_name(mesh_path);
    const render::RenderMesh mesh = render::make_render_mesh(soup, mesh_name);
    const int n = static_cast<int>(mesh.V.rows());
    // Derived files (eigenvectors, complexes, parameterizations) name the mesh they came from.
    std::optional<std::string> fingerprint;
    auto mesh_fingerprint = [&]() -> std::string {
      if (!fingerprint) fingerprint = render::soup_fingerprint(soup, mesh_name);
      return *fingerprint;
    };

    std::optional<render::ScalarLayer> scalar;
    if (!scalar_path.empty()) {
      scalar.emplace();
      const render::ScalarSource field =
          render::read_scalar_source(scalar_path, vector, mesh_fingerprint, soup.V.rows());
      scalar->value = field.eigen_file ? field.values : render::per_render_vertex(mesh, field.values);
      render::fit_scalar_range(*scalar, field.eigen_file);
      if (!range.empty()) std::tie(scalar->low, scalar->high) = parse_pair(range, ',', "--range");
      scalar->isolines = isolines;
    } else if (!range.empty()) {
      throw UsageError("--range needs --scalar");
    }
    std::optional<render::ComplexLayer> complex;
    if (!complex_path.empty()) complex = render::read_complex_layer(complex_path, mesh_fingerprint(), n);
    std::optional<render::ParamLayer> param;
    if (!param_path.empty()) param = render::read_param_layer(param_path, mesh_fingerprint(), n, int(mesh.triangles.size()));

    render::Layers layers;
    layers.scalar = scalar ? &*scalar : nullptr;
    layers.complex = complex ? &*complex : nullptr;
    layers.param = param ? &*param : nullptr;
    layers.wire = wire;
    log::Progress progress("render");
    const std::string png = render::encode_png(render::render(mesh, layers, options));
    progress.done();
    io::write_file_atomically(output, png);
  });
}

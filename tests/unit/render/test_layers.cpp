// Layers land where they should: colour-map ends, arcs on their vertices,
// chart checkers and flips, wireframes of polygons.
#include <catch2/catch.hpp>
#include <cmath>

#include "render/render_fixtures.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/render/colormap.h"
#include "ssq/util/errors.h"

using namespace ssq;

namespace {

render::RenderOptions flat_options(const render::ViewDirection& view, int size) {
  render::RenderOptions options;
  options.width = options.height = size;
  options.views = {view};
  options.lighting = false;
  return options;
}

bool same_color(const render::Color& a, const render::Color& b, float tolerance = 1.5f / 255) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

render::Color pixel_of(const render::Image& image, const Eigen::Vector3d& screen) {
  return image.color(static_cast<int>(std::floor(screen.x())), static_cast<int>(std::floor(screen.y())));
}

// A primal-looking complex on the icosphere: a maximum at +y joined to a
// saddle at +z (facing the viewer on +z) and to one at the back (hidden from
// +z, and not behind the front arcs), and a minimum at −y joined to the front saddle.
io::Json sphere_complex(const mesh::TriMesh& sphere) {
  int top = test::extreme_vertex(sphere, {0, 1, 0}), bottom = test::extreme_vertex(sphere, {0, -1, 0});
  int front = test::extreme_vertex(sphere, {0, 0, 1}), back = test::extreme_vertex(sphere, {0.7, 0, -0.7});
  io::Json doc = {{"format", "ssq-complex"},
                  {"version", 1},
                  {"mesh_fingerprint", mesh::fingerprint(sphere)},
                  {"mesh_vertices", sphere.num_vertices()},
                  {"kind", "primal"}};
  doc["nodes"] = {{{"vertex", top}, {"type", "max"}, {"multiplicity", 1}},
                  {{"vertex", front}, {"type", "saddle"}, {"multiplicity", 1}},
                  {{"vertex", bottom}, {"type", "min"}, {"multiplicity", 1}},
                  {{"vertex", back}, {"type", "saddle"}, {"multiplicity", 1}}};
  doc["arcs"] = {{{"nodes", {1, 0}}, {"path", test::edge_path(sphere, front, top)}},
                 {{"nodes", {1, 2}}, {"path", test::edge_path(sphere, front, bottom)}},
                 {{"nodes", {3, 0}}, {"path", test::edge_path(sphere, back, top)}}};
  doc["patches"] = io::Json::array();
  std::vector<int> vertex_patch(sphere.num_vertices());
  for (int v = 0; v < sphere.num_vertices(); ++v) vertex_patch[v] = sphere.position(v).x() > 0 ? 0 : 1;
  for (int v : {top, bottom, front, back}) vertex_patch[v] = -1;
  doc["vertex_patch"] = vertex_patch;
  return doc;
}

}  // namespace

TEST_CASE("a field that is 0 on one hemisphere and 1 on the other shows both ends of the colour map", "[render]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(4);
  const render::RenderMesh m = test::render_mesh_of(sphere);
  render::ScalarLayer scalar;
  for (int v = 0; v < sphere.num_vertices(); ++v) scalar.value.push_back(sphere.position(v).y() > 0 ? 1.0 : 0.0);
  render::fit_scalar_range(scalar, false);
  REQUIRE(scalar.low == 0);
  REQUIRE(scalar.high == 1);
  render::Layers layers;
  layers.scalar = &scalar;
  for (render::ViewDirection view : {render::ViewDirection{90, 0}, render::ViewDirection{0, 0},
                                     render::ViewDirection{215, 10}}) {
    render::RenderOptions options = flat_options(view, 200);
    const render::Image image = render::render(m, layers, options);
    const render::Camera camera = render::view_tile(m, options, 0).camera;
    // Points well inside each hemisphere, on the side facing the viewer.
    Eigen::Vector3d toward = camera.toward_viewer();
    Eigen::Vector3d upper = (toward + Eigen::Vector3d(0, 1.2, 0)).normalized();
    Eigen::Vector3d lower = (toward - Eigen::Vector3d(0, 1.2, 0)).normalized();
    INFO("view " << view.azimuth << "," << view.elevation);
    CHECK(same_color(pixel_of(image, camera.project(upper)), render::diverging(1)));
    CHECK(same_color(pixel_of(image, camera.project(lower)), render::diverging(0)));
    CHECK(same_color(render::diverging(0.5), render::Color{0.969f, 0.969f, 0.969f, 1}, 0.01f));
  }
}

TEST_CASE("isolines darken the picture only near their levels", "[render]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(4);
  const render::RenderMesh m = test::render_mesh_of(sphere);
  render::ScalarLayer scalar;
  for (int v = 0; v < sphere.num_vertices(); ++v) scalar.value.push_back(sphere.position(v).y());
  scalar.low = -1;
  scalar.high = 1;
  scalar.isolines = 1;  // the level y = 0
  render::Layers layers;
  layers.scalar = &scalar;
  render::RenderOptions options = flat_options({0, 0}, 200);
  const render::Image image = render::render(m, layers, options);
  const render::Camera camera = render::view_tile(m, options, 0).camera;
  // The level may fall between pixel rows: the darkening summed across the
  // rows near it is that of a full line (width 1.5 px at 85 % towards dark grey).
  const Eigen::Vector3d on_level = camera.project({0, 0, 1});
  const double white = test::luminance(render::diverging(0.5));
  double darkening = 0;
  for (int dy = -3; dy <= 3; ++dy)
    darkening += white - test::luminance(pixel_of(image, on_level + Eigen::Vector3d(0, dy, 0)));
  CHECK(darkening > 0.8);
  CHECK(test::luminance(pixel_of(image, camera.project(Eigen::Vector3d(0, 0.3, 1).normalized()))) > 0.6);
}

TEST_CASE("arcs of a complex land on the pixels their vertices project to", "[render]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(4);
  const render::RenderMesh m = test::render_mesh_of(sphere);
  const io::Json doc = sphere_complex(sphere);
  const render::ComplexLayer complex =
      render::complex_layer_from_document(doc, "sphere.json", mesh::fingerprint(sphere), sphere.num_vertices());
  REQUIRE(complex.arc_paths.size() == 3);
  render::Layers layers;
  layers.complex = &complex;
  render::RenderOptions options = flat_options({0, 0}, 300);
  options.line_width = 3;
  const render::Image image = render::render(m, layers, options);
  const render::Camera camera = render::view_tile(m, options, 0).camera;
  int front_checked = 0, back_checked = 0;
  for (std::size_t a = 0; a < complex.arc_paths.size(); ++a) {
    const auto& path = complex.arc_paths[a];
    for (std::size_t k = 3; k + 3 < path.size(); ++k) {  // away from the node discs
      Eigen::Vector3d p = sphere.position(path[k]);
      double lum = test::luminance(pixel_of(image, camera.project(p)));
      if (p.z() > 0.3) {
        CHECK(lum < 0.15);
        ++front_checked;
      } else if (p.z() < -0.3 && std::abs(p.y()) < 0.8) {  // behind the sphere: hidden by the depth test
        CHECK(lum > 0.5);
        ++back_checked;
      }
    }
  }
  CHECK(front_checked >= 10);
  CHECK(back_checked >= 3);
  // The front saddle's disc, and the patches' tints left and right of it.
  CHECK(same_color(pixel_of(image, camera.project({0, 0, 1})), render::node_color(render::NodeType::Saddle)));
  CHECK(same_color(pixel_of(image, camera.project(Eigen::Vector3d(0.5, -0.3, 0.8).normalized())),
                   render::patch_tint(0)));
  CHECK(same_color(pixel_of(image, camera.project(Eigen::Vector3d(-0.5, -0.3, 0.8).normalized())),
                   render::patch_tint(1)));
}

TEST_CASE("a complex from another mesh or with broken arcs is refused", "[render]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(3);
  io::Json doc = sphere_complex(sphere);
  const std::string fp = mesh::fingerprint(sphere);
  CHECK_THROWS_AS(render::complex_layer_from_document(doc, "c.json", mesh::fingerprint(mesh::make_icosphere(2)),
                                                      sphere.num_vertices()),
                  InputError);
  io::Json broken = doc;
  broken["arcs"][0]["path"].erase(broken["arcs"][0]["path"].begin());
  CHECK_THROWS_AS(render::complex_layer_from_document(broken, "c.json", fp, sphere.num_vertices()), InputError);
  io::Json outside = doc;
  outside["nodes"][0]["vertex"] = sphere.num_vertices();
  CHECK_THROWS_AS(render::complex_layer_from_document(outside, "c.json", fp, sphere.num_vertices()), InputError);
  io::Json short_patch = doc;
  short_patch["vertex_patch"].erase(short_patch["vertex_patch"].begin());
  CHECK_THROWS_AS(render::complex_layer_from_document(short_patch, "c.json", fp, sphere.num_vertices()), InputError);
}

TEST_CASE("the parameterization layer shows checkers of (s, t) and marks flipped triangles", "[render]") {
  const int n = 21;
  const mesh::TriMesh grid = mesh::make_grid(n);  // [0,1]² in z = 0, seen face-on from +z
  const render::RenderMesh m = test::render_mesh_of(grid);
  // A synthetic parameterization document: one chart with (s, t) = (x, y), nested as relax may nest it.
  io::Json doc = {{"format", "ssq-param"}, {"version", 1}, {"mesh_fingerprint", mesh::fingerprint(grid)}};
  std::vector<io::Json> uv;
  for (int v = 0; v < grid.num_vertices(); ++v) uv.push_back({grid.position(v).x(), grid.position(v).y()});
  doc["parameterization"] = {{"vertex_patch", std::vector<int>(grid.num_vertices(), 0)}, {"uv", uv}};

  render::ParamLayer param =
      render::param_layer_from_document(doc, "p.json", mesh::fingerprint(grid), grid.num_vertices(), grid.num_faces());
  render::Layers layers;
  layers.param = &param;
  render::RenderOptions options = flat_options({0, 0}, 256);
  options.checker = 2;  // cells of 1/2 × 1/2
  const render::Camera camera = render::view_tile(m, options, 0).camera;
  auto count_red = [](const render::Image& image) {
    int red = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        render::Color c = image.color(x, y);
        red += c.r > 0.8f && c.g < 0.35f && c.b < 0.35f;
      }
    return red;
  };
  const render::Image good = render::render(m, layers, options);
  CHECK(count_red(good) == 0);
  const render::Color light = pixel_of(good, camera.project({0.25, 0.25, 0}));
  const render::Color dark = pixel_of(good, camera.project({0.75, 0.25, 0}));
  CHECK(same_color(light, pixel_of(good, camera.project({0.75, 0.75, 0}))));
  CHECK(same_color(dark, pixel_of(good, camera.project({0.25, 0.75, 0}))));
  CHECK(test::luminance(dark) < test::luminance(light) - 0.1);

  // Moving one interior vertex's coordinates far across its neighbours flips their triangles.
  int centre = (n / 2) * n + n / 2;
  param.uv[centre][0] += 3.0 / (n - 1);
  const render::Image flipped = render::render(m, layers, options);
  CHECK(count_red(flipped) > 50);

  // Null coordinates and another mesh's document.
  io::Json with_null = doc;
  with_null["parameterization"]["uv"][0] = nullptr;
  const int nv = grid.num_vertices(), nf = grid.num_faces();
  CHECK(render::param_layer_from_document(with_null, "p.json", mesh::fingerprint(grid), nv, nf).vertex_patch[0] == -1);
  CHECK_THROWS_AS(render::param_layer_from_document(doc, "p.json", "fnv1a64:0000000000000000", nv, nf), InputError);
  io::Json no_table = {{"format", "ssq-param"}, {"version", 1}};
  CHECK_THROWS_AS(render::param_layer_from_document(no_table, "p.json", "x", nv, nf), InputError);
}

TEST_CASE("the wireframe of a quad mesh draws polygon edges, not diagonals", "[render]") {
  const render::RenderMesh cube = render::make_render_mesh(test::cube_soup(), "cube");
  render::Layers layers;
  layers.wire = true;
  render::RenderOptions options = flat_options({20, 15}, 300);
  const render::Image image = render::render(cube, layers, options);
  const render::Camera camera = render::view_tile(cube, options, 0).camera;
  // Midpoint of a front edge is dark; the centre of the front face (on its diagonals) is not.
  CHECK(test::luminance(pixel_of(image, camera.project({0, 1, 1}))) < 0.6);
  CHECK(test::luminance(pixel_of(image, camera.project({0, 0, 1}))) > 0.7);
}

TEST_CASE("the same input gives the same bytes", "[render]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(3);
  const render::RenderMesh m = test::render_mesh_of(sphere);
  const io::Json doc = sphere_complex(sphere);
  const render::ComplexLayer complex =
      render::complex_layer_from_document(doc, "c.json", mesh::fingerprint(sphere), sphere.num_vertices());
  render::ScalarLayer scalar;
  for (int v = 0; v < sphere.num_vertices(); ++v) scalar.value.push_back(sphere.position(v).x());
  render::fit_scalar_range(scalar, true);
  scalar.isolines = 5;
  render::Layers layers{&scalar, &complex, nullptr, true};
  render::RenderOptions options;
  options.width = 160;
  options.height = 120;
  options.views = render::contact_sheet_views();
  const std::string a = render::encode_png(render::render(m, layers, options));
  const std::string b = render::encode_png(render::render(m, layers, options));
  CHECK(a == b);
  REQUIRE(a.size() > 8);
  CHECK(a.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
}

TEST_CASE("per-face chart coordinates (ssq-param) texture the triangles that straddle patches", "[render]") {
  const mesh::TriMesh grid = mesh::make_grid(10);  // columns at x = k/9: none on the split
  const render::RenderMesh m = test::render_mesh_of(grid);
  // Two charts split at x = 0.5; chart 1's coordinates are shifted by one unit so its cells are dark.
  auto chart_of = [](const Eigen::Vector3d& p) { return p.x() < 0.5 ? 0 : 1; };
  io::Json doc = {{"format", "ssq-param"}, {"version", 1}, {"mesh_fingerprint", mesh::fingerprint(grid)}};
  std::vector<int> vertex_patch;
  std::vector<io::Json> uv;
  for (int v = 0; v < grid.num_vertices(); ++v) {
    Eigen::Vector3d p = grid.position(v);
    vertex_patch.push_back(chart_of(p));
    uv.push_back({p.x() + chart_of(p), p.y()});
  }
  std::vector<int> face_patch;
  std::vector<std::vector<double>> face_uv;
  int straddling = -1;
  for (int f = 0; f < grid.num_faces(); ++f) {
    const Eigen::Vector3d centroid =
        (grid.position(grid.F()(f, 0)) + grid.position(grid.F()(f, 1)) + grid.position(grid.F()(f, 2))) / 3;
    const int chart = chart_of(centroid);
    std::vector<double> corners;
    bool mixed = false;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d p = grid.position(grid.F()(f, k));
      mixed = mixed || chart_of(p) != chart;
      corners.push_back(p.x() + chart);
      corners.push_back(p.y());
    }
    if (mixed && chart == 1 && straddling < 0) straddling = f;
    face_patch.push_back(chart);
    face_uv.push_back(corners);
  }
  REQUIRE(straddling >= 0);
  doc["vertex_patch"] = vertex_patch;
  doc["uv"] = uv;
  doc["face_patch"] = face_patch;
  doc["face_uv"] = face_uv;

  render::ParamLayer param = render::param_layer_from_document(doc, "p.json", mesh::fingerprint(grid),
                                                               grid.num_vertices(), grid.num_faces());
  REQUIRE(param.face_chart.size() == static_cast<std::size_t>(grid.num_faces()));
  render::Layers layers;
  layers.param = &param;
  render::RenderOptions options = flat_options({0, 0}, 220);
  options.checker = 1;
  const render::Camera camera = render::view_tile(m, options, 0).camera;
  const Eigen::Vector3d centroid = (grid.position(grid.F()(straddling, 0)) + grid.position(grid.F()(straddling, 1)) +
                                    grid.position(grid.F()(straddling, 2))) / 3;
  render::Color dark = render::patch_tint(1);
  dark = {dark.r * 0.72f, dark.g * 0.72f, dark.b * 0.72f, 1};
  CHECK(same_color(pixel_of(render::render(m, layers, options), camera.project(centroid)), dark));

  // Reversing one face's corners flips it, whatever its vertices say.
  std::swap(param.face_uv[straddling][2], param.face_uv[straddling][4]);
  std::swap(param.face_uv[straddling][3], param.face_uv[straddling][5]);
  const render::Color flipped = pixel_of(render::render(m, layers, options), camera.project(centroid));
  CHECK(flipped.r > 0.8f);
  CHECK(flipped.g < 0.4f);

  io::Json short_faces = doc;
  short_faces["face_uv"].erase(short_faces["face_uv"].begin());
  CHECK_THROWS_AS(render::param_layer_from_document(short_faces, "p.json", mesh::fingerprint(grid),
                                                    grid.num_vertices(), grid.num_faces()),
                  InputError);
}

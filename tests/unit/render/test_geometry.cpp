// The camera and the z-buffer: silhouettes of shapes with known areas.
#include <catch2/catch.hpp>
#include <cmath>

#include "render/render_fixtures.h"
#include "ssq/render/raster.h"
#include "ssq/util/errors.h"

using namespace ssq;

namespace {

render::RenderOptions coverage_options(const render::ViewDirection& view, int size) {
  render::RenderOptions options;
  options.width = options.height = size;
  options.views = {view};
  options.background = {0, 0, 0, 0};
  options.lighting = false;
  return options;
}

}  // namespace

TEST_CASE("a unit sphere covers pi r^2 pixels from any direction", "[render]") {
  const render::RenderMesh sphere = test::render_mesh_of(mesh::make_icosphere(5));
  for (render::ViewDirection view : {render::ViewDirection{0, 0}, render::ViewDirection{90, 0},
                                     render::ViewDirection{37, 61}, render::ViewDirection{200, -45},
                                     render::ViewDirection{0, 90}}) {
    render::RenderOptions options = coverage_options(view, 320);
    const render::Image image = render::render(sphere, {}, options);
    const double r = render::view_tile(sphere, options, 0).camera.pixels_per_unit();
    const double expected = M_PI * r * r;
    INFO("view " << view.azimuth << "," << view.elevation << ": radius " << r << " px");
    CHECK(test::covered_pixels(image) == Approx(expected).epsilon(0.01));
  }
}

TEST_CASE("a sphere's silhouette is the same for every supersampling factor", "[render]") {
  const render::RenderMesh sphere = test::render_mesh_of(mesh::make_icosphere(4));
  render::RenderOptions options = coverage_options({30, 20}, 200);
  options.supersample = 1;
  const double coarse = test::covered_pixels(render::render(sphere, {}, options));
  options.supersample = 4;
  const double fine = test::covered_pixels(render::render(sphere, {}, options));
  CHECK(fine == Approx(coarse).epsilon(0.01));
}

TEST_CASE("a cube seen along an axis is a square of side 2 units", "[render]") {
  const render::RenderMesh cube = render::make_render_mesh(test::cube_soup(), "cube");
  REQUIRE(cube.triangles.size() == 12);
  REQUIRE(cube.edges.size() == 12);  // the quads' edges, no diagonals
  for (render::ViewDirection view : {render::ViewDirection{0, 0}, render::ViewDirection{90, 0},
                                     render::ViewDirection{180, 0}, render::ViewDirection{0, 90},
                                     render::ViewDirection{0, -90}}) {
    render::RenderOptions options = coverage_options(view, 256);
    options.supersample = 1;
    const render::Image image = render::render(cube, {}, options);
    const double side = 2 * render::view_tile(cube, options, 0).camera.pixels_per_unit();
    INFO("view " << view.azimuth << "," << view.elevation << ": side " << side << " px");
    CHECK(test::covered_pixels(image) == Approx(side * side).epsilon(0.01));
    int x0 = image.width(), x1 = -1, y0 = image.height(), y1 = -1;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        if (image.at(x, y)[3] > 0.5f) {
          x0 = std::min(x0, x);
          x1 = std::max(x1, x);
          y0 = std::min(y0, y);
          y1 = std::max(y1, y);
        }
    CHECK(std::abs((x1 - x0 + 1) - side) <= 1.0);
    CHECK(std::abs((y1 - y0 + 1) - side) <= 1.0);
    // Centred in the picture.
    CHECK(std::abs((x0 + x1 + 1) / 2.0 - image.width() / 2.0) <= 1.0);
    CHECK(std::abs((y0 + y1 + 1) / 2.0 - image.height() / 2.0) <= 1.0);
  }
}

TEST_CASE("the camera puts the viewer where the view direction says", "[render]") {
  const render::Camera::Points box = test::cube_soup().V;
  render::Camera front = render::Camera::fit(box, {0, 0}, 100, 100);
  CHECK(front.toward_viewer().isApprox(Eigen::Vector3d(0, 0, 1)));
  // +x is to the right, +y up (smaller pixel row), +z nearer.
  CHECK(front.project({1, 0, 0}).x() > 50);
  CHECK(front.project({0, 1, 0}).y() < 50);
  CHECK(front.project({0, 0, 1}).z() < front.project({0, 0, -1}).z());
  render::Camera side = render::Camera::fit(box, {90, 0}, 100, 100);
  CHECK(side.toward_viewer().isApprox(Eigen::Vector3d(1, 0, 0)));
  render::Camera top = render::Camera::fit(box, {0, 90}, 100, 100);
  CHECK(top.toward_viewer().isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  CHECK(std::isfinite(top.project({0, 0, 1}).y()));
  // Fitted: the cube's front face spans the picture but for the 4 % margins.
  CHECK(front.project({-1, 0, 0}).x() == Approx(4));
  CHECK(front.project({1, 0, 0}).x() == Approx(96));
}

TEST_CASE("triangles sharing an edge cover each sample once", "[render]") {
  // Two triangles tiling a square whose diagonal passes through sample centres.
  render::ScreenPoints points{{0, 0, 0}, {8, 0, 0}, {8, 8, 0}, {0, 8, 0}};
  render::DepthBuffer both(8, 8), first(8, 8), second(8, 8);
  render::rasterize_triangles(points, {{0, 1, 2}, {0, 2, 3}}, both);
  render::rasterize_triangles(points, {{0, 1, 2}}, first);
  render::rasterize_triangles(points, {{0, 2, 3}}, second);
  int covered = 0, overlap = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      covered += both.triangle(x, y) >= 0;
      overlap += first.triangle(x, y) >= 0 && second.triangle(x, y) >= 0;
    }
  CHECK(covered == 64);
  CHECK(overlap == 0);
}

TEST_CASE("the z-buffer keeps the nearest surface", "[render]") {
  render::ScreenPoints points{{0, 0, 5}, {10, 0, 5}, {0, 10, 5}, {0, 0, 1}, {10, 0, 1}, {0, 10, 1}};
  render::DepthBuffer buffer(10, 10);
  render::rasterize_triangles(points, {{0, 1, 2}, {3, 4, 5}}, buffer);
  CHECK(buffer.triangle(2, 2) == 1);
  CHECK(buffer.depth(2, 2) == Approx(1));
  render::DepthBuffer reversed(10, 10);
  render::rasterize_triangles(points, {{3, 4, 5}, {0, 1, 2}}, reversed);
  CHECK(reversed.triangle(2, 2) == 0);
}

TEST_CASE("faces are two-sided and back faces are tinted", "[render]") {
  const render::RenderMesh grid = test::render_mesh_of(mesh::make_grid(5));  // z = 0, normal +z
  render::RenderOptions options = coverage_options({0, 0}, 64);
  const render::Color front = render::render(grid, {}, options).color(32, 32);
  options.views = {{180, 0}};
  const render::Color back = render::render(grid, {}, options).color(32, 32);
  CHECK(front.a == 1);
  CHECK(back.a == 1);  // drawn from behind too
  CHECK(std::abs(front.r - front.b) < 0.05f);  // neutral grey in front
  CHECK(back.r > back.g + 0.1f);               // warm tint behind
  CHECK(back.g > back.b + 0.1f);
}

TEST_CASE("meshes that cannot be drawn are refused", "[render]") {
  mesh::PolygonSoup soup = test::cube_soup();
  soup.V(3, 1) = std::nan("");
  CHECK_THROWS_AS(render::make_render_mesh(soup, "nan.obj"), InputError);
  soup = test::cube_soup();
  soup.faces.push_back({0, 1});
  CHECK_THROWS_AS(render::make_render_mesh(soup, "edge.obj"), InputError);
  soup = test::cube_soup();
  soup.faces.push_back({0, 1, 8});
  CHECK_THROWS_AS(render::make_render_mesh(soup, "range.obj"), InputError);
  soup.faces.clear();
  CHECK_THROWS_AS(render::make_render_mesh(soup, "empty.obj"), InputError);
  // Unused vertices are dropped, keeping the order of the others (as mesh::prepare_mesh numbers them).
  soup = test::cube_soup();
  soup.V.conservativeResize(9, 3);
  soup.V.row(8) = soup.V.row(0);
  soup.V.row(0) << 5, 5, 5;
  for (auto& face : soup.faces)
    for (int& v : face)
      if (v == 0) v = 8;
  const render::RenderMesh m = render::make_render_mesh(soup, "unused.obj");
  CHECK(m.V.rows() == 8);
  CHECK(m.render_vertex[0] == -1);
  CHECK(m.render_vertex[8] == 7);
  CHECK(render::per_render_vertex(m, {9, 1, 2, 3, 4, 5, 6, 7, 8})[0] == 1);
}

TEST_CASE("a focus draws only the faces near its centre, framed on its ball", "[render]") {
  const render::RenderMesh cube = render::make_render_mesh(test::cube_soup(), "cube");
  render::RenderOptions options = coverage_options({0, 0}, 240);
  options.supersample = 1;
  // Seen from +z: the front face's corners are √2 from its centre, the back
  // face's √6; the ball of radius 1.5 frames 3 units across.
  options.focus = render::Focus{{0, 0, 1}, 1.5};
  const render::Image image = render::render(cube, {}, options);
  const double ppu = render::view_tile(cube, options, 0).camera.pixels_per_unit();
  CHECK(ppu == Approx(240 * (1 - 2 * 0.04) / 3.0).epsilon(1e-9));
  CHECK(test::covered_pixels(image) == Approx(4 * ppu * ppu).epsilon(0.01));
  const render::Color outside = image.color(120, 120);
  CHECK(std::abs(outside.r - outside.b) < 0.05f);  // the front face, from outside
  // With the focus on the back face, the front face (no corner within 1.5) is
  // not drawn: from +z the cube is seen from inside, the back face's inner side tinted.
  options.focus = render::Focus{{0, 0, -1}, 1.5};
  const render::Color inside = render::render(cube, {}, options).color(120, 120);
  CHECK(inside.r > inside.g + 0.1f);
  CHECK(inside.g > inside.b + 0.1f);
  // A focus holding no vertex has nothing to show.
  options.focus = render::Focus{{0, 0, 0}, 0.5};
  CHECK_THROWS_AS(render::render(cube, {}, options), UsageError);
}

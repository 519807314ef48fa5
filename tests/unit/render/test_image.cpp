// Colours, compositing, PNG bytes, and the spectrum plot.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>

#include "ssq/render/colormap.h"
#include "ssq/render/image.h"
#include "ssq/render/raster.h"
#include "ssq/render/spectrum.h"
#include "ssq/util/errors.h"

using namespace ssq;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/ssq-render-" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("colours parse from names and hex", "[render]") {
  CHECK(render::parse_color("white").r == 1);
  CHECK(render::parse_color("transparent").a == 0);
  render::Color c = render::parse_color("#ff8000");
  CHECK(c.r == 1);
  CHECK(c.g == Approx(128.0 / 255));
  CHECK(c.b == 0);
  CHECK(render::parse_color("#00000080").a == Approx(128.0 / 255));
  CHECK_THROWS_AS(render::parse_color("#12345"), UsageError);
  CHECK_THROWS_AS(render::parse_color("mauve"), UsageError);
}

TEST_CASE("the diverging map runs blue, white, red and distinguishes patch ids", "[render]") {
  render::Color low = render::diverging(0), mid = render::diverging(0.5), high = render::diverging(1);
  CHECK(low.b > low.r);
  CHECK(high.r > high.b);
  CHECK(std::min({mid.r, mid.g, mid.b}) > 0.95f);
  CHECK(render::diverging(-3).b == low.b);
  for (int id = 0; id < 30; ++id) {
    render::Color a = render::patch_tint(id), b = render::patch_tint(id + 1);
    CHECK(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) > 0.05f);
  }
}

TEST_CASE("box filtering and opacity decide the PNG colour type", "[render]") {
  render::Image image(4, 2, {0, 0, 0, 0});
  image.set(0, 0, {1, 0, 0, 1});
  render::Image half = image.downsampled(2);
  REQUIRE(half.width() == 2);
  CHECK(half.at(0, 0)[3] == Approx(0.25));
  CHECK(half.color(0, 0).r == Approx(1));
  const std::string rgba = render::encode_png(image);
  CHECK(static_cast<unsigned char>(rgba[25]) == 6);  // IHDR colour type RGBA
  const std::string rgb = render::encode_png(render::Image(3, 3, {1, 1, 1, 1}));
  CHECK(static_cast<unsigned char>(rgb[25]) == 2);  // RGB
  CHECK(rgb.find("tIME") == std::string::npos);
  CHECK(rgb.find("tEXt") == std::string::npos);
}

TEST_CASE("anti-aliased lines have the width asked for", "[render]") {
  render::Image image(40, 40, {0, 0, 0, 0});
  render::draw_segment(image, nullptr, {5, 20, 0}, {35, 20, 0}, {{1, 1, 1, 1}, 4, 0});
  double sum = 0;
  for (int y = 0; y < 40; ++y) sum += image.at(20, y)[3];
  CHECK(sum == Approx(4).margin(0.05));
}

TEST_CASE("band tables are read from CSV and JSON", "[render]") {
  const std::string csv = write_temp("bands.csv", "index,eigenvalue,critical_points\n0,0,2\n1,2.5,6\n2,2.6,\n");
  render::SpectrumTable t = render::read_spectrum_table(csv);
  REQUIRE(t.index.size() == 3);
  CHECK(t.eigenvalue[1] == 2.5);
  CHECK(t.critical_points == std::vector<int>{2, 6, -1});

  CHECK(t.mass_adjusted.empty());
  CHECK_THROWS_AS(render::use_mass_adjusted(t, csv), InputError);
  const std::string band = write_temp(
      "band.json", R"({"format": "ssq-band", "rows": [{"index": 1, "eigenvalue": 4.0, "mass_adjusted_eigenvalue": 1.0,
                     "critical_points": 4}, {"index": 2, "eigenvalue": 8.0, "mass_adjusted_eigenvalue": 2.0,
                     "critical_points": 6}]})");
  t = render::read_spectrum_table(band);
  render::use_mass_adjusted(t, band);
  CHECK(t.eigenvalue == std::vector<double>{1.0, 2.0});
  CHECK(t.value_label == "mass-adjusted eigenvalue");

  const std::string reordered = write_temp("reordered.csv", "# a comment\ncount,lambda,index\n8,1.5,4\n");
  t = render::read_spectrum_table(reordered);
  CHECK(t.index == std::vector<int>{4});
  CHECK(t.critical_points == std::vector<int>{8});

  const std::string rows =
      write_temp("bands.json", R"({"bands": [{"index": 3, "eigenvalue": 1.0, "critical_points": 10}]})");
  t = render::read_spectrum_table(rows);
  CHECK(t.index == std::vector<int>{3});
  CHECK(t.critical_points == std::vector<int>{10});

  const std::string columns = write_temp("columns.json", R"({"eigenvalues": [0, 1, 4], "critical_points": [2, 4, 8]})");
  t = render::read_spectrum_table(columns);
  CHECK(t.eigenvalue == std::vector<double>{0, 1, 4});

  render::SpectrumTable spectrum{{0, 1, 2, 3}, {0, 1, 2, 3}, {}};
  render::merge_counts(spectrum, t);
  CHECK(spectrum.critical_points == std::vector<int>{2, 4, 8, -1});

  CHECK_THROWS_AS(render::read_spectrum_table(write_temp("bad.csv", "index,eigenvalue\n0,abc\n")), InputError);
  CHECK_THROWS_AS(render::read_spectrum_table(write_temp("none.json", R"({"x": 1})")), InputError);
}

TEST_CASE("the spectrum plot draws one point per eigenvalue and a second panel for counts", "[render]") {
  render::SpectrumTable t{{0, 1, 2, 3, 4}, {0, 1, 1, 3, 4.5}, {}};
  const render::Color white{1, 1, 1, 1};
  std::string svg = render::spectrum_svg(t, 600, 400, white);
  auto count = [&](const std::string& what) {
    int n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count("<circle") == 5);
  CHECK(count("<polyline") == 1);
  CHECK(svg.find(">eigenvalue<") != std::string::npos);
  t.critical_points = {2, 4, 4, 8, -1};
  svg = render::spectrum_svg(t, 600, 400, white);
  CHECK(count("<circle") == 5 + 4);
  CHECK(count("<polyline") == 2);
  CHECK(svg.find(">critical points<") != std::string::npos);
  CHECK(render::encode_png(render::spectrum_image(t, 300, 200, white)) ==
        render::encode_png(render::spectrum_image(t, 300, 200, white)));
}

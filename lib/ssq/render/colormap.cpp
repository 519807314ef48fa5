#include "ssq/render/colormap.h"

#include <algorithm>
#include <cmath>

namespace ssq::render {
namespace {

// ColorBrewer RdBu (9 classes), reversed so that low values are blue.
constexpr float kDiverging[9][3] = {
    {0x21, 0x66, 0xac}, {0x43, 0x93, 0xc3}, {0x92, 0xc5, 0xde}, {0xd1, 0xe5, 0xf0}, {0xf7, 0xf7, 0xf7},
    {0xfd, 0xdb, 0xc7}, {0xf4, 0xa5, 0x82}, {0xd6, 0x60, 0x4d}, {0xb2, 0x18, 0x2b},
};

Color hsv(double h, double s, double v) {
  h = (h - std::floor(h)) * 6.0;
  int sector = static_cast<int>(h) % 6;
  double f = h - std::floor(h);
  double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  return {static_cast<float>(rgb[sector][0]), static_cast<float>(rgb[sector][1]), static_cast<float>(rgb[sector][2]),
          1};
}

}  // namespace

Color diverging(double t) {
  if (!(t >= 0)) t = 0;  // also maps NaN to the low end
  if (t > 1) t = 1;
  double x = t * 8.0;
  int i = std::min(7, static_cast<int>(x));
  float f = static_cast<float>(x - i);
  Color a{kDiverging[i][0] / 255.0f, kDiverging[i][1] / 255.0f, kDiverging[i][2] / 255.0f, 1};
  Color b{kDiverging[i + 1][0] / 255.0f, kDiverging[i + 1][1] / 255.0f, kDiverging[i + 1][2] / 255.0f, 1};
  return mix(a, b, f);
}

Color patch_tint(int id) {
  if (id < 0) return {0.75f, 0.75f, 0.75f, 1};
  constexpr double kGoldenRatioConjugate = 0.6180339887498949;
  double hue = 0.13 + kGoldenRatioConjugate * id;
  // Alternate saturation and value too, so that ids whose hues nearly repeat still differ.
  double saturation = (id % 2 == 0) ? 0.45 : 0.30;
  double value = (id % 3 == 0) ? 0.97 : (id % 3 == 1 ? 0.88 : 0.93);
  return hsv(hue, saturation, value);
}

Color node_color(NodeType type) {
  switch (type) {
    case NodeType::Minimum: return {0.10f, 0.25f, 0.95f, 1};
    case NodeType::Maximum: return {0.90f, 0.08f, 0.08f, 1};
    case NodeType::Saddle: return {0.55f, 0.85f, 0.10f, 1};
  }
  return {0, 0, 0, 1};
}

}  // namespace ssq::render

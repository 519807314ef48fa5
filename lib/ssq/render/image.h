#pragma once
// Colours, an RGBA image and its PNG encoding. Everything here is
// deterministic: the same pixels always give the same bytes.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace ssq::render {

// Non-premultiplied colour, each channel in [0, 1] (sRGB values, no gamma math).
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

// A channel in [0, 1] as an 8-bit value (clamped, rounded), as PNG, SVG and PLY colours store it.
inline unsigned char to_byte(float x) { return static_cast<unsigned char>(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f); }

inline Color mix(const Color& x, const Color& y, float t) {
  return {x.r + (y.r - x.r) * t, x.g + (y.g - x.g) * t, x.b + (y.b - x.b) * t, x.a + (y.a - x.a) * t};
}

// Parses "white", "black", "grey"/"gray", "transparent", "#rrggbb" or "#rrggbbaa".
// \throw UsageError naming the text otherwise.
Color parse_color(const std::string& text);

// Row-major RGBA image, row 0 at the top; pixels are premultiplied by alpha so
// that box filtering and compositing are plain weighted sums.
class Image {
 public:
  Image() = default;
  Image(int width, int height, const Color& fill);

  int width() const { return width_; }
  int height() const { return height_; }
  // Premultiplied RGBA of pixel (x, y).
  float* at(int x, int y) { return pixels_[static_cast<std::size_t>(y) * width_ + x].data(); }
  const float* at(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x].data(); }
  // The non-premultiplied colour of pixel (x, y).
  Color color(int x, int y) const;
  // Composites `c` with coverage `alpha` ∈ [0, 1] over pixel (x, y).
  void blend(int x, int y, const Color& c, float alpha);
  void set(int x, int y, const Color& c);
  // Copies `tile` with its top-left corner at (x0, y0), clipped to this image.
  void paste(const Image& tile, int x0, int y0);
  // Averages factor × factor blocks (the resolve step of supersampling).
  // \pre width and height are multiples of factor.
  Image downsampled(int factor) const;
  // True when every pixel is opaque.
  bool opaque() const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::array<float, 4>> pixels_;
};

// 8-bit PNG bytes: RGB when the image is opaque, RGBA otherwise. No time, text or gamma chunks, fixed compression
// settings, so identical images give identical files.
// \throw IoError if libpng fails.
std::string encode_png(const Image& image);

}  // namespace ssq::render

#include "ssq/render/image.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstring>

#include "ssq/util/errors.h"

namespace ssq::render {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

struct PngSink {
  std::string bytes;
  std::string error;
};

extern "C" void png_sink_write(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  sink->bytes.append(reinterpret_cast<const char*>(data), length);
}
extern "C" void png_sink_flush(png_structp) {}
extern "C" void png_sink_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  sink->error = message;
  png_longjmp(png, 1);
}
extern "C" void png_sink_warning(png_structp, png_const_charp) {}

// Kept free of C++ objects with destructors between setjmp and longjmp.
bool encode_rows(PngSink* sink, png_bytep* rows, int width, int height, bool alpha) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, png_sink_error, png_sink_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, png_sink_write, png_sink_flush);
  png_set_compression_level(png, 6);
  png_set_filter(png, 0, PNG_FILTER_PAETH);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Color parse_color(const std::string& text) {
  std::string t;
  for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "white") return {1, 1, 1, 1};
  if (t == "black") return {0, 0, 0, 1};
  if (t == "grey" || t == "gray") return {0.5f, 0.5f, 0.5f, 1};
  if (t == "transparent" || t == "none") return {0, 0, 0, 0};
  if (!t.empty() && t[0] == '#' && (t.size() == 7 || t.size() == 9)) {
    float channel[4] = {0, 0, 0, 1};
    bool ok = true;
    for (std::size_t i = 1, k = 0; i + 1 < t.size(); i += 2, ++k) {
      int hi = hex_digit(t[i]), lo = hex_digit(t[i + 1]);
      if (hi < 0 || lo < 0) ok = false;
      channel[k] = static_cast<float>(hi * 16 + lo) / 255.0f;
    }
    if (ok) return {channel[0], channel[1], channel[2], channel[3]};
  }
  throw UsageError("colour '" + text + "' is not white, black, grey, transparent, #rrggbb or #rrggbbaa");
}

Image::Image(int width, int height, const Color& fill)
    : width_(width),
      height_(height),
      pixels_(static_cast<std::size_t>(width) * height, {fill.r * fill.a, fill.g * fill.a, fill.b * fill.a, fill.a}) {}

Color Image::color(int x, int y) const {
  const float* p = at(x, y);
  if (p[3] <= 0) return {0, 0, 0, 0};
  return {p[0] / p[3], p[1] / p[3], p[2] / p[3], p[3]};
}

void Image::blend(int x, int y, const Color& c, float alpha) {
  float a = std::clamp(alpha, 0.0f, 1.0f) * c.a;
  float* p = at(x, y);
  p[0] = c.r * a + p[0] * (1 - a);
  p[1] = c.g * a + p[1] * (1 - a);
  p[2] = c.b * a + p[2] * (1 - a);
  p[3] = a + p[3] * (1 - a);
}

void Image::set(int x, int y, const Color& c) {
  float* p = at(x, y);
  p[0] = c.r * c.a;
  p[1] = c.g * c.a;
  p[2] = c.b * c.a;
  p[3] = c.a;
}

void Image::paste(const Image& tile, int x0, int y0) {
  for (int y = 0; y < tile.height(); ++y)
    for (int x = 0; x < tile.width(); ++x) {
      int X = x0 + x, Y = y0 + y;
      if (X < 0 || Y < 0 || X >= width_ || Y >= height_) continue;
      std::memcpy(at(X, Y), tile.at(x, y), 4 * sizeof(float));
    }
}

Image Image::downsampled(int factor) const {
  if (factor <= 1) return *this;
  Image out(width_ / factor, height_ / factor, {0, 0, 0, 0});
  float weight = 1.0f / static_cast<float>(factor * factor);
  for (int y = 0; y < out.height_; ++y)
    for (int x = 0; x < out.width_; ++x) {
      float sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < factor; ++dy)
        for (int dx = 0; dx < factor; ++dx) {
          const float* p = at(x * factor + dx, y * factor + dy);
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      float* q = out.at(x, y);
      for (int c = 0; c < 4; ++c) q[c] = sum[c] * weight;
    }
  return out;
}

bool Image::opaque() const {
  for (const auto& p : pixels_)
    if (p[3] < 1.0f - 0.5f / 255.0f) return false;
  return true;
}

std::string encode_png(const Image& image) {
  if (image.width() <= 0 || image.height() <= 0) throw IoError("cannot encode an empty image as PNG");
  bool alpha = !image.opaque();
  int channels = alpha ? 4 : 3;
  std::vector<unsigned char> data(static_cast<std::size_t>(image.width()) * image.height() * channels);
  std::vector<png_bytep> rows(image.height());
  for (int y = 0; y < image.height(); ++y) {
    unsigned char* row = &data[static_cast<std::size_t>(y) * image.width() * channels];
    rows[y] = row;
    for (int x = 0; x < image.width(); ++x) {
      Color c = image.color(x, y);
      row[channels * x] = to_byte(c.r);
      row[channels * x + 1] = to_byte(c.g);
      row[channels * x + 2] = to_byte(c.b);
      if (alpha) row[channels * x + 3] = to_byte(c.a);
    }
  }
  PngSink sink;
  if (!encode_rows(&sink, rows.data(), image.width(), image.height(), alpha))
    throw IoError("PNG encoding failed: " + (sink.error.empty() ? std::string("out of memory") : sink.error));
  return sink.bytes;
}

}  // namespace ssq::render

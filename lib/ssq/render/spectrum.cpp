#include "ssq/render/spectrum.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "ssq/io/file.h"
#include "ssq/io/json_document.h"
#include "ssq/render/raster.h"
#include "ssq/spectral/eigen_file.h"
#include "ssq/util/errors.h"

namespace ssq::render {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
  throw InputError(source + ": " + problem);
}

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool parse_number(const std::string& text, double& value) {
  std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  value = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(value);
}

enum Column { kIndex, kEigenvalue, kCount, kMassAdjusted, kOther };

Column column_of(const std::string& name) {
  std::string n = lower(trim(name));
  if (n == "index" || n == "i" || n == "vector") return kIndex;
  if (n == "eigenvalue" || n == "lambda" || n == "eigenvalues") return kEigenvalue;
  if (n == "mass_adjusted_eigenvalue" || n == "mass_adjusted_eigenvalues" || n == "mass_adjusted") return kMassAdjusted;
  if (n == "critical_points" || n == "count" || n == "critical_point_count" || n == "criticalpoints") return kCount;
  return kOther;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

SpectrumTable parse_csv(const std::string& text, const std::string& source) {
  SpectrumTable table;
  std::vector<Column> columns{kIndex, kEigenvalue, kCount};
  std::stringstream in(text);
  std::string line;
  int line_number = 0;
  bool first = true;
  bool has_counts = false;
  while (std::getline(in, line)) {
    ++line_number;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells = split_csv(line);
    double probe;
    if (first && !parse_number(cells[0], probe)) {  // a header row
      columns.clear();
      for (const auto& c : cells) columns.push_back(column_of(c));
      if (std::find(columns.begin(), columns.end(), kEigenvalue) == columns.end())
        fail(source, "line " + std::to_string(line_number) + ": the header names no eigenvalue column");
      first = false;
      continue;
    }
    first = false;
    double index = static_cast<double>(table.index.size()), lambda = NAN, count = -1, adjusted = NAN;
    for (std::size_t k = 0; k < cells.size() && k < columns.size(); ++k) {
      if (columns[k] == kOther) continue;
      double x;
      bool empty_count = columns[k] == kCount && trim(cells[k]).empty();
      if (empty_count) continue;
      if (!parse_number(cells[k], x))
        fail(source, "line " + std::to_string(line_number) + ": '" + trim(cells[k]) + "' is not a number");
      if (columns[k] == kIndex) index = x;
      if (columns[k] == kEigenvalue) lambda = x;
      if (columns[k] == kMassAdjusted) adjusted = x;
      if (columns[k] == kCount) {
        count = x;
        has_counts = true;
      }
    }
    if (std::isnan(lambda)) fail(source, "line " + std::to_string(line_number) + ": no eigenvalue");
    table.index.push_back(static_cast<int>(index));
    table.eigenvalue.push_back(lambda);
    table.critical_points.push_back(static_cast<int>(count));
    table.mass_adjusted.push_back(adjusted);
  }
  if (!has_counts) table.critical_points.clear();
  if (std::find(columns.begin(), columns.end(), kMassAdjusted) == columns.end()) table.mass_adjusted.clear();
  return table;
}

SpectrumTable parse_json_rows(const io::Json& rows, const std::string& source) {
  SpectrumTable table;
  bool has_counts = false, has_adjusted = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const io::Json& row = rows[i];
    if (!row.is_object()) fail(source, "row " + std::to_string(i) + " is not an object");
    int index = static_cast<int>(i), count = -1;
    double lambda = NAN, adjusted = NAN;
    for (const auto& [key, value] : row.items()) {
      Column c = column_of(key);
      if (c == kOther || !value.is_number()) continue;
      if (c == kIndex) index = value.get<int>();
      if (c == kEigenvalue) lambda = value.get<double>();
      if (c == kMassAdjusted) {
        adjusted = value.get<double>();
        has_adjusted = true;
      }
      if (c == kCount) {
        count = value.get<int>();
        has_counts = true;
      }
    }
    if (std::isnan(lambda)) fail(source, "row " + std::to_string(i) + " has no eigenvalue");
    table.index.push_back(index);
    table.eigenvalue.push_back(lambda);
    table.critical_points.push_back(count);
    table.mass_adjusted.push_back(adjusted);
  }
  if (!has_counts) table.critical_points.clear();
  if (!has_adjusted) table.mass_adjusted.clear();
  return table;
}

SpectrumTable parse_json_table(const io::Json& doc, const std::string& source) {
  if (doc.is_array()) return parse_json_rows(doc, source);
  if (!doc.is_object()) fail(source, "is neither an eigen file nor a table");
  for (const auto& [key, value] : doc.items())
    if (value.is_array() && !value.empty() && value[0].is_object()) return parse_json_rows(value, source);
  // Parallel arrays.
  const io::Json* lambdas = nullptr;
  const io::Json* counts = nullptr;
  const io::Json* indices = nullptr;
  const io::Json* adjusted = nullptr;
  for (const auto& [key, value] : doc.items()) {
    if (!value.is_array()) continue;
    Column c = column_of(key);
    if (c == kEigenvalue) lambdas = &value;
    if (c == kMassAdjusted) adjusted = &value;
    if (c == kCount) counts = &value;
    if (c == kIndex) indices = &value;
  }
  if (!lambdas) fail(source, "holds no eigenvalues");
  SpectrumTable table;
  for (std::size_t i = 0; i < lambdas->size(); ++i) {
    table.index.push_back(indices && i < indices->size() ? (*indices)[i].get<int>() : static_cast<int>(i));
    table.eigenvalue.push_back((*lambdas)[i].get<double>());
    if (counts) table.critical_points.push_back(i < counts->size() ? (*counts)[i].get<int>() : -1);
    if (adjusted) table.mass_adjusted.push_back(i < adjusted->size() ? (*adjusted)[i].get<double>() : NAN);
  }
  return table;
}

// Round tick positions covering [lo, hi]: steps of 1, 2 or 5 times a power of ten.
std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1;
  double raw = (hi - lo) / std::max(1, target);
  double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0 : t);
  return ticks;
}

std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

struct Primitive {
  enum Kind { Line, Polyline, Dot, Text } kind = Line;
  std::vector<Eigen::Vector2d> points;
  Color color;
  double width = 1;   // line width, dot radius or font size
  std::string text;   // for Text
  std::string anchor = "middle";
  bool vertical = false;
  double max_length = 0;  // text squeezed to this length when longer; 0: no limit
};

Primitive line(Eigen::Vector2d a, Eigen::Vector2d b, const Color& color, double width) {
  Primitive p;
  p.points = {a, b};
  p.color = color;
  p.width = width;
  return p;
}

Primitive dot(Eigen::Vector2d at, const Color& color, double radius) {
  Primitive p = line(at, at, color, radius);
  p.kind = Primitive::Dot;
  p.points.resize(1);
  return p;
}

Primitive label(Eigen::Vector2d at, const Color& color, double size, std::string text,
                std::string anchor = "middle", bool vertical = false) {
  Primitive p = dot(at, color, size);
  p.kind = Primitive::Text;
  p.text = std::move(text);
  p.anchor = std::move(anchor);
  p.vertical = vertical;
  return p;
}

std::string hex(const Color& c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", to_byte(c.r), to_byte(c.g), to_byte(c.b));
  return text;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// One panel: y against index, with axes, ticks and labels.
void add_panel(std::vector<Primitive>& out, const std::vector<int>& index, const std::vector<double>& y,
               double left, double top, double right, double bottom, const std::string& y_label,
               const std::string& x_label, const Color& color, bool integer_y) {
  const Color axis{0.15f, 0.15f, 0.15f, 1}, grid{0.85f, 0.85f, 0.85f, 1};
  std::vector<double> xs;
  std::vector<double> ys;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (std::isfinite(y[i])) {
      xs.push_back(index[i]);
      ys.push_back(y[i]);
    }
  // Every panel spans all indices of the table, so that stacked panels line up.
  double x_lo = index.empty() ? 0 : *std::min_element(index.begin(), index.end());
  double x_hi = index.empty() ? 1 : *std::max_element(index.begin(), index.end());
  double y_lo = ys.empty() ? 0 : std::min(0.0, *std::min_element(ys.begin(), ys.end()));
  double y_hi = ys.empty() ? 1 : *std::max_element(ys.begin(), ys.end());
  if (!(x_hi > x_lo)) x_hi = x_lo + 1;
  if (!(y_hi > y_lo)) y_hi = y_lo + 1;
  std::vector<double> xt = nice_ticks(x_lo, x_hi, 8), yt = nice_ticks(y_lo, y_hi, 5);
  if (integer_y) yt.erase(std::remove_if(yt.begin(), yt.end(), [](double t) { return t != std::round(t); }), yt.end());
  y_hi = std::max(y_hi, yt.empty() ? y_hi : yt.back());
  const double inset = 8;  // keeps the end points off the axes
  auto px = [&](double x) { return left + inset + (x - x_lo) / (x_hi - x_lo) * (right - left - 2 * inset); };
  auto py = [&](double v) { return bottom - (v - y_lo) / (y_hi - y_lo) * (bottom - top); };
  for (double t : yt) {
    out.push_back(line({left, py(t)}, {right, py(t)}, grid, 1));
    out.push_back(line({left - 6, py(t)}, {left, py(t)}, axis, 1.5));
    out.push_back(label({left - 9, py(t) + 4}, axis, 12, format_number(t), "end"));
  }
  for (double t : xt) {
    out.push_back(line({px(t), bottom}, {px(t), bottom + 6}, axis, 1.5));
    out.push_back(label({px(t), bottom + 20}, axis, 12, format_number(t)));
  }
  out.push_back(line({left, top}, {left, bottom}, axis, 1.5));
  out.push_back(line({left, bottom}, {right, bottom}, axis, 1.5));
  Primitive curve = line({0, 0}, {0, 0}, color, 2);
  curve.kind = Primitive::Polyline;
  curve.points.clear();
  for (std::size_t i = 0; i < xs.size(); ++i) curve.points.push_back({px(xs[i]), py(ys[i])});
  out.push_back(curve);
  for (const auto& p : curve.points) out.push_back(dot(p, color, 3));
  out.push_back(label({left - 52, (top + bottom) / 2}, axis, 13, y_label, "middle", true));
  out.back().max_length = bottom - top;
  if (!x_label.empty()) out.push_back(label({(left + right) / 2, bottom + 38}, axis, 13, x_label));
}

std::vector<Primitive> layout(const SpectrumTable& table, int width, int height) {
  std::vector<Primitive> out;
  bool counts = false;
  for (int c : table.critical_points) counts = counts || c >= 0;
  const double left = 78, right = width - 20, top = 20, bottom = height - 50;
  const Color blue{0.13f, 0.40f, 0.67f, 1}, red{0.70f, 0.09f, 0.17f, 1};
  if (!counts) {
    add_panel(out, table.index, table.eigenvalue, left, top, right, bottom, table.value_label, "index", blue, false);
    return out;
  }
  std::vector<double> count(table.critical_points.size());
  for (std::size_t i = 0; i < count.size(); ++i)
    count[i] = table.critical_points[i] >= 0 ? table.critical_points[i] : NAN;
  double middle = (top + bottom) / 2;
  add_panel(out, table.index, table.eigenvalue, left, top, right, middle - 30, table.value_label, "", blue, false);
  add_panel(out, table.index, count, left, middle + 10, right, bottom, "critical points", "index", red, true);
  return out;
}

// A 5×7 bitmap font for the PNG plot's labels: digits, signs and the lower-case
// letters of the axis titles. Each glyph is seven rows, bit 4 the leftmost column.
struct Glyph {
  char c;
  unsigned char rows[7];
};
constexpr Glyph kFont[] = {
    {'0', {0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e}}, {'1', {0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e}},
    {'2', {0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f}}, {'3', {0x1f, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0e}},
    {'4', {0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02}}, {'5', {0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e}},
    {'6', {0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e}}, {'7', {0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e}}, {'9', {0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0c, 0x0c}}, {'-', {0x00, 0x00, 0x00, 0x1f, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1f, 0x04, 0x04, 0x00}}, {'a', {0x00, 0x00, 0x0e, 0x01, 0x0f, 0x11, 0x0f}},
    {'c', {0x00, 0x00, 0x0e, 0x10, 0x10, 0x11, 0x0e}}, {'d', {0x01, 0x01, 0x0d, 0x13, 0x11, 0x11, 0x0f}},
    {'e', {0x00, 0x00, 0x0e, 0x11, 0x1f, 0x10, 0x0e}}, {'g', {0x00, 0x0f, 0x11, 0x11, 0x0f, 0x01, 0x0e}},
    {'i', {0x04, 0x00, 0x0c, 0x04, 0x04, 0x04, 0x0e}}, {'j', {0x02, 0x00, 0x06, 0x02, 0x02, 0x12, 0x0c}},
    {'m', {0x00, 0x00, 0x1a, 0x15, 0x15, 0x11, 0x11}}, {'l', {0x0c, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0e}},
    {'n', {0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11}}, {'o', {0x00, 0x00, 0x0e, 0x11, 0x11, 0x11, 0x0e}},
    {'p', {0x00, 0x00, 0x1e, 0x11, 0x1e, 0x10, 0x10}}, {'r', {0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}},
    {'s', {0x00, 0x00, 0x0e, 0x10, 0x0e, 0x01, 0x1e}}, {'t', {0x08, 0x08, 0x1c, 0x08, 0x08, 0x09, 0x06}},
    {'u', {0x00, 0x00, 0x11, 0x11, 0x11, 0x13, 0x0d}}, {'v', {0x00, 0x00, 0x11, 0x11, 0x11, 0x0a, 0x04}},
    {'x', {0x00, 0x00, 0x11, 0x0a, 0x04, 0x0a, 0x11}},
};

const Glyph* glyph(char c) {
  for (const Glyph& g : kFont)
    if (g.c == c) return &g;
  return nullptr;  // drawn as a space
}

// Text with its baseline at `at`, anchored at its start, middle or end; vertical
// text reads bottom to top with `at` on its (rotated) baseline.
void draw_text(Image& image, const Eigen::Vector2d& at, const std::string& text, double size, const Color& color,
               const std::string& anchor, bool vertical, double max_length) {
  int scale = std::max(1, static_cast<int>(std::lround(size / 8)));
  while (scale > 1 && max_length > 0 && 6.0 * scale * static_cast<double>(text.size()) > max_length) --scale;
  const double advance = 6.0 * scale, width = advance * static_cast<double>(text.size()) - scale;
  double start = anchor == "end" ? -width : anchor == "middle" ? -width / 2 : 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const Glyph* g = glyph(text[i]);
    if (!g) continue;
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col) {
        if (!(g->rows[row] >> (4 - col) & 1)) continue;
        // Offsets of this font pixel along and across the baseline.
        const double along = start + advance * static_cast<double>(i) + col * scale;
        const double above = (7 - row) * scale;
        for (int dy = 0; dy < scale; ++dy)
          for (int dx = 0; dx < scale; ++dx) {
            const double u = along + dx, v = above - dy;
            const int x = static_cast<int>(std::floor(vertical ? at.x() - v : at.x() + u));
            const int y = static_cast<int>(std::floor(vertical ? at.y() - u : at.y() - v));
            if (x >= 0 && y >= 0 && x < image.width() && y < image.height()) image.blend(x, y, color, 1);
          }
      }
  }
}

}  // namespace

SpectrumTable read_spectrum_table(const std::string& path) {
  std::string source = io::display_name(path);
  std::string text = io::read_file(path);
  std::string start = trim(text.substr(0, 64));
  SpectrumTable table;
  if (!start.empty() && (start[0] == '{' || start[0] == '[')) {
    // An eigen file is recognised from its first line (the binary encoding has only that line as JSON).
    const io::Json first_line = io::Json::parse(text.substr(0, text.find('\n')), nullptr, false);
    if (first_line.is_object() && first_line.value("format", "") == "ssq-eigs") {
      const spectral::EigenFile eigs = spectral::parse_eigen_file(text, source);
      for (int i = 0; i < eigs.eigenvalues.size(); ++i) {
        table.index.push_back(i);
        table.eigenvalue.push_back(eigs.eigenvalues(i));
      }
    } else {
      io::Json doc;
      try {
        doc = io::Json::parse(text);
      } catch (const io::Json::parse_error& e) {
        fail(source, std::string("not JSON: ") + e.what());
      }
      try {
        table = parse_json_table(doc, source);
      } catch (const io::Json::exception& e) {
        fail(source, e.what());
      }
    }
  } else {
    table = parse_csv(text, source);
  }
  if (table.index.empty()) fail(source, "holds no eigenvalues");
  return table;
}

void use_mass_adjusted(SpectrumTable& table, const std::string& source) {
  if (table.mass_adjusted.empty()) fail(source, "has no mass_adjusted_eigenvalue column");
  table.eigenvalue = table.mass_adjusted;
  table.value_label = "mass-adjusted eigenvalue";
}

void merge_counts(SpectrumTable& spectrum, const SpectrumTable& counts) {
  std::map<int, int> count_of;
  for (std::size_t i = 0; i < counts.index.size() && i < counts.critical_points.size(); ++i)
    count_of[counts.index[i]] = counts.critical_points[i];
  spectrum.critical_points.assign(spectrum.index.size(), -1);
  for (std::size_t i = 0; i < spectrum.index.size(); ++i) {
    auto it = count_of.find(spectrum.index[i]);
    if (it != count_of.end()) {
      spectrum.critical_points[i] = it->second;
      count_of.erase(it);
    }
  }
  for (std::size_t i = 0; i < counts.index.size(); ++i)
    if (count_of.count(counts.index[i])) {
      spectrum.index.push_back(counts.index[i]);
      spectrum.eigenvalue.push_back(counts.eigenvalue[i]);
      spectrum.critical_points.push_back(counts.critical_points.empty() ? -1 : counts.critical_points[i]);
    }
}

std::string spectrum_svg(const SpectrumTable& table, int width, int height, const Color& background) {
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\">\n";
  if (background.a > 0)
    svg << "<rect width=\"100%\" height=\"100%\" fill=\"" << hex(background) << "\"/>\n";
  auto num = [](double x) { return format_number(std::round(x * 100) / 100); };
  for (const auto& p : layout(table, width, height)) {
    switch (p.kind) {
      case Primitive::Line:
        svg << "<line x1=\"" << num(p.points[0].x()) << "\" y1=\"" << num(p.points[0].y()) << "\" x2=\""
            << num(p.points[1].x()) << "\" y2=\"" << num(p.points[1].y()) << "\" stroke=\"" << hex(p.color)
            << "\" stroke-width=\"" << num(p.width) << "\"/>\n";
        break;
      case Primitive::Polyline:
        svg << "<polyline fill=\"none\" stroke=\"" << hex(p.color) << "\" stroke-width=\"" << num(p.width)
            << "\" points=\"";
        for (std::size_t i = 0; i < p.points.size(); ++i)
          svg << (i ? " " : "") << num(p.points[i].x()) << ',' << num(p.points[i].y());
        svg << "\"/>\n";
        break;
      case Primitive::Dot:
        svg << "<circle cx=\"" << num(p.points[0].x()) << "\" cy=\"" << num(p.points[0].y()) << "\" r=\""
            << num(p.width) << "\" fill=\"" << hex(p.color) << "\"/>\n";
        break;
      case Primitive::Text:
        svg << "<text x=\"" << num(p.points[0].x()) << "\" y=\"" << num(p.points[0].y()) << "\" font-size=\""
            << num(p.width) << "\" fill=\"" << hex(p.color) << "\" text-anchor=\"" << p.anchor << '"';
        if (p.vertical)
          svg << " transform=\"rotate(-90 " << num(p.points[0].x()) << ' ' << num(p.points[0].y()) << ")\"";
        // About 0.6 em per character in a sans-serif font: squeeze labels that would not fit.
        if (p.max_length > 0 && 0.6 * p.width * static_cast<double>(p.text.size()) > p.max_length)
          svg << " textLength=\"" << num(p.max_length) << "\" lengthAdjust=\"spacingAndGlyphs\"";
        svg << '>' << xml_escape(p.text) << "</text>\n";
        break;
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

Image spectrum_image(const SpectrumTable& table, int width, int height, const Color& background) {
  Image image(width, height, background);
  auto at = [](const Eigen::Vector2d& p) { return Eigen::Vector3d(p.x(), p.y(), 0); };
  for (const auto& p : layout(table, width, height)) {
    LineStyle style{p.color, p.width, 0};
    if (p.kind == Primitive::Line) draw_segment(image, nullptr, at(p.points[0]), at(p.points[1]), style);
    if (p.kind == Primitive::Polyline) {
      ScreenPoints points;
      for (const auto& q : p.points) points.push_back(at(q));
      draw_polyline(image, nullptr, points, style);
    }
    if (p.kind == Primitive::Dot) draw_disc(image, nullptr, at(p.points[0]), p.width, p.color, p.color, 0, 0);
    if (p.kind == Primitive::Text) draw_text(image, p.points[0], p.text, p.width, p.color, p.anchor, p.vertical, p.max_length);
  }
  return image;
}

}  // namespace ssq::render

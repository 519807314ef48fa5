#include "ssq/render/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "ssq/mesh/fingerprint.h"
#include "ssq/mesh/prepare.h"
#include "ssq/render/colormap.h"
#include "ssq/render/raster.h"
#include "ssq/util/errors.h"

namespace ssq::render {
namespace {

const Color kSurface{0.80f, 0.80f, 0.78f, 1};
const Color kArc{0.06f, 0.06f, 0.06f, 1};
const Color kWire{0.08f, 0.08f, 0.10f, 0.55f};
const Color kNodeOutline{0.02f, 0.02f, 0.02f, 1};
const Color kFlipped{0.95f, 0.0f, 0.0f, 1};
// Back faces (seen only through holes or on inconsistent meshes) are tinted brown.
const Color kBackTint{1.0f, 0.72f, 0.45f, 1};

Color scaled(const Color& c, float k) { return {c.r * k, c.g * k, c.b * k, c.a}; }
Color modulate(const Color& c, const Color& k) { return {c.r * k.r, c.g * k.g, c.b * k.b, c.a}; }

// Normals and facing for one view, per vertex and triangle.
struct ViewGeometry {
  std::vector<Eigen::Vector3d> vertex_normal;
  std::vector<Eigen::Vector3d> face_normal;
  std::vector<char> front;             // triangle faces the viewer
};

// The chart and corner coordinates of triangle t, from the per-face table when
// there is one, else from its vertices when they share a chart. False otherwise.
bool triangle_chart(const RenderMesh& mesh, const ParamLayer& param, std::size_t t, int& chart,
                    std::array<double, 6>& corners) {
  if (!param.face_chart.empty()) {
    chart = param.face_chart[t];
    corners = param.face_uv[t];
    return true;
  }
  const auto& tri = mesh.triangles[t];
  chart = param.vertex_patch[tri[0]];
  if (chart < 0 || param.vertex_patch[tri[1]] != chart || param.vertex_patch[tri[2]] != chart) return false;
  for (int k = 0; k < 3; ++k) {
    corners[2 * k] = param.uv[tri[k]][0];
    corners[2 * k + 1] = param.uv[tri[k]][1];
  }
  return true;
}

struct ChartTriangle {
  int chart = -1;  // −1: spans several charts without per-face coordinates
  bool flipped = false;
  std::array<double, 6> corners{};
};

// A triangle is flipped when the orientation of its (s, t) corners disagrees
// with the majority of its chart (a chart may be mirrored as a whole: that is a
// convention of the parameterization, not a defect).
std::vector<ChartTriangle> chart_triangles(const RenderMesh& mesh, const ParamLayer& param) {
  std::vector<ChartTriangle> out(mesh.triangles.size());
  std::vector<double> signed_area(mesh.triangles.size(), 0);
  std::vector<double> positive, negative;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    ChartTriangle& ct = out[t];
    if (!triangle_chart(mesh, param, t, ct.chart, ct.corners)) {
      ct.chart = -1;
      continue;
    }
    const auto& c = ct.corners;
    signed_area[t] = (c[2] - c[0]) * (c[5] - c[1]) - (c[3] - c[1]) * (c[4] - c[0]);
    if (ct.chart >= static_cast<int>(positive.size())) {
      positive.resize(ct.chart + 1, 0);
      negative.resize(ct.chart + 1, 0);
    }
    (signed_area[t] >= 0 ? positive : negative)[ct.chart] += 1;
  }
  for (std::size_t t = 0; t < out.size(); ++t) {
    if (out[t].chart < 0) continue;
    bool chart_positive = positive[out[t].chart] >= negative[out[t].chart];
    out[t].flipped = signed_area[t] == 0 || (signed_area[t] > 0) != chart_positive;
  }
  return out;
}

// Gradient (per sample) of the screen-linear function with values f at the triangle's corners.
Eigen::Vector2d screen_gradient(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                double fa, double fb, double fc) {
  double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (area == 0) return {0, 0};
  Eigen::Vector2d ga(-(c.y() - b.y()), c.x() - b.x()), gb(-(a.y() - c.y()), a.x() - c.x());
  ga /= area;
  gb /= area;
  Eigen::Vector2d gc = -(ga + gb);
  return fa * ga + fb * gb + fc * gc;
}

// Coverage of the nearest integer level of u (restricted to [first, last]) at a
// sample, for a line `width` samples wide.
double level_coverage(double u, const Eigen::Vector2d& gradient, double width, double first, double last) {
  double level = std::clamp(std::round(u), first, last);
  double g = gradient.norm();
  if (!(g > 0)) return 0;
  double distance = std::abs(u - level) / g;
  return std::clamp(width / 2 + 0.5 - distance, 0.0, 1.0);
}

int nearest_patch(const std::vector<int>& vertex_patch, const std::array<int, 3>& tri, const Eigen::Vector3d& w) {
  int best = -1;
  double best_weight = -1e300;
  for (int k = 0; k < 3; ++k) {
    int p = vertex_patch[tri[k]];
    if (p >= 0 && w[k] > best_weight) {
      best = p;
      best_weight = w[k];
    }
  }
  return best;
}

// Per vertex of V: whether it lies in the focus (every vertex without one).
std::vector<char> vertices_in_focus(const RenderMesh& mesh, const std::optional<Focus>& focus) {
  std::vector<char> in(static_cast<std::size_t>(mesh.V.rows()), 1);
  if (!focus) return in;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    in[v] = (mesh.V.row(v).transpose() - focus->center).norm() <= focus->radius;
  if (std::find(in.begin(), in.end(), 1) == in.end())
    throw UsageError("no vertex of the mesh lies within the focus radius");
  return in;
}

// Renders one view in horizontal bands of the supersampled picture, so that the
// sample buffers stay small (cache-resident, no page faults for 16 M samples):
// each band rasterizes every triangle clipped to it, shades, draws lines and is
// box-filtered into the tile. Node discs come last, at output resolution, once
// the band holding each node's centre has decided whether it is visible.
class TileRenderer {
 public:
  TileRenderer(const RenderMesh& mesh, const Layers& layers, const RenderOptions& options,
               const std::vector<char>& in_focus, const Camera& camera, int width, int height, double line_px)
      : mesh_(mesh),
        layers_(layers),
        options_(options),
        camera_(camera.scaled(options.supersample)),
        ss_(options.supersample),
        width_(width),
        height_(height),
        line_px_(line_px),
        in_focus_(in_focus),
        depth_(0, 0) {}

  Image run() {
    prepare_geometry();
    if (layers_.param) chart_triangles_ = chart_triangles(mesh_, *layers_.param);
    Image tile(width_, height_, options_.background);
    std::vector<char> node_visible(layers_.complex ? layers_.complex->nodes.size() : 0, 0);
    constexpr int kBandRows = 32;  // output rows per band
    const int num_bands = (height_ + kBandRows - 1) / kBandRows;
    const double band_samples = static_cast<double>(kBandRows) * ss_;
    // Triangles and wire edges listed under every band their screen extent touches (with the line's half width).
    auto bin = [&](std::vector<std::vector<int>>& bands, int id, std::initializer_list<int> vertices, double pad) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int v : vertices) {
        lo = std::min(lo, screen_[v].y());
        hi = std::max(hi, screen_[v].y());
      }
      if (!(hi >= -pad) || !(lo <= height_ * ss_ + pad)) return;  // off the tile (or not finite)
      int b0 = std::max(0, static_cast<int>(std::floor((lo - pad) / band_samples)));
      int b1 = std::min(num_bands - 1, static_cast<int>(std::floor((hi + pad) / band_samples)));
      for (int b = b0; b <= b1; ++b) bands[b].push_back(id);
    };
    band_triangles_.assign(num_bands, {});
    for (int t = 0; t < static_cast<int>(mesh_.triangles.size()); ++t) {
      const auto& tri = mesh_.triangles[t];
      if (in_focus_[tri[0]] || in_focus_[tri[1]] || in_focus_[tri[2]])
        bin(band_triangles_, t, {tri[0], tri[1], tri[2]}, 1);
    }
    band_edges_.assign(layers_.wire ? num_bands : 0, {});
    if (layers_.wire)
      for (int e = 0; e < static_cast<int>(mesh_.edges.size()); ++e) {
        const auto& edge = mesh_.edges[e];
        if (in_focus_[edge[0]] || in_focus_[edge[1]]) bin(band_edges_, e, {edge[0], edge[1]}, wire_width() + 2);
      }
    band_.resize(screen_.size());
    for (int y0 = 0, band = 0; y0 < height_; y0 += kBandRows, ++band) {
      band_index_ = band;
      const int rows = std::min(kBandRows, height_ - y0);
      const Eigen::Vector3d shift(0, static_cast<double>(y0) * ss_, 0);
      for (std::size_t v = 0; v < screen_.size(); ++v) band_[v] = screen_[v] - shift;
      depth_ = DepthBuffer(width_ * ss_, rows * ss_);
      image_ = Image(width_ * ss_, rows * ss_, options_.background);
      rasterize_triangles(band_, mesh_.triangles, depth_, &band_triangles_[band]);
      shade_surface();
      draw_lines();
      mark_visible_nodes(node_visible);
      tile.paste(image_.downsampled(ss_), 0, y0);
    }
    draw_nodes(tile, node_visible);
    return tile;
  }

 private:
  void prepare_geometry() {
    const int nv = static_cast<int>(mesh_.V.rows());
    screen_.resize(nv);
    for (int v = 0; v < nv; ++v) screen_[v] = camera_.project(mesh_.V.row(v).transpose());
    geometry_.vertex_normal.assign(nv, Eigen::Vector3d::Zero());
    geometry_.face_normal.resize(mesh_.triangles.size());
    geometry_.front.resize(mesh_.triangles.size());
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      const auto& tri = mesh_.triangles[t];
      Eigen::Vector3d a = mesh_.V.row(tri[0]), b = mesh_.V.row(tri[1]), c = mesh_.V.row(tri[2]);
      Eigen::Vector3d area_normal = (b - a).cross(c - a);  // length = twice the area: area weighting
      for (int k = 0; k < 3; ++k) geometry_.vertex_normal[tri[k]] += area_normal;
      double len = area_normal.norm();
      geometry_.face_normal[t] = len > 0 ? Eigen::Vector3d(area_normal / len) : camera_.toward_viewer();
      geometry_.front[t] = geometry_.face_normal[t].dot(camera_.toward_viewer()) >= 0;
    }
    for (auto& n : geometry_.vertex_normal) {
      double len = n.norm();
      if (len > 0) n /= len;
    }
    light_ = (camera_.toward_viewer() + 0.45 * camera_.up() - 0.3 * camera_.right()).normalized();
    // Lines hide behind the surface only when clearly behind it: the offset
    // allows a surface slope of 3 across the widest line, plus a little slack.
    double half_line_world = 0.5 * line_px_ * ss_ / camera_.pixels_per_unit();
    depth_offset_ = 3.0 * half_line_world + 2e-3 * mesh_.box.diagonal().norm();
  }

  Color base_color(int t, const Eigen::Vector3d& w) const {
    const auto& tri = mesh_.triangles[t];
    const auto& P = band_;
    if (layers_.scalar) {
      const ScalarLayer& s = *layers_.scalar;
      double span = s.high - s.low;
      double f0 = (s.value[tri[0]] - s.low) / span, f1 = (s.value[tri[1]] - s.low) / span,
             f2 = (s.value[tri[2]] - s.low) / span;
      double f = w[0] * f0 + w[1] * f1 + w[2] * f2;
      Color c = diverging(f);
      if (s.isolines > 0) {
        double levels = s.isolines + 1;
        Eigen::Vector2d g = screen_gradient(P[tri[0]], P[tri[1]], P[tri[2]], f0 * levels, f1 * levels, f2 * levels);
        double cover = level_coverage(f * levels, g, 1.5 * ss_, 1, s.isolines);
        c = mix(c, Color{0.1f, 0.1f, 0.1f, 1}, static_cast<float>(0.85 * cover));
      }
      return c;
    }
    if (layers_.param) {
      const ChartTriangle& ct = chart_triangles_[t];
      if (ct.chart < 0) return patch_tint(nearest_patch(layers_.param->vertex_patch, tri, w));
      const double k = options_.checker;
      const auto& c = ct.corners;
      double s = k * (w[0] * c[0] + w[1] * c[2] + w[2] * c[4]);
      double tt = k * (w[0] * c[1] + w[1] * c[3] + w[2] * c[5]);
      Color color = patch_tint(ct.chart);
      if ((static_cast<long long>(std::floor(s)) + static_cast<long long>(std::floor(tt))) & 1)
        color = scaled(color, 0.72f);
      Eigen::Vector2d gs = screen_gradient(P[tri[0]], P[tri[1]], P[tri[2]], k * c[0], k * c[2], k * c[4]);
      Eigen::Vector2d gt = screen_gradient(P[tri[0]], P[tri[1]], P[tri[2]], k * c[1], k * c[3], k * c[5]);
      const double unbounded = 1e18;
      double cover = std::max(level_coverage(s, gs, 0.8 * ss_, -unbounded, unbounded),
                              level_coverage(tt, gt, 0.8 * ss_, -unbounded, unbounded));
      color = mix(color, Color{0.15f, 0.15f, 0.15f, 1}, static_cast<float>(0.6 * cover));
      if (ct.flipped) color = mix(color, kFlipped, 0.75f);
      return color;
    }
    if (layers_.complex) return patch_tint(nearest_patch(layers_.complex->vertex_patch, tri, w));
    return kSurface;
  }

  void shade_surface() {
    for (int y = 0; y < depth_.height(); ++y)
      for (int x = 0; x < depth_.width(); ++x) {
        int t = depth_.triangle(x, y);
        if (t < 0) continue;
        const auto& tri = mesh_.triangles[t];
        Eigen::Vector3d w = barycentric(band_[tri[0]], band_[tri[1]], band_[tri[2]], x, y);
        Color c = base_color(t, w);
        if (options_.lighting) {
          Eigen::Vector3d n = geometry_.face_normal[t];
          if (options_.smooth_shading) {
            Eigen::Vector3d s = w[0] * geometry_.vertex_normal[tri[0]] + w[1] * geometry_.vertex_normal[tri[1]] +
                                w[2] * geometry_.vertex_normal[tri[2]];
            double len = s.norm();
            if (len > 0) n = s / len;
          }
          if (!geometry_.front[t]) n = -n;
          double diffuse = std::max(0.0, n.dot(light_));
          c = scaled(c, static_cast<float>(0.32 + 0.68 * diffuse));
        }
        if (!geometry_.front[t]) c = modulate(c, kBackTint);
        c.a = 1;
        image_.set(x, y, c);
      }
  }

  double wire_width() const { return std::max(1.0, 0.35 * line_px_) * ss_; }  // in samples

  // A point clearly behind the surface at its own sample. Mesh edges with
  // both ends hidden are skipped: they are short, so at most a sliver of them
  // could show, and skipping halves the cost of a closed mesh's wireframe.
  bool hidden(const Eigen::Vector3d& p) const {
    int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    if (x < 0 || y < 0 || x >= depth_.width() || y >= depth_.height() || depth_.triangle(x, y) < 0) return false;
    return p.z() > depth_.depth(x, y) + depth_offset_;
  }

  void draw_lines() {
    const auto& P = band_;
    if (layers_.wire) {
      LineStyle wire{kWire, wire_width(), depth_offset_};
      for (int id : band_edges_[band_index_]) {
        const auto& e = mesh_.edges[id];
        if (!hidden(P[e[0]]) || !hidden(P[e[1]])) draw_segment(image_, &depth_, P[e[0]], P[e[1]], wire);
      }
    }
    if (layers_.complex) {
      LineStyle arc{kArc, line_px_ * ss_, depth_offset_};
      for (const auto& path : layers_.complex->arc_paths) {
        // Each run of segments with an end in focus.
        ScreenPoints points;
        for (std::size_t i = 0; i < path.size(); ++i) {
          const bool segment_before = i > 0 && (in_focus_[path[i - 1]] || in_focus_[path[i]]);
          const bool segment_after = i + 1 < path.size() && (in_focus_[path[i]] || in_focus_[path[i + 1]]);
          if (segment_before || segment_after) points.push_back(P[path[i]]);
          if (!segment_after && !points.empty()) {
            draw_polyline(image_, &depth_, points, arc);
            points.clear();
          }
        }
      }
    }
  }

  // A node is visible when its centre sample, in this band, is not behind the surface.
  void mark_visible_nodes(std::vector<char>& visible) const {
    if (!layers_.complex) return;
    for (std::size_t i = 0; i < visible.size(); ++i) {
      const Eigen::Vector3d& p = band_[layers_.complex->nodes[i].vertex];
      int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
      if (x >= 0 && y >= 0 && x < depth_.width() && y < depth_.height())
        visible[i] = in_focus_[layers_.complex->nodes[i].vertex] && !hidden(p);
    }
  }

  void draw_nodes(Image& tile, const std::vector<char>& visible) const {
    const double radius = 2.1 * line_px_;
    for (std::size_t i = 0; i < visible.size(); ++i) {
      if (!visible[i]) continue;
      const auto& node = layers_.complex->nodes[i];
      draw_disc(tile, nullptr, screen_[node.vertex] / ss_, radius, node_color(node.type), kNodeOutline,
                0.35 * radius, 0);
    }
  }

  const RenderMesh& mesh_;
  const Layers& layers_;
  const RenderOptions& options_;
  Camera camera_;
  int ss_;
  int width_, height_;  // of the tile, in output pixels
  double line_px_;
  const std::vector<char>& in_focus_;  // per vertex
  ScreenPoints screen_;  // vertices in tile samples
  ScreenPoints band_;    // the same, relative to the current band
  int band_index_ = 0;
  std::vector<std::vector<int>> band_triangles_, band_edges_;
  DepthBuffer depth_;    // of the current band
  Image image_;          // of the current band, supersampled
  ViewGeometry geometry_;
  std::vector<ChartTriangle> chart_triangles_;
  Eigen::Vector3d light_;
  double depth_offset_ = 0;
};

void check_layer_size(std::size_t size, const RenderMesh& mesh, const char* what) {
  if (size != static_cast<std::size_t>(mesh.V.rows()))
    throw InputError(std::string(what) + " has " + std::to_string(size) + " entries, but the mesh has " +
                     std::to_string(mesh.V.rows()) + " vertices");
}

}  // namespace

RenderMesh make_render_mesh(const mesh::PolygonSoup& soup, const std::string& source) {
  const int nv = static_cast<int>(soup.V.rows());
  if (soup.faces.empty()) throw InputError(source + ": the mesh has no faces");
  RenderMesh mesh;
  mesh.render_vertex.assign(nv, -1);
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    if (face.size() < 3) throw InputError(source + ": face " + std::to_string(f) + " has fewer than 3 vertices");
    for (int v : face) {
      if (v < 0 || v >= nv)
        throw InputError(source + ": face " + std::to_string(f) + " uses vertex " + std::to_string(v) +
                         ", but there are " + std::to_string(nv));
      mesh.render_vertex[v] = 0;
    }
  }
  int used = 0;
  for (int v = 0; v < nv; ++v)
    if (mesh.render_vertex[v] == 0) mesh.render_vertex[v] = used++;
  mesh.V.resize(used, 3);
  for (int v = 0; v < nv; ++v)
    if (mesh.render_vertex[v] >= 0) {
      if (!soup.V.row(v).allFinite())
        throw InputError(source + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
      mesh.V.row(mesh.render_vertex[v]) = soup.V.row(v);
    }
  std::vector<std::uint64_t> edge_keys;  // (min << 32) | max, sorted and unique below
  for (const auto& face : soup.faces) {
    const int n = static_cast<int>(face.size());
    for (int k = 1; k + 1 < n; ++k)
      mesh.triangles.push_back(
          {mesh.render_vertex[face[0]], mesh.render_vertex[face[k]], mesh.render_vertex[face[k + 1]]});
    for (int k = 0; k < n; ++k) {
      std::uint64_t a = mesh.render_vertex[face[k]], b = mesh.render_vertex[face[(k + 1) % n]];
      edge_keys.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
  }
  std::sort(edge_keys.begin(), edge_keys.end());
  edge_keys.erase(std::unique(edge_keys.begin(), edge_keys.end()), edge_keys.end());
  mesh.edges.reserve(edge_keys.size());
  for (std::uint64_t key : edge_keys) mesh.edges.push_back({static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu)});
  mesh.box.setEmpty();
  for (int v = 0; v < used; ++v) mesh.box.extend(Eigen::Vector3d(mesh.V.row(v).transpose()));
  return mesh;
}

std::string soup_fingerprint(const mesh::PolygonSoup& soup, const std::string& source) {
  mesh::PreparePolicy policy;
  policy.allow_boundary = true;
  policy.allow_components = true;
  return mesh::fingerprint(mesh::prepare_mesh(soup, source, policy));
}

std::vector<double> per_render_vertex(const RenderMesh& mesh, const std::vector<double>& file_values) {
  std::vector<double> out(static_cast<std::size_t>(mesh.V.rows()));
  for (std::size_t v = 0; v < file_values.size() && v < mesh.render_vertex.size(); ++v)
    if (mesh.render_vertex[v] >= 0) out[mesh.render_vertex[v]] = file_values[v];
  return out;
}

std::vector<ViewDirection> contact_sheet_views() {
  const double el = std::atan(1.0 / std::sqrt(2.0)) * 180.0 / 3.14159265358979323846;  // 35.26°
  return {{45, el}, {225, el}, {135, -el}, {315, -el}};
}

Tile view_tile(const RenderMesh& mesh, const RenderOptions& options, int view) {
  const int n = static_cast<int>(options.views.size());
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + columns - 1) / columns;
  Tile tile{0, 0, options.width / columns, options.height / rows, Camera{}};
  tile.x0 = (view % columns) * tile.width;
  tile.y0 = (view / columns) * tile.height;
  tile.camera = Camera::fit(mesh.V, options.views[view], tile.width, tile.height);
  if (options.focus) {
    // The focus ball's square across the view.
    const Camera& whole = tile.camera;
    const double r = options.focus->radius;
    Camera::Points square(4, 3);
    for (int k = 0; k < 4; ++k)
      square.row(k) =
          (options.focus->center + r * ((k & 1 ? 1 : -1) * whole.right() + (k & 2 ? 1 : -1) * whole.up())).transpose();
    tile.camera = Camera::fit(square, options.views[view], tile.width, tile.height);
  }
  return tile;
}

Image render(const RenderMesh& mesh, const Layers& layers, const RenderOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > 16384 || options.height > 16384)
    throw UsageError("picture size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                     " is outside 1x1 .. 16384x16384");
  if (options.supersample < 1 || options.supersample > 4) throw UsageError("supersampling must be 1 to 4");
  if (options.views.empty()) throw UsageError("no view to render");
  if (layers.scalar) {
    check_layer_size(layers.scalar->value.size(), mesh, "the scalar layer");
    if (!(layers.scalar->high > layers.scalar->low)) throw UsageError("the colour-map range is empty");
  }
  if (layers.complex) check_layer_size(layers.complex->vertex_patch.size(), mesh, "the complex's vertex_patch");
  if (layers.param) {
    check_layer_size(layers.param->uv.size(), mesh, "the parameterization");
    if (!layers.param->face_chart.empty() && layers.param->face_chart.size() != mesh.triangles.size())
      throw InputError("the parameterization has " + std::to_string(layers.param->face_chart.size()) +
                       " faces, but the mesh has " + std::to_string(mesh.triangles.size()) + " triangles");
  }

  const std::vector<char> in_focus = vertices_in_focus(mesh, options.focus);  // the same for every view

  Image picture;
  for (int view = 0; view < static_cast<int>(options.views.size()); ++view) {
    Tile tile = view_tile(mesh, options, view);
    if (tile.width < 1 || tile.height < 1) throw UsageError("the picture is too small for its views");
    double line_px = options.line_width > 0 ? options.line_width
                                            : std::max(2.0, std::min(tile.width, tile.height) / 250.0);
    TileRenderer renderer(mesh, layers, options, in_focus, tile.camera, tile.width, tile.height, line_px);
    Image tile_image = renderer.run();
    if (tile.width == options.width && tile.height == options.height) return tile_image;  // one view
    if (view == 0) picture = Image(options.width, options.height, options.background);
    picture.paste(tile_image, tile.x0, tile.y0);
  }
  return picture;
}

}  // namespace ssq::render

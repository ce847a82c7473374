#include "mps/app/render.hpp"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "mps/app/render_font.hpp"
#include "mps/app/run_command.hpp"
#include "mps/io/pvd_collection.hpp"

namespace mps::app {
namespace {

using Rgb = std::array<double, 3>;

constexpr int kKindFluid = 0, kKindWall = 1;

/// Piecewise-linear colour maps on [0, 1].
Rgb colormap(const std::string& name, double t) {
  static const std::vector<Rgb> viridis{{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                        {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                        {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  static const std::vector<Rgb> coolwarm{{59, 76, 192},   {124, 159, 249}, {192, 212, 245},
                                         {242, 203, 183}, {238, 132, 104}, {180, 4, 38}};
  const auto& m = name == "coolwarm" ? coolwarm : viridis;
  if (!(t >= 0)) t = 0;  // NaN too
  if (t > 1) t = 1;
  const double s = t * static_cast<double>(m.size() - 1);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(s), m.size() - 2);
  const double f = s - static_cast<double>(i);
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = (m[i][k] * (1 - f) + m[i + 1][k] * f) / 255.0;
  return c;
}

struct Clip {
  int axis;
  bool less;
  double value;
};

Clip parse_clip(const std::string& s) {
  const auto op = s.find_first_of("<>");
  if (op != 1 || s.size() < 3 || std::string("xyz").find(s[0]) == std::string::npos)
    throw std::invalid_argument("--clip '" + s +
                                "': expected AXIS<VALUE or AXIS>VALUE, e.g. z<2.5");
  Clip c{static_cast<int>(s[0] - 'x'), s[1] == '<', 0};
  try {
    std::size_t used = 0;
    c.value = std::stod(s.substr(2), &used);
    if (used != s.size() - 2) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw std::invalid_argument("--clip '" + s + "': bad number");
  }
  return c;
}

/// Median nearest-neighbour distance over a sample of the selected particles.
double estimate_spacing(const std::vector<std::array<double, 3>>& p) {
  const std::size_t n = p.size();
  if (n < 2) return 1.0;
  const std::size_t samples = std::min<std::size_t>(n, 128);
  std::vector<double> nearest;
  for (std::size_t s = 0; s < samples; ++s) {
    const std::size_t i = s * n / samples;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = p[j][0] - p[i][0], dy = p[j][1] - p[i][1], dz = p[j][2] - p[i][2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 > 0 && d2 < best) best = d2;
    }
    if (std::isfinite(best)) nearest.push_back(std::sqrt(best));
  }
  if (nearest.empty()) return 1.0;
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return nearest[nearest.size() / 2];
}

void put_text(Image& img, int x, int y, const std::string& text, int scale, const Rgb& colour) {
  for (char ch : text) {
    if (const std::uint8_t* rows = glyph(ch)) {
      for (int r = 0; r < 7; ++r)
        for (int c = 0; c < 5; ++c)
          if (rows[r] & (0x10 >> c))
            for (int a = 0; a < scale; ++a)
              for (int b = 0; b < scale; ++b) {
                const int px = x + c * scale + b, py = y + r * scale + a;
                if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
                auto* q = img.at(px, py);
                for (int k = 0; k < 3; ++k) q[k] = static_cast<std::uint8_t>(255 * colour[k]);
              }
    }
    x += 6 * scale;
  }
}

std::string number_text(double v) {
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e-3 && a < 1e5) return fmt::format("{:.4g}", v);
  return fmt::format("{:.3e}", v);
}

}  // namespace

std::pair<double, double> project(const RenderInfo& info, double x, double y, double z) {
  const auto& c = info.camera;
  const double d[3] = {x - c[0], y - c[1], z - c[2]};
  const double u = d[0] * c[3] + d[1] * c[4] + d[2] * c[5];
  const double v = d[0] * c[6] + d[1] * c[7] + d[2] * c[8];
  return {c[10] + u * c[9], c[11] - v * c[9]};
}

Image render_frame(const VtuFrame& f, const RenderOptions& o, RenderInfo* info_out) {
  if (o.width < 16 || o.height < 16 || o.width > 16384 || o.height > 16384)
    throw std::invalid_argument("image size must be between 16 and 16384 pixels");
  if (!(o.zoom > 0)) throw std::invalid_argument("--zoom must be > 0");
  if (!(o.particle_scale > 0)) throw std::invalid_argument("--particle-scale must be > 0");
  if (o.colormap != "viridis" && o.colormap != "coolwarm")
    throw std::invalid_argument("--colormap must be viridis or coolwarm");
  std::vector<Clip> clips;
  for (const auto& s : o.clip) clips.push_back(parse_clip(s));

  const std::size_t n = f.points;
  const VtuArray* kind = f.has("kind") ? &f.array("kind") : nullptr;
  const VtuArray* field = nullptr;
  if (o.field != "height" && o.field != "none") {
    if (!f.has(o.field)) {
      std::string names;
      for (const auto& [k, v] : f.arrays) names += " " + k;
      throw std::invalid_argument("--field " + o.field + ": the frame has no such array (it has:" +
                                  names + ", and height, none)");
    }
    field = &f.array(o.field);
  }
  auto point = [&](std::size_t i) {
    return std::array<double, 3>{f.xyz[3 * i], f.xyz[3 * i + 1], f.xyz[3 * i + 2]};
  };
  auto kind_of = [&](std::size_t i) {
    return kind ? static_cast<int>(kind->values[i]) : kKindFluid;
  };
  auto value_of = [&](std::size_t i) {
    if (o.field == "height") return f.xyz[3 * i + 1];
    if (!field) return 0.0;
    if (field->components == 1) return field->values[i];
    double s = 0;
    for (int c = 0; c < field->components; ++c) {
      const double v = field->values[i * field->components + c];
      s += v * v;
    }
    return std::sqrt(s);
  };
  auto clipped = [&](const std::array<double, 3>& p) {
    for (const Clip& c : clips)
      if (c.less ? !(p[c.axis] < c.value) : !(p[c.axis] > c.value)) return true;
    return false;
  };

  // Selection: fluid (and walls when asked), not clipped. Framing uses fluid
  // and walls (clipped), so that frames of one run share the same view.
  std::vector<std::size_t> sel;
  std::vector<std::array<double, 3>> fluid_pts, frame_pts;
  for (std::size_t i = 0; i < n; ++i) {
    const int k = kind_of(i);
    if (k != kKindFluid && k != kKindWall) continue;
    const auto p = point(i);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
    if (clipped(p)) continue;
    frame_pts.push_back(p);
    if (k == kKindFluid) fluid_pts.push_back(p);
    if (k == kKindFluid || o.walls) sel.push_back(i);
  }
  if (sel.empty()) throw std::runtime_error("nothing to draw: no fluid particle is selected");

  RenderInfo info;
  info.spacing = estimate_spacing(fluid_pts.size() >= 2 ? fluid_pts : frame_pts);

  // Camera: orthographic, looking at the centre of the framing box from the
  // direction (azimuth, elevation); y is up.
  bool flat = true;
  for (const auto& p : frame_pts) flat = flat && p[2] == 0;
  const bool xy =
      o.view == "xy" || (o.view == "3d" && flat && o.azimuth == 30 && o.elevation == 25);
  if (o.view != "3d" && o.view != "xy") throw std::invalid_argument("--view must be 3d or xy");
  const double az = (xy ? 0.0 : o.azimuth) * std::numbers::pi / 180;
  const double el = (xy ? 0.0 : o.elevation) * std::numbers::pi / 180;
  const double e[3] = {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
  const double r[3] = {std::cos(az), 0.0, -std::sin(az)};
  const double u[3] = {e[1] * r[2] - e[2] * r[1], e[2] * r[0] - e[0] * r[2],
                       e[0] * r[1] - e[1] * r[0]};
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::numeric_limits<double>::infinity();
    hi[d] = -lo[d];
  }
  for (const auto& p : frame_pts)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  const double c[3] = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  double umax = 0, vmax_ = 0;  // projected half extents of the framing box's corners
  for (int k = 0; k < 8; ++k) {
    const double q[3] = {(k & 1 ? hi[0] : lo[0]) - c[0], (k & 2 ? hi[1] : lo[1]) - c[1],
                         (k & 4 ? hi[2] : lo[2]) - c[2]};
    umax = std::max(umax, std::abs(q[0] * r[0] + q[1] * r[1] + q[2] * r[2]));
    vmax_ = std::max(vmax_, std::abs(q[0] * u[0] + q[1] * u[1] + q[2] * u[2]));
  }
  const double radius_w = 0.5 * info.spacing * o.particle_scale;
  const bool bar = o.annotate && o.width >= 400 && o.field != "none";
  const int bar_w = bar ? 140 : 0;  // room for the colour bar
  const int top = o.annotate && o.height >= 200 ? 40 : 0;
  const double avail_w = 0.94 * (o.width - bar_w), avail_h = 0.94 * (o.height - top);
  const double scale =
      o.zoom * std::min(avail_w / (2 * (umax + radius_w)), avail_h / (2 * (vmax_ + radius_w)));
  const double cx = 0.5 * (o.width - bar_w), cy = top + 0.5 * (o.height - top);
  info.scale = scale;
  info.camera = {c[0], c[1], c[2], r[0], r[1], r[2], u[0], u[1], u[2], scale, cx, cy};

  // Colour range.
  double vlo = std::numeric_limits<double>::infinity(), vhi = -vlo;
  for (std::size_t i : sel)
    if (kind_of(i) == kKindFluid) {
      const double v = value_of(i);
      if (std::isfinite(v)) {
        vlo = std::min(vlo, v);
        vhi = std::max(vhi, v);
      }
    }
  if (!std::isfinite(vlo)) vlo = vhi = 0;
  if (o.vmin) vlo = *o.vmin;
  if (o.vmax) vhi = *o.vmax;
  info.vmin = vlo;
  info.vmax = vhi;
  const double span = vhi > vlo ? vhi - vlo : 1.0;

  Image img;
  img.width = o.width;
  img.height = o.height;
  img.rgb.assign(std::size_t(3) * o.width * o.height, 0);
  for (std::size_t p = 0; p < std::size_t(o.width) * o.height; ++p)
    for (int k = 0; k < 3; ++k) img.rgb[3 * p + k] = kBackground[k];
  std::vector<float> zbuf(std::size_t(o.width) * o.height, -std::numeric_limits<float>::infinity());

  // Light from the upper left, towards the viewer; Blinn-Phong half vector.
  double L[3] = {-0.45, 0.65, 0.62};
  const double ln = std::sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
  for (double& x : L) x /= ln;
  double H[3] = {L[0], L[1], L[2] + 1};
  const double hn = std::sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
  for (double& x : H) x /= hn;

  const double rp = std::max(0.75, radius_w * scale);  // radius in pixels
  for (std::size_t i : sel) {
    const auto p = point(i);
    const double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    const double pu = d[0] * r[0] + d[1] * r[1] + d[2] * r[2];
    const double pv = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
    const double pw = d[0] * e[0] + d[1] * e[1] + d[2] * e[2];
    const double sx = cx + pu * scale, sy = cy - pv * scale;
    const Rgb base = kind_of(i) == kKindFluid ? colormap(o.colormap, (value_of(i) - vlo) / span)
                                              : Rgb{0.68, 0.68, 0.70};
    const int x0 = std::max(0, static_cast<int>(std::floor(sx - rp)));
    const int x1 = std::min(o.width - 1, static_cast<int>(std::ceil(sx + rp)));
    const int y0 = std::max(0, static_cast<int>(std::floor(sy - rp)));
    const int y1 = std::min(o.height - 1, static_cast<int>(std::ceil(sy + rp)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double nx = (x + 0.5 - sx) / rp, ny = -(y + 0.5 - sy) / rp;
        const double q = nx * nx + ny * ny;
        if (q > 1) continue;
        const double nz = std::sqrt(1 - q);
        const float depth = static_cast<float>(pw * scale + nz * rp);
        float& zb = zbuf[std::size_t(y) * o.width + x];
        if (depth <= zb) continue;
        zb = depth;
        const double lambert = std::max(0.0, nx * L[0] + ny * L[1] + nz * L[2]);
        const double spec = std::pow(std::max(0.0, nx * H[0] + ny * H[1] + nz * H[2]), 32);
        auto* px = img.at(x, y);
        for (int k = 0; k < 3; ++k) {
          const double v = base[k] * (0.28 + 0.72 * lambert) + 0.35 * spec;
          px[k] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 1.0) * 255 + 0.5);
        }
      }
    ++info.drawn;
  }

  if (o.annotate) {
    const Rgb ink{0.1, 0.1, 0.1};
    put_text(img, 12, 12,
             fmt::format("t = {:.4f} s", f.time) + (o.title.empty() ? "" : "   " + o.title), 2,
             ink);
    // Colour bar: a vertical strip, its range and the field's name.
    const int bx = o.width - bar_w + 20, bw = 24;
    const int by0 = top + o.height / 8, by1 = o.height - o.height / 8;
    if (bar) {
      for (int y = by0; y <= by1; ++y) {
        const Rgb col = colormap(o.colormap, double(by1 - y) / std::max(1, by1 - by0));
        for (int x = bx; x < bx + bw; ++x) {
          auto* px = img.at(x, y);
          for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(255 * col[k]);
        }
      }
      put_text(img, bx, by0 - 40, o.field, 2, ink);
      put_text(img, bx + bw + 6, by0 - 7, number_text(vhi), 2, ink);
      put_text(img, bx + bw + 6, by1 - 7, number_text(vlo), 2, ink);
      put_text(img, bx + bw + 6, (by0 + by1) / 2 - 7, number_text((vlo + vhi) / 2), 2, ink);
    }
  }
  if (info_out) *info_out = std::move(info);
  return img;
}

void write_png(const std::string& path, const Image& img) {
  std::FILE* fp = std::fopen(path.c_str(), "wb");
  if (!fp) throw std::runtime_error(path + ": cannot open for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop pinfo = png ? png_create_info_struct(png) : nullptr;
  if (!png || !pinfo) {
    png_destroy_write_struct(&png, nullptr);
    std::fclose(fp);
    throw std::runtime_error(path + ": libpng initialisation failed");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &pinfo);
    std::fclose(fp);
    throw std::runtime_error(path + ": writing the PNG failed");
  }
  png_init_io(png, fp);
  png_set_IHDR(png, pinfo, static_cast<png_uint_32>(img.width),
               static_cast<png_uint_32>(img.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, pinfo);
  for (int y = 0; y < img.height; ++y) png_write_row(png, const_cast<png_bytep>(img.at(0, y)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &pinfo);
  if (std::fclose(fp) != 0) throw std::runtime_error(path + ": writing the PNG failed");
}

std::string pick_frame(const std::string& directory, std::optional<double> t) {
  const std::string pvd = (std::filesystem::path(directory) / "particles.pvd").string();
  if (!std::filesystem::exists(pvd)) throw std::runtime_error(pvd + ": no such file");
  const auto c = PvdCollection::load(directory, std::numeric_limits<double>::infinity());
  const auto& e = c.entries();
  if (e.empty()) throw std::runtime_error(pvd + ": lists no frame");
  std::size_t best = e.size() - 1;
  if (t) {
    for (std::size_t i = 0; i < e.size(); ++i)
      if (std::abs(e[i].time - *t) < std::abs(e[best].time - *t)) best = i;
  }
  return (std::filesystem::path(directory) / e[best].file).string();
}

int render_command(const RenderOptions& o) {
  try {
    const std::string vtu =
        std::filesystem::is_directory(o.input) ? pick_frame(o.input, o.time) : o.input;
    const VtuFrame f = read_vtu(vtu);
    RenderInfo info;
    const Image img = render_frame(f, o, &info);
    write_png(o.out, img);
    std::cout << fmt::format(
        "mps render: {} (t = {} s) -> {}: {} particles, spacing {:.4g} m, {} in [{}, {}]\n", vtu,
        f.time, o.out, info.drawn, info.spacing, o.field, number_text(info.vmin),
        number_text(info.vmax));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "mps render: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace mps::app

// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
// A small offscreen renderer for the tool: rasterizes a triangle mesh with a z-buffer (orthographic
// camera, 2x2 supersampling), Phong-interpolated vertex normals (from the implicit function's
// gradient when there is one, so the picture shows f's smooth surface), two lights and a specular
// highlight; montages of several pictures with small numeric labels; PNG output through libpng.
#ifndef VARIMP_RENDER_H
#define VARIMP_RENDER_H

#include "output_file.h"

#include <CGAL/Variational_implicit_3/exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#ifdef VARIMP_HAVE_PNG
#  include <png.h>
#endif

namespace varimp {

typedef std::array<double, 3> V3;

inline V3 v_sub(const V3& a, const V3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline double v_dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 v_cross(const V3& a, const V3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline V3 v_unit(const V3& a)
{
  const double l = std::sqrt(v_dot(a, a));
  return l > 0 ? V3{{a[0] / l, a[1] / l, a[2] / l}} : V3{{0, 0, 1}};
}

/// An RGB picture, 8 bits per channel, rows from the top.
struct Image
{
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  Image() = default;
  Image(int w, int h, std::uint8_t grey = 255) : width(w), height(h), rgb(std::size_t(w) * h * 3, grey) {}
  std::uint8_t* at(int x, int y) { return &rgb[(std::size_t(y) * width + x) * 3]; }
  const std::uint8_t* at(int x, int y) const { return &rgb[(std::size_t(y) * width + x) * 3]; }
};

/// What to draw: triangles with a normal per vertex (outward, or any orientation: shading is
/// two-sided).
struct Render_mesh
{
  std::vector<V3> points;
  std::vector<V3> normals;  ///< one per point; empty: face normals (flat shading)
  std::vector<std::array<std::size_t, 3>> triangles;
};

/// The camera: an orthographic view of the sphere (centre, radius) from a fixed direction (front,
/// right, above, with +y up as in most mesh files), the same for every picture of a montage.
struct View
{
  V3 centre{{0, 0, 0}};
  double radius = 1;
};

inline View view_of(const std::vector<V3>& points)
{
  View v;
  if(points.empty()) return v;
  V3 lo = points.front(), hi = points.front();
  for(const V3& p : points)
    for(int k = 0; k < 3; ++k) { lo[k] = (std::min)(lo[k], p[k]); hi[k] = (std::max)(hi[k], p[k]); }
  for(int k = 0; k < 3; ++k) v.centre[k] = (lo[k] + hi[k]) / 2;
  v.radius = 0.5 * std::sqrt(v_dot(v_sub(hi, lo), v_sub(hi, lo)));
  if(!(v.radius > 0)) v.radius = 1;
  return v;
}

/// Renders `m` seen as `view` into a `width` x `height` picture.
inline Image render(const Render_mesh& m, const View& view, int width, int height)
{
  const int ss = 2, W = width * ss, H = height * ss;
  const V3 back = v_unit({{0.55, 0.45, 1.0}});  // towards the viewer
  const V3 right = v_unit(v_cross({{0, 1, 0}}, back));
  const V3 up = v_cross(back, right);
  const double scale = 0.92 * (std::min)(W, H) / (2 * view.radius);
  std::vector<float> depth(std::size_t(W) * H, -1e30f);
  std::vector<V3> normal(std::size_t(W) * H, V3{{0, 0, 0}});
  std::vector<V3> screen(m.points.size());
  for(std::size_t i = 0; i < m.points.size(); ++i) {
    const V3 d = v_sub(m.points[i], view.centre);
    screen[i] = {{W / 2.0 + scale * v_dot(d, right), H / 2.0 - scale * v_dot(d, up), v_dot(d, back)}};
  }
  for(const auto& t : m.triangles) {
    const V3 &a = screen[t[0]], &b = screen[t[1]], &c = screen[t[2]];
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if(std::abs(area) < 1e-12) continue;
    const V3 fn = v_unit(v_cross(v_sub(m.points[t[1]], m.points[t[0]]), v_sub(m.points[t[2]], m.points[t[0]])));
    const int x0 = (std::max)(0, int(std::floor((std::min)({a[0], b[0], c[0]}))));
    const int x1 = (std::min)(W - 1, int(std::ceil((std::max)({a[0], b[0], c[0]}))));
    const int y0 = (std::max)(0, int(std::floor((std::min)({a[1], b[1], c[1]}))));
    const int y1 = (std::min)(H - 1, int(std::ceil((std::max)({a[1], b[1], c[1]}))));
    for(int y = y0; y <= y1; ++y)
      for(int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double w0 = ((b[0] - px) * (c[1] - py) - (b[1] - py) * (c[0] - px)) / area;
        const double w1 = ((c[0] - px) * (a[1] - py) - (c[1] - py) * (a[0] - px)) / area;
        const double w2 = 1 - w0 - w1;
        if(w0 < -1e-9 || w1 < -1e-9 || w2 < -1e-9) continue;
        const double z = w0 * a[2] + w1 * b[2] + w2 * c[2];
        const std::size_t id = std::size_t(y) * W + x;
        if(z <= depth[id]) continue;
        depth[id] = float(z);
        if(m.normals.empty()) {
          normal[id] = fn;
        } else {
          const V3 &na = m.normals[t[0]], &nb = m.normals[t[1]], &nc = m.normals[t[2]];
          normal[id] = v_unit({{w0 * na[0] + w1 * nb[0] + w2 * nc[0], w0 * na[1] + w1 * nb[1] + w2 * nc[1],
                                w0 * na[2] + w1 * nb[2] + w2 * nc[2]}});
        }
      }
  }
  const V3 key = v_unit({{0.4, 0.8, 0.6}}), fill = v_unit({{-0.7, 0.1, 0.5}});
  const V3 half = v_unit({{key[0] + back[0], key[1] + back[1], key[2] + back[2]}});
  const double base[3] = {0.80, 0.68, 0.52};
  Image out(width, height);
  for(int y = 0; y < height; ++y)
    for(int x = 0; x < width; ++x) {
      double acc[3] = {0, 0, 0};
      for(int sy = 0; sy < ss; ++sy)
        for(int sx = 0; sx < ss; ++sx) {
          const std::size_t id = std::size_t(y * ss + sy) * W + (x * ss + sx);
          if(depth[id] < -1e29f) {
            const double g = 0.93 - 0.12 * double(y) / height;  // background: a soft vertical gradient
            for(int k = 0; k < 3; ++k) acc[k] += g;
            continue;
          }
          V3 n = normal[id];
          const bool backface = v_dot(n, back) < 0;
          if(backface) n = {{-n[0], -n[1], -n[2]}};
          const double dk = (std::max)(0.0, v_dot(n, key)), df = (std::max)(0.0, v_dot(n, fill));
          const double spec = std::pow((std::max)(0.0, v_dot(n, half)), 40.0);
          for(int k = 0; k < 3; ++k) {
            const double b = backface ? 0.5 * base[k] + 0.2 * (k == 2) : base[k];  // inside-out faces: bluish
            acc[k] += (std::min)(1.0, b * (0.22 + 0.75 * dk + 0.25 * df) + 0.25 * spec);
          }
        }
      for(int k = 0; k < 3; ++k) out.at(x, y)[k] = std::uint8_t(std::lround(255 * acc[k] / (ss * ss)));
    }
  return out;
}

/// Draws the digits (and '/', ':', '.', ' ') of `text` at (x, y) in dark grey, 3x5 cells scaled by `s`.
inline void draw_label(Image& img, int x, int y, const std::string& text, int s = 2)
{
  static const char* glyphs[] = {"111101101101111", "010110010010111", "111001111100111", "111001111001111",
                                 "101101111001001", "111100111001111", "111100111101111", "111001001001001",
                                 "111101111101111", "111101111001111"};
  for(char ch : text) {
    const char* g = nullptr;
    if(ch >= '0' && ch <= '9') g = glyphs[ch - '0'];
    else if(ch == '/') g = "001001010100100";
    else if(ch == ':') g = "000010000010000";
    else if(ch == '.') g = "000000000000010";
    if(g)
      for(int r = 0; r < 5; ++r)
        for(int c = 0; c < 3; ++c)
          if(g[r * 3 + c] == '1')
            for(int dy = 0; dy < s; ++dy)
              for(int dx = 0; dx < s; ++dx) {
                const int px = x + c * s + dx, py = y + r * s + dy;
                if(px >= 0 && py >= 0 && px < img.width && py < img.height) {
                  std::uint8_t* p = img.at(px, py);
                  p[0] = p[1] = p[2] = 40;
                }
              }
    x += 4 * s;
  }
}

/// Pictures side by side, `columns` per row.
inline Image montage(const std::vector<Image>& tiles, int columns)
{
  if(tiles.empty()) return Image(1, 1);
  const int w = tiles.front().width, h = tiles.front().height;
  const int rows = int((tiles.size() + columns - 1) / columns);
  Image out(w * (std::min)(columns, int(tiles.size())), h * rows);
  for(std::size_t i = 0; i < tiles.size(); ++i) {
    const int ox = int(i % columns) * w, oy = int(i / columns) * h;
    for(int y = 0; y < h; ++y)
      for(int x = 0; x < w; ++x) std::copy(tiles[i].at(x, y), tiles[i].at(x, y) + 3, out.at(ox + x, oy + y));
  }
  return out;
}

/// Writes `img` as an 8-bit RGB PNG, never leaving a partial file.
inline void write_png(const std::string& path, const Image& img)
{
#ifdef VARIMP_HAVE_PNG
  write_atomically(path, [&](const std::string& tmp) {
    std::FILE* fp = std::fopen(tmp.c_str(), "wb");
    if(!fp) throw CGAL::Variational_implicit_3::IO_error("cannot write picture '" + path + "'");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if(!png || !info || setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      std::fclose(fp);
      throw CGAL::Variational_implicit_3::IO_error("cannot write picture '" + path + "' (libpng failed)");
    }
    png_init_io(png, fp);
    png_set_IHDR(png, info, png_uint_32(img.width), png_uint_32(img.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for(int y = 0; y < img.height; ++y) png_write_row(png, const_cast<png_bytep>(img.at(0, y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if(std::fclose(fp) != 0) throw CGAL::Variational_implicit_3::IO_error("cannot write picture '" + path + "'");
  });
#else
  (void)img;
  throw CGAL::Variational_implicit_3::IO_error("cannot write '" + path + "': this varimp was built without libpng");
#endif
}

} // namespace varimp

#endif

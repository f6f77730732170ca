#include "orbifold/analysis/image.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "orbifold/analysis/png_encode.h"
#include "orbifold/core/errors.h"
#include "temp_file.h"

namespace orb {

Image::Image(int w, int h, std::uint8_t fill)
    : width(w), height(h), rgb(3 * static_cast<size_t>(std::max(0, w)) * static_cast<size_t>(std::max(0, h)), fill) {}

Rgb Image::at(int x, int y) const {
  const size_t i = 3 * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
  return {rgb[i] / 255.0, rgb[i + 1] / 255.0, rgb[i + 2] / 255.0};
}

void Image::set(int x, int y, const Rgb& c) {
  const size_t i = 3 * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
  const auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(255 * std::clamp(v, 0.0, 1.0))); };
  rgb[i] = byte(c.r);
  rgb[i + 1] = byte(c.g);
  rgb[i + 2] = byte(c.b);
}

bool Image::consistent() const {
  return width > 0 && height > 0 && rgb.size() == 3 * static_cast<size_t>(width) * static_cast<size_t>(height);
}

Rgb sample_repeating(const Image& t, const Eigen::Vector2d& uv) {
  const double u = uv.x() - std::floor(uv.x()), v = uv.y() - std::floor(uv.y());
  const double px = u * t.width - 0.5, py = (1 - v) * t.height - 0.5;
  const int x0 = static_cast<int>(std::floor(px)), y0 = static_cast<int>(std::floor(py));
  const double tx = px - x0, ty = py - y0;
  const auto at = [&](int x, int y) {
    x = ((x % t.width) + t.width) % t.width;
    y = ((y % t.height) + t.height) % t.height;
    return t.at(x, y);
  };
  return mix(mix(at(x0, y0), at(x0 + 1, y0), tx), mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), tx), ty);
}

Image side_by_side(const Image& a, const Image& b) {
  if (!a.consistent() || !b.consistent()) throw InputError("side_by_side: an image's size does not match its pixel data");
  Image r(a.width + b.width, std::max(a.height, b.height));
  const auto blit = [&](const Image& s, int x0) {
    for (int y = 0; y < s.height; ++y)
      std::copy(s.rgb.begin() + 3 * static_cast<size_t>(y) * s.width,
                s.rgb.begin() + 3 * (static_cast<size_t>(y) + 1) * s.width,
                r.rgb.begin() + 3 * (static_cast<size_t>(y) * r.width + x0));
  };
  blit(a, 0);
  blit(b, a.width);
  return r;
}

namespace {
using SurfacePtr = std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)>;
}

Image read_png(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw IOError("cannot read image " + path + ": no such file");
  SurfacePtr s(cairo_image_surface_create_from_png(path.c_str()), cairo_surface_destroy);
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS)
    throw IOError("cannot read image " + path + " as PNG: " + cairo_status_to_string(cairo_surface_status(s.get())));
  cairo_surface_flush(s.get());
  const int w = cairo_image_surface_get_width(s.get()), h = cairo_image_surface_get_height(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  const cairo_format_t fmt = cairo_image_surface_get_format(s.get());
  const unsigned char* data = cairo_image_surface_get_data(s.get());
  if (w <= 0 || h <= 0 || !data || (fmt != CAIRO_FORMAT_ARGB32 && fmt != CAIRO_FORMAT_RGB24))
    throw IOError("cannot read image " + path + ": empty or not an RGB(A) PNG");
  Image r(w, h);
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = row[x];
      const double a = fmt == CAIRO_FORMAT_ARGB32 ? ((p >> 24) & 255) / 255.0 : 1.0;
      // Premultiplied alpha: composite over white.
      const auto ch = [&](int shift) {
        const double c = ((p >> shift) & 255) / 255.0;
        return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c + (1 - a), 0.0, 1.0)));
      };
      const size_t i = 3 * (static_cast<size_t>(y) * w + x);
      r.rgb[i] = ch(16);
      r.rgb[i + 1] = ch(8);
      r.rgb[i + 2] = ch(0);
    }
  }
  return r;
}

void write_png(const Image& img, const std::string& path) {
  if (!img.consistent()) throw InputError("write_png: image size does not match its pixel data");
  detail::check_picture_folder(path);
  detail::TempFile tmp(path);
  // png_encode.h: Sub-filtered rows at zlib's fastest level (Cairo's writer, libpng's defaults,
  // took 0.1-0.15 s per 1200 x 900 render).
  detail::write_png_rgb8(tmp.tmp(), path, img.rgb.data(), img.width, img.height);
  tmp.commit();
}

}  // namespace orb

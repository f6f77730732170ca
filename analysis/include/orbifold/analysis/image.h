#pragma once
// One RGB image type for every raster picture (3D renders, pattern textures, composites) and its
// PNG reader (Cairo) and writer (png_encode.h).
#include <cstdint>
#include <string>
#include <vector>
#include <Eigen/Core>
#include "orbifold/analysis/colour_map.h"

namespace orb {

/// An RGB image, row-major from the top left, 3 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3
  Image() = default;
  Image(int w, int h, std::uint8_t fill = 255);  ///< w x h, every byte `fill` (255: white)
  Rgb at(int x, int y) const;     ///< precondition: inside
  void set(int x, int y, const Rgb& c);  ///< channels clamped to [0, 1]; precondition: inside
  bool consistent() const;        ///< width, height > 0 and rgb.size() == width * height * 3
};

/// Bilinear lookup of `img` repeated with period 1 in u and v; v up (v = 1 is the top row), as
/// OBJ texture coordinates. Precondition: img.consistent().
Rgb sample_repeating(const Image& img, const Eigen::Vector2d& uv);

/// `a` and `b` side by side, tops aligned, white below the shorter one.
Image side_by_side(const Image& a, const Image& b);

/// Reads a PNG (RGB or RGBA; alpha composited over white). Throws IOError naming the file.
Image read_png(const std::string& path);

/// Writes the image as PNG atomically (temp name + rename; the folder must exist). Throws
/// InputError for an inconsistent image, IOError when it cannot be written.
void write_png(const Image& img, const std::string& path);

}  // namespace orb

#pragma once
// A fast PNG encoder for the plane pictures and the 3D renders (8-bit RGB, each row
// filtered by its left neighbour, one zlib stream at the fastest level). Cairo's own
// cairo_surface_write_to_png (libpng's defaults: adaptive filters, zlib level 6) took about
// half the time of a million-face tile picture.
#include <cstdint>
#include <string>

namespace orb::detail {

/// The PNG file of w x h pixels (each 0x??RRGGBB, Cairo's RGB24; `stride` pixels per row).
/// Precondition: w, h >= 1.
std::string encode_png_rgb(const std::uint32_t* pixels, int stride, int w, int h);

/// The PNG file of w x h pixels given as RGB bytes, row-major (orb::Image's layout).
/// Precondition: w, h >= 1.
std::string encode_png_rgb8(const std::uint8_t* rgb, int w, int h);

/// encode_png_rgb written to `path` (the caller's temporary name). Throws IOError naming
/// `shown` (the final name) if it cannot be written.
void write_png_rgb(const std::string& path, const std::string& shown, const std::uint32_t* pixels, int stride,
                   int w, int h);
/// `bytes` written to `path` in one piece (the caller's temporary name). Throws IOError naming
/// `shown` if it cannot be written.
void write_file_bytes(const std::string& path, const std::string& shown, const std::string& bytes);
/// encode_png_rgb8 written to `path`, as write_png_rgb.
void write_png_rgb8(const std::string& path, const std::string& shown, const std::uint8_t* rgb, int w, int h);

}  // namespace orb::detail

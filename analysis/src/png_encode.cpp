// PNG encoding: signature, IHDR, one IDAT (zlib stream of Sub-filtered rows), IEND; each chunk
// with its CRC-32 (zlib's crc32).
#include "orbifold/analysis/png_encode.h"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "orbifold/core/errors.h"

namespace orb::detail {

namespace {

void put32(std::string& s, std::uint32_t v) {
  s += static_cast<char>(v >> 24 & 255);
  s += static_cast<char>(v >> 16 & 255);
  s += static_cast<char>(v >> 8 & 255);
  s += static_cast<char>(v & 255);
}

void chunk(std::string& out, const char* type, const unsigned char* data, size_t n) {
  put32(out, static_cast<std::uint32_t>(n));
  const size_t at = out.size();
  out.append(type, 4);
  out.append(reinterpret_cast<const char*>(data), n);
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + at), static_cast<uInt>(4 + n));
  put32(out, static_cast<std::uint32_t>(crc));
}

// The PNG file of w x h pixels whose row y is fetched as RGB bytes by rgb_row(y, out).
template <class RowFn>
std::string encode_rows(int w, int h, const RowFn& rgb_row) {
  ORB_ASSERT(w >= 1 && h >= 1, "encode_png_rgb: empty image");
  z_stream z{};
  // Level 1 with run-length matching only: the filtered rows of flat-coloured regions are runs
  // of zeros; measured 3-4x faster than level 6 for files about 1.3x larger.
  const int init = deflateInit2(&z, 1, Z_DEFLATED, 15, 8, Z_RLE);
  ORB_ASSERT(init == Z_OK, "encode_png_rgb: deflateInit2 failed");
  const size_t row_bytes = 1 + 3 * static_cast<size_t>(w);
  std::vector<unsigned char> rgb(3 * static_cast<size_t>(w)), row(row_bytes);
  std::vector<unsigned char> idat(deflateBound(&z, static_cast<uLong>(row_bytes * h)) + 64);
  z.next_out = idat.data();
  z.avail_out = static_cast<uInt>(idat.size());
  for (int y = 0; y < h; ++y) {
    const unsigned char* p = rgb_row(y, rgb.data());
    row[0] = 1;  // filter Sub: each byte minus the same channel of the pixel to its left
    row[1] = p[0];
    row[2] = p[1];
    row[3] = p[2];
    for (size_t i = 3; i < 3 * static_cast<size_t>(w); ++i) row[1 + i] = static_cast<unsigned char>(p[i] - p[i - 3]);
    z.next_in = row.data();
    z.avail_in = static_cast<uInt>(row_bytes);
    const int st = deflate(&z, y + 1 == h ? Z_FINISH : Z_NO_FLUSH);
    ORB_ASSERT(st == Z_OK || st == Z_STREAM_END, "encode_png_rgb: deflate failed");
    ORB_ASSERT(z.avail_in == 0, "encode_png_rgb: output buffer too small");
  }
  const size_t n = idat.size() - z.avail_out;
  deflateEnd(&z);

  std::string out("\x89PNG\r\n\x1a\n", 8);
  unsigned char ihdr[13];
  const std::uint32_t W = static_cast<std::uint32_t>(w), H = static_cast<std::uint32_t>(h);
  for (int k = 0; k < 4; ++k) {
    ihdr[k] = static_cast<unsigned char>(W >> (24 - 8 * k) & 255);
    ihdr[4 + k] = static_cast<unsigned char>(H >> (24 - 8 * k) & 255);
  }
  ihdr[8] = 8;   // bit depth
  ihdr[9] = 2;   // colour type: RGB
  ihdr[10] = 0;  // deflate
  ihdr[11] = 0;  // adaptive filtering (per-row filter byte)
  ihdr[12] = 0;  // no interlace
  chunk(out, "IHDR", ihdr, sizeof ihdr);
  chunk(out, "IDAT", idat.data(), n);
  const unsigned char none[1] = {0};
  chunk(out, "IEND", none, 0);
  return out;
}

}  // namespace

void write_file_bytes(const std::string& path, const std::string& shown, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw IOError("cannot write " + shown + ": " + std::strerror(errno));
  const size_t put = std::fwrite(bytes.data(), 1, bytes.size(), f);
  const bool ok = put == bytes.size() && std::fflush(f) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) throw IOError("cannot write " + shown + ": " + std::strerror(ok ? errno : err));
}

std::string encode_png_rgb(const std::uint32_t* pixels, int stride, int w, int h) {
  return encode_rows(w, h, [&](int y, unsigned char* out) {
    const std::uint32_t* p = pixels + static_cast<size_t>(y) * stride;
    for (int x = 0; x < w; ++x) {
      out[3 * x] = static_cast<unsigned char>(p[x] >> 16 & 255);
      out[3 * x + 1] = static_cast<unsigned char>(p[x] >> 8 & 255);
      out[3 * x + 2] = static_cast<unsigned char>(p[x] & 255);
    }
    return static_cast<const unsigned char*>(out);
  });
}

std::string encode_png_rgb8(const std::uint8_t* rgb, int w, int h) {
  return encode_rows(w, h, [&](int y, unsigned char*) { return rgb + 3 * static_cast<size_t>(w) * y; });
}

void write_png_rgb(const std::string& path, const std::string& shown, const std::uint32_t* pixels, int stride,
                   int w, int h) {
  write_file_bytes(path, shown, encode_png_rgb(pixels, stride, w, h));
}

void write_png_rgb8(const std::string& path, const std::string& shown, const std::uint8_t* rgb, int w, int h) {
  write_file_bytes(path, shown, encode_png_rgb8(rgb, w, h));
}

}  // namespace orb::detail

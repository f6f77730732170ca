#pragma once
// Private to the mesh readers and writers (io_common.cpp, io_obj.cpp, io_off.cpp, io_ply.cpp) and
// the UV layout reader (uv_obj.cpp): the whole-file buffer, the OBJ keyword, the number scanners
// and the line cursor every text reader uses, and the number formatting the writers share. The
// scanners are inline: they run once per number read.
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/number_text.h"

namespace orb::io_detail {

constexpr long long kMaxCount = std::numeric_limits<int>::max() - 1;

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_ws_or_nl(char c) { return is_space(c) || c == '\n'; }

/// The statement keyword of an OBJ line [p, eol) ("v", "vt", "f", ...; empty for blank and
/// comment lines).
inline std::string_view obj_keyword(const char* p, const char* eol) {
  while (p < eol && is_space(*p)) ++p;
  if (p >= eol || *p == '#') return {};
  const char* k = p;
  while (p < eol && !is_space(*p)) ++p;
  return {k, static_cast<size_t>(p - k)};
}

/// Printable, quoted, truncated rendering of the token at p (for "found ..." in messages).
std::string describe_token(const char* p, const char* end);

/// The file name's extension in lower case (".obj").
std::string lower_extension(const std::string& path);

/// A whole file in memory (uninitialised allocation, so that large files are touched once).
struct FileBytes {
  std::unique_ptr<char[]> data;
  size_t size = 0;
  std::string_view view() const { return {data.get(), size}; }
};

/// Reads the file into memory; IOError for a folder, an unopenable file or a read error.
FileBytes read_whole_file(const std::string& path);

/// Rejects text input that contains NUL bytes (binary data handed to a text reader).
void check_text(std::string_view bytes, const std::string& name);

/// For a decimal number text that from_chars found out of range: > 0 if its magnitude is >= 1
/// (overflow), <= 0 if below 1 (underflow). Integer-part digits (without leading zeros), or minus
/// the zeros after the point before the first significant digit, plus the exponent.
long long decimal_magnitude(const char* p, const char* end);

/// Reads a decimal number at p (optional sign, "nan"/"inf" accepted here and rejected by the
/// callers); returns the end of what was read, or nullptr. Underflow reads as signed zero,
/// overflow as signed infinity (from_chars reports both as out of range).
inline const char* scan_real(const char* p, const char* end, double& v) {
  const char* q = p;
  if (q < end && *q == '+' && q + 1 < end && q[1] != '-' && q[1] != '+') ++q;
  const auto r = std::from_chars(q, end, v, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) {
    const bool neg = *q == '-';
    v = decimal_magnitude(q, r.ptr) > 0 ? (neg ? -HUGE_VAL : HUGE_VAL) : (neg ? -0.0 : 0.0);
    return r.ptr;
  }
  return r.ec == std::errc() ? r.ptr : nullptr;
}

/// Reads an integer at p (optional sign) within +-kMaxCount; returns its end, or nullptr.
inline const char* scan_integer(const char* p, const char* end, long long& v) {
  const char* q = p;
  if (q < end && *q == '+' && q + 1 < end && q[1] != '-' && q[1] != '+') ++q;
  const auto r = std::from_chars(q, end, v);
  if (r.ec != std::errc() || v > kMaxCount || v < -kMaxCount) return nullptr;
  return r.ptr;
}

/// Cursor over one line [p, end) of a text file, with its line number for messages.
struct LineCursor {
  const char* p;
  const char* end;
  const std::string* name;
  long long line;

  void skip_ws() {
    while (p < end && is_space(*p)) ++p;
  }
  bool at_end() {
    skip_ws();
    return p >= end;
  }
  [[noreturn]] void fail(const std::string& expected) const {
    std::string found = p >= end ? std::string("end of line") : describe_token(p, end);
    throw IOError(*name + ":" + std::to_string(line) + ": expected " + expected + ", found " + found);
  }
  bool token_ends(const char* q) const { return q >= end || is_ws_or_nl(*q); }

  /// A finite double; `what` names it in the message.
  double number(const char* what) {
    skip_ws();
    if (p >= end) fail(what);
    double v = 0;
    const char* after = scan_real(p, end, v);
    if (!after || !token_ends(after)) fail(what);
    if (!std::isfinite(v)) fail(std::string("finite ") + what);
    p = after;
    return v;
  }

  /// An integer (optional sign), whole token unless `allow_slash` (then it may be followed by '/').
  long long integer(const char* what, bool allow_slash = false) {
    skip_ws();
    if (p >= end) fail(what);
    long long v = 0;
    const char* after = scan_integer(p, end, v);
    if (!after || (!token_ends(after) && !(allow_slash && *after == '/'))) fail(what);
    p = after;
    return v;
  }
};

/// The mesh from the parsed coordinates and CSR faces; IOError if there is no face.
PolyMesh finish_mesh(std::vector<double>& xyz, std::vector<int>& fstart, std::vector<int>& fidx,
                     const std::string& name);

inline void append_double(std::string& s, double x) { append_shortest(s, x); }  // reads back exactly
inline void append_int(std::string& s, long long x) { append_integer(s, x); }

/// MeshError naming the face if a face index is outside the vertex range.
void check_faces(const TriMesh& m, const std::string& path);

/// The vertex lines "x y z" and face lines "3 a b c" shared by OFF and ascii PLY.
void append_ascii_body(std::string& s, const TriMesh& m);
/// Appends `prefix`, the n numbers x[0..n-1] separated by spaces, and a newline (a vertex line).
inline void append_numbers_line(std::string& s, const char* prefix, const double* x, int n) {
  s += prefix;
  for (int k = 0; k < n; ++k) {
    if (k) s += ' ';
    append_double(s, x[k]);
  }
  s += '\n';
}

}  // namespace orb::io_detail

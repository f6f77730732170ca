// Mesh readers (OBJ, OFF, PLY ascii/binary) and writers. Every reader parses a whole-file buffer
// with hand-written scanners (std::from_chars), checks every count against what the remaining bytes
// could hold before allocating, and reports malformed input as IOError("name:line: expected X,
// found Y") or, inside binary PLY data, IOError("name: byte offset N: expected X, found Y").
#include "orbifold/core/io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <system_error>
#include <vector>

#include "huge_pages.h"
#include "orbifold/core/errors.h"

namespace orb {
namespace {

constexpr long long kMaxCount = std::numeric_limits<int>::max() - 1;

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_ws_or_nl(char c) { return is_space(c) || c == '\n'; }

/// Printable, quoted, truncated rendering of the token at p (for "found ..." in messages).
std::string describe_token(const char* p, const char* end) {
  if (p >= end) return "end of file";
  if (*p == '\n') return "end of line";
  std::string s = "'";
  int n = 0;
  for (; p < end && !is_ws_or_nl(*p); ++p, ++n) {
    if (n == 24) {
      s += "...";
      break;
    }
    unsigned char c = static_cast<unsigned char>(*p);
    if (c >= 32 && c < 127) {
      s += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      s += buf;
    }
  }
  return s + "'";
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// A whole file in memory (uninitialised allocation, so that large files are touched once).
struct FileBytes {
  std::unique_ptr<char[]> data;
  size_t size = 0;
  std::string_view view() const { return {data.get(), size}; }
};

FileBytes read_whole_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IOError(path + ": expected a mesh file, found a folder");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw IOError(path + ": cannot open for reading (" + std::strerror(errno) + ")");
  FileBytes b;
  const auto fsize = std::filesystem::file_size(path, ec);
  size_t cap = ec ? size_t(1) << 16 : static_cast<size_t>(fsize) + 1;  // +1: detects growth at once
  b.data.reset(new char[cap]);
  detail::advise_huge_pages(b.data.get(), cap);
  for (;;) {
    b.size += std::fread(b.data.get() + b.size, 1, cap - b.size, f);
    if (b.size < cap) break;  // end of file or error
    std::unique_ptr<char[]> bigger(new char[2 * cap]);
    std::memcpy(bigger.get(), b.data.get(), b.size);
    b.data = std::move(bigger);
    cap *= 2;
  }
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw IOError(path + ": read error");
  return b;
}

/// Rejects text input that contains NUL bytes (binary data handed to a text reader).
void check_text(std::string_view bytes, const std::string& name) {
  const void* z = std::memchr(bytes.data(), 0, bytes.size());
  if (!z) return;
  const char* zp = static_cast<const char*>(z);
  long long line = 1 + std::count(bytes.data(), zp, '\n');
  throw IOError(name + ":" + std::to_string(line) + ": expected text, found a NUL byte (binary file?)");
}

/// For a decimal number text that from_chars found out of range: > 0 if its magnitude is >= 1
/// (overflow), <= 0 if below 1 (underflow). Integer-part digits (without leading zeros), or minus
/// the zeros after the point before the first significant digit, plus the exponent.
long long decimal_magnitude(const char* p, const char* end) {
  if (p < end && (*p == '-' || *p == '+')) ++p;
  long long digits = 0;
  bool seen_nonzero = false, after_point = false;
  for (; p < end && *p != 'e' && *p != 'E'; ++p) {
    if (*p == '.') {
      after_point = true;
    } else if (*p >= '0' && *p <= '9') {
      if (*p != '0') seen_nonzero = true;
      if (!after_point && seen_nonzero) ++digits;
      if (after_point && !seen_nonzero) --digits;
    }
  }
  long long exp = 0;
  if (p < end) {  // exponent
    ++p;
    bool neg = false;
    if (p < end && (*p == '-' || *p == '+')) neg = *p++ == '-';
    for (; p < end && *p >= '0' && *p <= '9'; ++p) exp = std::min<long long>(exp * 10 + (*p - '0'), 1000000000LL);
    if (neg) exp = -exp;
  }
  return digits + exp;
}

/// Reads a decimal number at p (optional sign, "nan"/"inf" accepted here and rejected by the
/// callers); returns the end of what was read, or nullptr. Underflow reads as signed zero,
/// overflow as signed infinity (from_chars reports both as out of range).
const char* scan_real(const char* p, const char* end, double& v) {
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
const char* scan_integer(const char* p, const char* end, long long& v) {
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

PolyMesh finish_mesh(std::vector<double>& xyz, std::vector<int>& fstart, std::vector<int>& fidx,
                     const std::string& name) {
  if (fstart.size() < 2) throw IOError(name + ": expected at least one face, found none");
  PolyMesh m;
  const Eigen::Index nv = static_cast<Eigen::Index>(xyz.size() / 3);
  m.V.resize(nv, 3);
  detail::advise_huge_pages(m.V.data(), sizeof(double) * xyz.size());
  if (nv > 0) std::memcpy(m.V.data(), xyz.data(), sizeof(double) * xyz.size());
  m.face_start = std::move(fstart);
  m.face_index = std::move(fidx);
  m.source = name;
  return m;
}

// ------------------------------------------------------------------------------------------ OBJ

}  // namespace

namespace {
/// The statement keyword of an OBJ line ("v", "f", ...; empty for blank and comment lines).
inline std::string_view obj_keyword(const char* p, const char* eol) {
  while (p < eol && is_space(*p)) ++p;
  if (p >= eol || *p == '#') return {};
  const char* k = p;
  while (p < eol && !is_space(*p)) ++p;
  return {k, static_cast<size_t>(p - k)};
}
}  // namespace

PolyMesh read_obj_buffer(std::string_view bytes, const std::string& name) {
  check_text(bytes, name);
  const char* p = bytes.data();
  const char* const end = p + bytes.size();
  if (end - p >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;  // UTF-8 byte order mark
  // First pass: count v and f lines so that storage is allocated once, at its final size.
  size_t count_v = 0, count_f = 0;
  for (const char* q = p; q < end;) {
    const char* eol = static_cast<const char*>(std::memchr(q, '\n', static_cast<size_t>(end - q)));
    if (!eol) eol = end;
    const std::string_view kw = obj_keyword(q, eol);
    if (kw.size() == 1) {
      count_v += kw[0] == 'v';
      count_f += kw[0] == 'f';
    }
    q = eol < end ? eol + 1 : end;
  }
  std::vector<double> xyz;
  std::vector<int> fstart, fidx;
  detail::reserve_huge(xyz, 3 * count_v);
  detail::reserve_huge(fstart, count_f + 1);
  detail::reserve_huge(fidx, 3 * count_f);  // grows (once) for polygons
  fstart.push_back(0);
  long long line = 0;
  long long max_index = -1, max_index_line = 0;  // positive references are checked at the end
  while (p < end) {
    ++line;
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    if (!eol) eol = end;
    const std::string_view kwv = obj_keyword(p, eol);
    LineCursor c{kwv.data() + kwv.size(), eol, &name, line};
    p = eol < end ? eol + 1 : end;
    if (kwv.empty()) continue;
    const char* kw = kwv.data();
    const size_t kwlen = kwv.size();
    if (kwlen == 1 && kw[0] == 'v') {
      if (xyz.size() / 3 >= static_cast<size_t>(kMaxCount)) c.fail("fewer vertices");
      double x = c.number("x coordinate");
      double y = c.number("y coordinate");
      double z = c.number("z coordinate");
      xyz.push_back(x);
      xyz.push_back(y);
      xyz.push_back(z);
      // Anything after x y z (w, vertex colours) is ignored.
    } else if (kwlen == 1 && kw[0] == 'f') {
      const long long nv = static_cast<long long>(xyz.size() / 3);
      int count = 0;
      while (!c.at_end() && *c.p != '#') {  // a trailing comment ends the face
        long long i = c.integer("a vertex index (v, v/vt, v//vn or v/vt/vn)", true);
        // Skip "/vt/vn" (texture and normal indices are not used).
        while (c.p < eol && !is_space(*c.p)) {
          char ch = *c.p;
          if (ch != '/' && ch != '-' && ch != '+' && !(ch >= '0' && ch <= '9'))
            c.fail("a vertex reference of the form v, v/vt, v//vn or v/vt/vn");
          ++c.p;
        }
        long long idx;
        if (i > 0) {
          idx = i - 1;
          if (idx > max_index) {
            max_index = idx;
            max_index_line = line;
          }
        } else if (i < 0) {
          idx = nv + i;
          if (idx < 0)
            throw IOError(name + ":" + std::to_string(line) + ": expected a relative vertex index in -" +
                          std::to_string(nv) + "..-1, found " + std::to_string(i));
        } else {
          throw IOError(name + ":" + std::to_string(line) +
                        ": expected a vertex index (1-based, or negative relative), found 0");
        }
        fidx.push_back(static_cast<int>(idx));
        ++count;
      }
      if (count < 3)
        throw IOError(name + ":" + std::to_string(line) + ": expected a face with at least 3 vertices, found " +
                      std::to_string(count));
      if (fidx.size() >= static_cast<size_t>(kMaxCount) || fstart.size() >= static_cast<size_t>(kMaxCount))
        c.fail("fewer faces");
      fstart.push_back(static_cast<int>(fidx.size()));
    } else if (std::isalpha(static_cast<unsigned char>(kw[0])) || kw[0] == '_') {
      // vt, vn, vp, g, o, s, l, p, usemtl, mtllib, ...: not needed.
    } else {
      c.p = kw;
      c.fail("an OBJ statement (v, f, vt, vn, g, ... or # comment)");
    }
  }
  const long long nv = static_cast<long long>(xyz.size() / 3);
  if (max_index >= nv)
    throw IOError(name + ":" + std::to_string(max_index_line) + ": expected a vertex index in 1.." +
                  std::to_string(nv) + ", found " + std::to_string(max_index + 1));
  return finish_mesh(xyz, fstart, fidx, name);
}

// ------------------------------------------------------------------------------------------ OFF

namespace {

/// Line-by-line scanner that skips blank and comment lines.
struct LineScanner {
  const char* p;
  const char* end;
  const std::string* name;
  long long line = 0;
  /// Next line with content (comment after '#' stripped), or false at end of file.
  bool next(LineCursor& c) {
    while (p < end) {
      ++line;
      const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
      if (!eol) eol = end;
      const char* hash = static_cast<const char*>(std::memchr(p, '#', static_cast<size_t>(eol - p)));
      c = LineCursor{p, hash ? hash : eol, name, line};
      p = eol < end ? eol + 1 : end;
      if (!c.at_end()) return true;
    }
    return false;
  }
  [[noreturn]] void fail_eof(const std::string& expected) const {
    throw IOError(*name + ":" + std::to_string(line) + ": expected " + expected + ", found end of file");
  }
};

}  // namespace

PolyMesh read_off_buffer(std::string_view bytes, const std::string& name) {
  check_text(bytes, name);
  const char* begin = bytes.data();
  const char* end = begin + bytes.size();
  if (end - begin >= 3 && std::memcmp(begin, "\xEF\xBB\xBF", 3) == 0) begin += 3;
  LineScanner sc{begin, end, &name};
  LineCursor c{};
  if (!sc.next(c)) sc.fail_eof("an 'OFF' header");
  // Header keyword: OFF, or a variant with per-vertex extras (COFF, NOFF, CNOFF, STOFF, ...)
  // whose additional values on each vertex line are ignored. A missing keyword is tolerated.
  if (!(std::isdigit(static_cast<unsigned char>(*c.p)) || *c.p == '+')) {
    const char* t = c.p;
    while (c.p < c.end && !is_space(*c.p)) ++c.p;
    std::string kw(t, c.p);
    bool ok = kw.size() >= 3 && kw.compare(kw.size() - 3, 3, "OFF") == 0;
    for (char ch : kw) ok = ok && (ch >= 'A' && ch <= 'Z');
    if (!ok) {
      c.p = t;
      c.fail("an 'OFF' header");
    }
    if (!c.at_end()) {
      const char* t2 = c.p;
      while (c.p < c.end && !is_space(*c.p)) ++c.p;
      if (std::string(t2, c.p) == "BINARY") {
        c.p = t2;
        c.fail("an ascii OFF file (binary OFF is not supported)");
      }
      c.p = t2;  // counts on the header line
    } else if (!sc.next(c)) {
      sc.fail_eof("vertex, face and edge counts");
    }
  }
  const long long nv = c.integer("a vertex count");
  const long long nf = c.integer("a face count");
  if (nv < 0 || nf < 0) {
    throw IOError(name + ":" + std::to_string(c.line) + ": expected non-negative counts, found " +
                  std::to_string(nv) + " " + std::to_string(nf));
  }
  // Edge count (optional) is ignored.
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line at least 8 ("3 0 1 2\n").
  const long long remaining = static_cast<long long>(end - sc.p) + 1;
  if (nv > remaining / 6 || nf > remaining / 8 || 6 * nv + 8 * nf > remaining) {
    throw IOError(name + ":" + std::to_string(c.line) + ": expected counts that fit in the " +
                  std::to_string(remaining - 1) + " remaining bytes (truncated file?), found " +
                  std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces");
  }
  std::vector<double> xyz;
  detail::reserve_huge(xyz, static_cast<size_t>(3 * nv));
  for (long long i = 0; i < nv; ++i) {
    if (!sc.next(c)) sc.fail_eof("vertex " + std::to_string(i + 1) + " of " + std::to_string(nv));
    xyz.push_back(c.number("x coordinate"));
    xyz.push_back(c.number("y coordinate"));
    xyz.push_back(c.number("z coordinate"));
  }
  std::vector<int> fstart, fidx;
  detail::reserve_huge(fstart, static_cast<size_t>(nf + 1));
  fstart.push_back(0);
  detail::reserve_huge(fidx, static_cast<size_t>(3 * nf));
  for (long long f = 0; f < nf; ++f) {
    if (!sc.next(c)) sc.fail_eof("face " + std::to_string(f + 1) + " of " + std::to_string(nf));
    const char* at = c.p;
    long long n = c.integer("a polygon size");
    if (n < 3 || n > static_cast<long long>(c.end - c.p) / 2) {
      c.p = at;
      c.fail(n < 3 ? "a polygon size >= 3" : "a polygon size matching the indices on the line");
    }
    if (fidx.size() + static_cast<size_t>(n) >= static_cast<size_t>(kMaxCount)) c.fail("fewer face indices");
    for (long long k = 0; k < n; ++k) {
      const char* at2 = (c.skip_ws(), c.p);
      long long i = c.integer("a vertex index");
      if (i < 0 || i >= nv) {
        c.p = at2;
        c.fail("a vertex index in 0.." + std::to_string(nv - 1));
      }
      fidx.push_back(static_cast<int>(i));
    }
    // Optional face colour after the indices is ignored.
    fstart.push_back(static_cast<int>(fidx.size()));
  }
  return finish_mesh(xyz, fstart, fidx, name);
}

// ------------------------------------------------------------------------------------------ PLY

namespace {

enum class PlyType { I8, U8, I16, U16, I32, U32, F32, F64 };

bool ply_type_from_name(const std::string& s, PlyType& t) {
  static const struct {
    const char* name;
    PlyType t;
  } table[] = {{"char", PlyType::I8},     {"int8", PlyType::I8},     {"uchar", PlyType::U8},
               {"uint8", PlyType::U8},    {"short", PlyType::I16},   {"int16", PlyType::I16},
               {"ushort", PlyType::U16},  {"uint16", PlyType::U16},  {"int", PlyType::I32},
               {"int32", PlyType::I32},   {"uint", PlyType::U32},    {"uint32", PlyType::U32},
               {"float", PlyType::F32},   {"float32", PlyType::F32}, {"double", PlyType::F64},
               {"float64", PlyType::F64}};
  for (const auto& e : table)
    if (s == e.name) {
      t = e.t;
      return true;
    }
  return false;
}
size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::I8: case PlyType::U8: return 1;
    case PlyType::I16: case PlyType::U16: return 2;
    case PlyType::I32: case PlyType::U32: case PlyType::F32: return 4;
    case PlyType::F64: return 8;
  }
  return 1;
}
bool ply_is_float(PlyType t) { return t == PlyType::F32 || t == PlyType::F64; }

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::U8, type = PlyType::F32;
};
struct PlyElement {
  std::string name;
  unsigned long long count = 0;
  long long line = 0;
  std::vector<PlyProperty> props;
};

bool host_little_endian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

/// What is being read, for messages; formatted only when an error is thrown.
struct What {
  const char* text;         // e.g. "x coordinate of vertex "
  unsigned long long item;  // appended to text
  const std::string* prop = nullptr;  // or a property name: text + "'" + name + "'"
  std::string str() const {
    if (prop) return std::string(text) + "'" + *prop + "'";
    return std::string(text) + std::to_string(item);
  }
};

/// Bounds-checked reader of binary PLY data; positions in messages are absolute byte offsets.
struct BinaryPly {
  const unsigned char* data;
  size_t size, pos;
  bool swap;
  const std::string* name;

  [[noreturn]] void fail_at(size_t at, const std::string& expected, const std::string& found) const {
    throw IOError(*name + ": byte offset " + std::to_string(at) + ": expected " + expected + ", found " + found);
  }
  size_t remaining() const { return size - pos; }
  void need(size_t n, const What& w) const {
    if (n > size - pos) fail_at(pos, w.str(), "end of file");
  }
  template <class T>
  T raw() {
    T v;
    unsigned char b[sizeof(T)];
    std::memcpy(b, data + pos, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    std::memcpy(&v, b, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  double real(PlyType t, const What& w) {
    need(ply_size(t), w);
    switch (t) {
      case PlyType::I8: return raw<std::int8_t>();
      case PlyType::U8: return raw<std::uint8_t>();
      case PlyType::I16: return raw<std::int16_t>();
      case PlyType::U16: return raw<std::uint16_t>();
      case PlyType::I32: return raw<std::int32_t>();
      case PlyType::U32: return raw<std::uint32_t>();
      case PlyType::F32: return raw<float>();
      case PlyType::F64: return raw<double>();
    }
    return 0;
  }
  long long integer(PlyType t, const What& w) {
    need(ply_size(t), w);
    switch (t) {
      case PlyType::I8: return raw<std::int8_t>();
      case PlyType::U8: return raw<std::uint8_t>();
      case PlyType::I16: return raw<std::int16_t>();
      case PlyType::U16: return raw<std::uint16_t>();
      case PlyType::I32: return raw<std::int32_t>();
      case PlyType::U32: return raw<std::uint32_t>();
      default: fail_at(pos, w.str(), "a floating-point type");  // rejected at header time already
    }
    return 0;
  }
  void skip(const PlyProperty& p) {
    if (!p.is_list) {
      need(ply_size(p.type), What{"property ", 0, &p.name});
      pos += ply_size(p.type);
      return;
    }
    const size_t at = pos;
    const long long n = integer(p.count_type, What{"list length of ", 0, &p.name});
    if (n < 0) fail_at(at, "a non-negative list length for '" + p.name + "'", std::to_string(n));
    const size_t s = ply_size(p.type);
    if (static_cast<unsigned long long>(n) > remaining() / s) fail_at(pos, "list '" + p.name + "' data", "end of file");
    pos += static_cast<size_t>(n) * s;
  }
  void settle() {}
  std::string where() const { return "byte offset " + std::to_string(pos); }
};

/// Whitespace-token reader of ascii PLY data; positions in messages are line numbers.
struct AsciiPly {
  const char* p;
  const char* end;
  long long line;
  const std::string* name;

  [[noreturn]] void fail(const std::string& expected) const {
    throw IOError(*name + ":" + std::to_string(line) + ": expected " + expected + ", found " + describe_token(p, end));
  }
  void skip_ws() {
    while (p < end && is_ws_or_nl(*p)) {
      if (*p == '\n') ++line;
      ++p;
    }
  }
  size_t remaining() const { return static_cast<size_t>(end - p); }
  void settle() { skip_ws(); }  // so that a copy taken before a read points at the value
  /// The whitespace-delimited token at p.
  const char* token_end(const What& w) {
    skip_ws();
    if (p >= end) fail(w.str());
    const char* q = p;
    while (q < end && !is_ws_or_nl(*q)) ++q;
    return q;
  }
  /// Any number (non-finite values are returned, for the caller to report).
  double real(PlyType, const What& w) {
    const char* q = token_end(w);
    double v = 0;
    if (scan_real(p, q, v) != q) fail(w.str());
    p = q;
    return v;
  }
  long long integer(PlyType, const What& w) {
    const char* q = token_end(w);
    long long v = 0;
    if (scan_integer(p, q, v) != q) fail(w.str());
    p = q;
    return v;
  }
  void skip_token(const PlyProperty& pr) {
    skip_ws();
    if (p >= end) fail("property '" + pr.name + "'");
    while (p < end && !is_ws_or_nl(*p)) ++p;
  }
  void skip(const PlyProperty& pr) {
    if (!pr.is_list) {
      skip_token(pr);
      return;
    }
    skip_ws();
    const char* at = p;
    const long long n = integer(pr.count_type, What{"list length of ", 0, &pr.name});
    if (n < 0 || static_cast<unsigned long long>(n) > remaining()) {
      p = at;
      fail("a list length for '" + pr.name + "' that fits in the file");
    }
    for (long long k = 0; k < n; ++k) skip_token(pr);
  }
  std::string where() const { return std::to_string(line); }
};

template <class Reader>
[[noreturn]] void fail_value(const Reader& r, const std::string& expected, const std::string& found);
template <>
[[noreturn]] void fail_value(const BinaryPly& r, const std::string& expected, const std::string& found) {
  r.fail_at(r.pos, expected, found);
}
template <>
[[noreturn]] void fail_value(const AsciiPly& r, const std::string& expected, const std::string& found) {
  throw IOError(*r.name + ":" + std::to_string(r.line) + ": expected " + expected + ", found " + found);
}

struct PlyLayout {
  int vertex_elem = -1, face_elem = -1;
  int px = -1, py = -1, pz = -1, pface = -1;
};

template <class Reader>
PolyMesh read_ply_body(Reader& r, const std::vector<PlyElement>& elems, const PlyLayout& L, bool binary,
                       const std::string& name) {
  std::vector<double> xyz;
  std::vector<int> fstart{0}, fidx;
  long long max_index = -1;
  Reader max_at = r;  // where the largest vertex index was read
  for (int ei = 0; ei < static_cast<int>(elems.size()); ++ei) {
    const PlyElement& e = elems[static_cast<size_t>(ei)];
    if (e.count == 0) continue;
    // Smallest item: every scalar and every list length is present (binary: its size in bytes;
    // ascii: one token and one separator each). Counts beyond what the rest of the file could hold
    // are rejected before anything is allocated or looped over.
    unsigned long long min_item = 0;
    for (const auto& p : e.props) min_item += binary ? ply_size(p.is_list ? p.count_type : p.type) : 2;
    if (min_item == 0) continue;  // no properties: items occupy no data
    const unsigned long long room = binary ? r.remaining() : r.remaining() + 1;
    if (e.count > room / min_item)
      throw IOError(name + ":" + std::to_string(e.line) + ": expected an element count that fits in the " +
                    std::to_string(r.remaining()) + " bytes of data left (truncated file?), found " +
                    std::to_string(e.count) + " '" + e.name + "' elements");
    const bool is_vertex = ei == L.vertex_elem, is_face = ei == L.face_elem;
    if (is_vertex) detail::reserve_huge(xyz, static_cast<size_t>(3 * e.count));
    if (is_face) {
      detail::reserve_huge(fstart, static_cast<size_t>(e.count + 1));
      detail::reserve_huge(fidx, static_cast<size_t>(std::min<unsigned long long>(3 * e.count, r.remaining())));
    }
    static const char* const kAxis[3] = {"x coordinate of vertex ", "y coordinate of vertex ",
                                         "z coordinate of vertex "};
    for (unsigned long long item = 0; item < e.count; ++item) {
      double c[3] = {0, 0, 0};
      for (int pi = 0; pi < static_cast<int>(e.props.size()); ++pi) {
        const PlyProperty& p = e.props[static_cast<size_t>(pi)];
        if (is_vertex && (pi == L.px || pi == L.py || pi == L.pz)) {
          const int k = pi == L.px ? 0 : pi == L.py ? 1 : 2;
          r.settle();
          const Reader before = r;
          const double v = r.real(p.type, What{kAxis[k], item});
          if (!std::isfinite(v)) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", v);
            fail_value(before, "a finite " + What{kAxis[k], item}.str(), buf);
          }
          c[k] = v;
        } else if (is_face && pi == L.pface) {
          r.settle();
          const Reader before = r;
          const long long n = r.integer(p.count_type, What{"vertex count of face ", item});
          if (n < 3)
            fail_value(before, "a face with at least 3 vertices (face " + std::to_string(item) + ")", std::to_string(n));
          if (static_cast<unsigned long long>(n) > r.remaining() ||
              fidx.size() + static_cast<size_t>(n) >= static_cast<size_t>(kMaxCount))
            fail_value(before, "face " + std::to_string(item) + " to fit in the file", std::to_string(n) + " vertices");
          for (long long k = 0; k < n; ++k) {
            r.settle();
            const Reader at = r;
            const long long idx = r.integer(p.type, What{"vertex index of face ", item});
            if (idx < 0 || idx > kMaxCount)
              fail_value(at, std::string(idx < 0 ? "a vertex index >= 0" : "a vertex index below 2^31") + " (face " +
                                 std::to_string(item) + ")",
                         std::to_string(idx));
            if (idx > max_index) {
              max_index = idx;
              max_at = at;
            }
            fidx.push_back(static_cast<int>(idx));
          }
        } else {
          r.skip(p);
        }
      }
      if (is_vertex) xyz.insert(xyz.end(), c, c + 3);
      if (is_face) fstart.push_back(static_cast<int>(fidx.size()));
    }
  }
  const long long nv = static_cast<long long>(xyz.size() / 3);
  if (max_index >= nv) {
    throw IOError(name + (binary ? ": " : ":") + max_at.where() + ": expected a vertex index in 0.." +
                  std::to_string(nv - 1) + ", found " + std::to_string(max_index));
  }
  return finish_mesh(xyz, fstart, fidx, name);
}

}  // namespace

PolyMesh read_ply_buffer(std::string_view bytes, const std::string& name) {
  const char* const begin = bytes.data();
  const char* const end = begin + bytes.size();
  const char* p = begin;
  long long line = 0;
  enum class Format { None, Ascii, BinLE, BinBE } format = Format::None;
  std::vector<PlyElement> elems;
  bool header_done = false;
  auto fail = [&](const std::string& expected, const std::string& found) {
    throw IOError(name + ":" + std::to_string(line) + ": expected " + expected + ", found " + found);
  };
  while (!header_done) {
    if (p >= end) {
      ++line;
      fail(line == 1 ? "'ply'" : "'end_header'", "end of file");
    }
    ++line;
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    if (!eol) eol = end;
    // Tokens of this header line.
    std::vector<std::string> tok;
    for (const char* q = p; q < eol;) {
      while (q < eol && is_space(*q)) ++q;
      const char* t = q;
      while (q < eol && !is_space(*q)) ++q;
      if (q > t) tok.emplace_back(t, q);
      if (tok.size() > 8) break;  // no header line needs more
    }
    const char* line_start = p;
    p = eol < end ? eol + 1 : end;
    auto found_line = [&]() { return describe_token(line_start, eol); };
    if (line == 1) {
      if (tok.size() != 1 || tok[0] != "ply") fail("'ply'", found_line());
      continue;
    }
    if (tok.empty()) continue;
    const std::string& kw = tok[0];
    if (kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      if (tok.size() < 3) fail("'format <ascii|binary_little_endian|binary_big_endian> 1.0'", found_line());
      if (tok[1] == "ascii") format = Format::Ascii;
      else if (tok[1] == "binary_little_endian") format = Format::BinLE;
      else if (tok[1] == "binary_big_endian") format = Format::BinBE;
      else fail("ascii, binary_little_endian or binary_big_endian", "'" + tok[1] + "'");
    } else if (kw == "element") {
      if (tok.size() < 3) fail("'element <name> <count>'", found_line());
      PlyElement e;
      e.name = tok[1];
      e.line = line;
      auto r = std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(), e.count);
      if (r.ec != std::errc() || r.ptr != tok[2].data() + tok[2].size())
        fail("an element count", "'" + tok[2] + "'");
      if (elems.size() > 10000) fail("fewer elements", std::to_string(elems.size()));
      elems.push_back(std::move(e));
    } else if (kw == "property") {
      if (elems.empty()) fail("'element' before 'property'", "'property'");
      PlyProperty pr;
      if (tok.size() >= 2 && tok[1] == "list") {
        if (tok.size() < 5) fail("'property list <count type> <index type> <name>'", found_line());
        pr.is_list = true;
        if (!ply_type_from_name(tok[2], pr.count_type)) fail("a PLY type", "'" + tok[2] + "'");
        if (!ply_type_from_name(tok[3], pr.type)) fail("a PLY type", "'" + tok[3] + "'");
        if (ply_is_float(pr.count_type)) fail("an integer list length type", "'" + tok[2] + "'");
        pr.name = tok[4];
      } else {
        if (tok.size() < 3) fail("'property <type> <name>'", found_line());
        if (!ply_type_from_name(tok[1], pr.type)) fail("a PLY type", "'" + tok[1] + "'");
        pr.name = tok[2];
      }
      if (elems.back().props.size() > 10000) fail("fewer properties", std::to_string(elems.back().props.size()));
      elems.back().props.push_back(std::move(pr));
    } else if (kw == "end_header") {
      header_done = true;
    } else {
      fail("a PLY header line (format, element, property, comment, end_header)", "'" + kw + "'");
    }
  }
  if (format == Format::None) fail("a 'format' line in the header", "none");
  PlyLayout L;
  for (int ei = 0; ei < static_cast<int>(elems.size()); ++ei) {
    const PlyElement& e = elems[static_cast<size_t>(ei)];
    if (e.name == "vertex" && L.vertex_elem < 0) {
      L.vertex_elem = ei;
      for (int pi = 0; pi < static_cast<int>(e.props.size()); ++pi) {
        const PlyProperty& pr = e.props[static_cast<size_t>(pi)];
        if (pr.is_list) continue;
        if (pr.name == "x" && L.px < 0) L.px = pi;
        if (pr.name == "y" && L.py < 0) L.py = pi;
        if (pr.name == "z" && L.pz < 0) L.pz = pi;
      }
      if (L.px < 0 || L.py < 0 || L.pz < 0)
        throw IOError(name + ":" + std::to_string(e.line) +
                      ": expected scalar properties x, y and z in element 'vertex', found none or only some");
      if (e.count > static_cast<unsigned long long>(kMaxCount))
        throw IOError(name + ":" + std::to_string(e.line) + ": expected fewer vertices, found " +
                      std::to_string(e.count));
    } else if (e.name == "face" && L.face_elem < 0) {
      L.face_elem = ei;
      for (int pi = 0; pi < static_cast<int>(e.props.size()); ++pi) {
        const PlyProperty& pr = e.props[static_cast<size_t>(pi)];
        if (pr.is_list && (pr.name == "vertex_indices" || pr.name == "vertex_index")) {
          L.pface = pi;
          break;
        }
      }
      if (L.pface < 0)
        throw IOError(name + ":" + std::to_string(e.line) +
                      ": expected a list property 'vertex_indices' in element 'face', found none");
      if (ply_is_float(e.props[static_cast<size_t>(L.pface)].type))
        throw IOError(name + ":" + std::to_string(e.line) + ": expected an integer vertex index type, found a float type");
      if (e.count > static_cast<unsigned long long>(kMaxCount))
        throw IOError(name + ":" + std::to_string(e.line) + ": expected fewer faces, found " +
                      std::to_string(e.count));
    }
  }
  if (L.vertex_elem < 0) throw IOError(name + ": expected an element 'vertex' in the header, found none");
  if (L.face_elem < 0) throw IOError(name + ": expected an element 'face' in the header, found none");
  if (format == Format::Ascii) {
    check_text(bytes, name);
    AsciiPly r{p, end, line + 1, &name};
    return read_ply_body(r, elems, L, false, name);
  }
  const bool file_le = format == Format::BinLE;
  BinaryPly r{reinterpret_cast<const unsigned char*>(begin), bytes.size(), static_cast<size_t>(p - begin),
              file_le != host_little_endian(), &name};
  return read_ply_body(r, elems, L, true, name);
}

// ---------------------------------------------------------------------------------- file readers

PolyMesh read_obj(const std::string& path) { return read_obj_buffer(read_whole_file(path).view(), path); }
PolyMesh read_off(const std::string& path) { return read_off_buffer(read_whole_file(path).view(), path); }
PolyMesh read_ply(const std::string& path) { return read_ply_buffer(read_whole_file(path).view(), path); }

PolyMesh read_poly_mesh(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return read_obj(path);
  if (ext == ".off") return read_off(path);
  if (ext == ".ply") return read_ply(path);
  throw IOError(path + ": expected a mesh file extension (.obj, .off, .ply), found '" + ext + "'");
}

namespace {
/// face_start must be a CSR offset array into face_index.
void check_csr(const PolyMesh& p) {
  const std::string src = p.source.empty() ? std::string("mesh") : p.source;
  if (p.face_start.empty()) throw MeshError(src + ": face_start is empty (expected #F+1 offsets)");
  for (size_t f = 0; f + 1 < p.face_start.size(); ++f)
    if (p.face_start[f + 1] < p.face_start[f] || p.face_start[f] < 0)
      throw MeshError(src + ": face_start is not non-decreasing at face " + std::to_string(f));
  if (p.face_start.back() < 0 || static_cast<size_t>(p.face_start.back()) > p.face_index.size())
    throw MeshError(src + ": face_start ends at " + std::to_string(p.face_start.back()) + ", past face_index (" +
                    std::to_string(p.face_index.size()) + " entries)");
}
}  // namespace

TriMesh to_trimesh(const PolyMesh& p) {
  check_csr(p);
  const int nf = p.num_faces();
  int bad = 0, first_bad = -1;
  for (int f = 0; f < nf; ++f)
    if (p.face_size(f) != 3) {
      if (first_bad < 0) first_bad = f;
      ++bad;
    }
  const std::string src = p.source.empty() ? std::string("mesh") : p.source;
  if (bad > 0) {
    throw MeshError(src + ": expected a triangle mesh, found face " + std::to_string(first_bad) + " with " +
                    std::to_string(p.face_size(first_bad)) + " vertices (" + std::to_string(bad) + " of " +
                    std::to_string(nf) + " faces are not triangles; triangulate_polygons() fan-splits them)");
  }
  TriMesh m;
  m.V.resize(p.V.rows(), 3);
  detail::advise_huge_pages(m.V.data(), sizeof(double) * static_cast<size_t>(m.V.size()));
  if (m.V.size() > 0) std::memcpy(m.V.data(), p.V.data(), sizeof(double) * static_cast<size_t>(m.V.size()));
  m.F.resize(nf, 3);
  detail::advise_huge_pages(m.F.data(), sizeof(int) * 3 * static_cast<size_t>(nf));
  if (nf > 0) std::memcpy(m.F.data(), p.face_index.data() + p.face_start[0], sizeof(int) * 3 * static_cast<size_t>(nf));
  return m;
}

PolyMesh triangulate_polygons(const PolyMesh& p) {
  check_csr(p);
  PolyMesh out;
  out.V = p.V;
  out.source = p.source;
  const int nf = p.num_faces();
  out.face_start.reserve(static_cast<size_t>(nf) + 1);
  out.face_index.reserve(p.face_index.size());
  for (int f = 0; f < nf; ++f) {
    const int* v = p.face_index.data() + p.face_start[f];
    const int n = p.face_size(f);
    if (n < 3) {  // nothing to split; kept as is
      out.face_index.insert(out.face_index.end(), v, v + n);
      out.face_start.push_back(static_cast<int>(out.face_index.size()));
      continue;
    }
    for (int k = 1; k + 1 < n; ++k) {
      out.face_index.push_back(v[0]);
      out.face_index.push_back(v[k]);
      out.face_index.push_back(v[k + 1]);
      out.face_start.push_back(static_cast<int>(out.face_index.size()));
    }
  }
  return out;
}

TriMesh read_mesh(const std::string& path) { return to_trimesh(read_poly_mesh(path)); }

// --------------------------------------------------------------------------------------- writers

namespace {

void append_double(std::string& s, double x) {
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf, x);  // shortest form that reads back exactly
  s.append(buf, r.ptr);
}
void append_int(std::string& s, long long x) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, r.ptr);
}

void check_faces(const TriMesh& m, const std::string& path) {
  const int nv = m.num_vertices();
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) < 0 || m.F(f, k) >= nv)
        throw MeshError(path + ": cannot write face " + std::to_string(f) + ": vertex index " +
                        std::to_string(m.F(f, k)) + " outside 0.." + std::to_string(nv - 1));
}

template <class T>
void put_le(std::string& s, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (!host_little_endian()) std::reverse(b, b + sizeof(T));
  s.append(reinterpret_cast<const char*>(b), sizeof(T));
}

}  // namespace

void write_binary_file_atomic(const std::string& path, const std::string& bytes) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw IOError(path + ": cannot write: folder '" + parent.string() + "' does not exist");
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw IOError(tmp + ": cannot open for writing (" + std::strerror(errno) + ")");
  const size_t n = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), f);
  const bool write_ok = n == bytes.size() && std::fflush(f) == 0;
  const int err = errno;
  const bool close_ok = std::fclose(f) == 0;
  if (!write_ok || !close_ok) {
    std::remove(tmp.c_str());
    throw IOError(tmp + ": write failed (" + std::strerror(write_ok ? errno : err) + ")");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int rerr = errno;
    std::remove(tmp.c_str());
    throw IOError(path + ": cannot rename '" + tmp + "' to it (" + std::strerror(rerr) + ")");
  }
}

void write_text_file_atomic(const std::string& path, const std::string& content) {
  write_binary_file_atomic(path, content);
}

void write_obj(const std::string& path, const TriMesh& m, const RowMat2d* uv, const RowMat3i* uv_index) {
  check_faces(m, path);
  const RowMat3i* ti = uv_index;
  if (uv) {
    if (!ti) {
      if (uv->rows() != m.V.rows())
        throw InputError("write_obj: uv has " + std::to_string(uv->rows()) + " rows; without uv_index it must have one per vertex (" +
                         std::to_string(m.V.rows()) + ")");
      ti = &m.F;
    }
    if (ti->rows() != m.F.rows())
      throw InputError("write_obj: uv_index has " + std::to_string(ti->rows()) + " rows, the mesh has " +
                       std::to_string(m.F.rows()) + " faces");
    for (Eigen::Index f = 0; f < ti->rows(); ++f)
      for (int k = 0; k < 3; ++k)
        if ((*ti)(f, k) < 0 || (*ti)(f, k) >= uv->rows())
          throw InputError("write_obj: uv_index(" + std::to_string(f) + "," + std::to_string(k) + ") = " +
                           std::to_string((*ti)(f, k)) + " is outside 0.." + std::to_string(uv->rows() - 1));
  }
  std::string s;
  s.reserve(static_cast<size_t>(m.V.rows()) * 40 + static_cast<size_t>(m.F.rows()) * 24 +
            (uv ? static_cast<size_t>(uv->rows()) * 30 + static_cast<size_t>(m.F.rows()) * 24 : 0));
  detail::advise_huge_pages(s.data(), s.capacity());
  s += "# orbifold\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    s += "v ";
    append_double(s, m.V(i, 0));
    s += ' ';
    append_double(s, m.V(i, 1));
    s += ' ';
    append_double(s, m.V(i, 2));
    s += '\n';
  }
  if (uv)
    for (Eigen::Index i = 0; i < uv->rows(); ++i) {
      s += "vt ";
      append_double(s, (*uv)(i, 0));
      s += ' ';
      append_double(s, (*uv)(i, 1));
      s += '\n';
    }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    s += 'f';
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      append_int(s, m.F(f, k) + 1LL);
      if (uv) {
        s += '/';
        append_int(s, (*ti)(f, k) + 1LL);
      }
    }
    s += '\n';
  }
  write_text_file_atomic(path, s);
}

/// The vertex lines "x y z" and face lines "3 a b c" shared by OFF and ascii PLY.
namespace {
void append_ascii_body(std::string& s, const TriMesh& m) {
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    append_double(s, m.V(i, 0));
    s += ' ';
    append_double(s, m.V(i, 1));
    s += ' ';
    append_double(s, m.V(i, 2));
    s += '\n';
  }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    s += '3';
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      append_int(s, m.F(f, k));
    }
    s += '\n';
  }
}
}  // namespace

void write_off(const std::string& path, const TriMesh& m) {
  check_faces(m, path);
  std::string s;
  s.reserve(static_cast<size_t>(m.V.rows()) * 40 + static_cast<size_t>(m.F.rows()) * 24 + 32);
  detail::advise_huge_pages(s.data(), s.capacity());
  s += "OFF\n";
  append_int(s, m.V.rows());
  s += ' ';
  append_int(s, m.F.rows());
  s += " 0\n";
  append_ascii_body(s, m);
  write_text_file_atomic(path, s);
}

void write_ply(const std::string& path, const TriMesh& m, bool binary) {
  check_faces(m, path);
  std::string s;
  s += "ply\nformat ";
  s += binary ? "binary_little_endian" : "ascii";
  s += " 1.0\ncomment orbifold\nelement vertex ";
  append_int(s, m.V.rows());
  s += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  append_int(s, m.F.rows());
  s += "\nproperty list uchar int vertex_indices\nend_header\n";
  if (binary) {
    s.reserve(s.size() + static_cast<size_t>(m.V.rows()) * 24 + static_cast<size_t>(m.F.rows()) * 13);
    detail::advise_huge_pages(s.data(), s.capacity());
    for (Eigen::Index i = 0; i < m.V.rows(); ++i)
      for (int k = 0; k < 3; ++k) put_le<double>(s, m.V(i, k));
    for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
      put_le<std::uint8_t>(s, 3);
      for (int k = 0; k < 3; ++k) put_le<std::int32_t>(s, m.F(f, k));
    }
  } else {
    s.reserve(s.size() + static_cast<size_t>(m.V.rows()) * 40 + static_cast<size_t>(m.F.rows()) * 24);
    detail::advise_huge_pages(s.data(), s.capacity());
    append_ascii_body(s, m);
  }
  write_binary_file_atomic(path, s);
}

void write_mesh(const std::string& path, const TriMesh& m) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return write_obj(path, m);
  if (ext == ".off") return write_off(path, m);
  if (ext == ".ply") return write_ply(path, m, true);
  throw IOError(path + ": expected a mesh file extension (.obj, .off, .ply), found '" + ext + "'");
}

}  // namespace orb

// PLY (ascii, binary little and big endian): header parser, element layout, body reader, writer.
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
#include "io_common.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"

namespace orb {

using namespace io_detail;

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
  /// A value of type t as a double; with `integral`, floating-point types are refused (rejected at
  /// header time already, so this is a bug guard).
  double number(PlyType t, const What& w, bool integral) {
    need(ply_size(t), w);
    switch (t) {
      case PlyType::I8: return raw<std::int8_t>();
      case PlyType::U8: return raw<std::uint8_t>();
      case PlyType::I16: return raw<std::int16_t>();
      case PlyType::U16: return raw<std::uint16_t>();
      case PlyType::I32: return raw<std::int32_t>();
      case PlyType::U32: return raw<std::uint32_t>();
      case PlyType::F32: if (!integral) return raw<float>(); break;
      case PlyType::F64: if (!integral) return raw<double>(); break;
    }
    fail_at(pos, w.str(), "a floating-point type");
    return 0;
  }
  double real(PlyType t, const What& w) { return number(t, w, false); }
  long long integer(PlyType t, const What& w) { return static_cast<long long>(number(t, w, true)); }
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

PolyMesh read_ply(const std::string& path) { return read_ply_buffer(read_whole_file(path).view(), path); }

namespace {

template <class T>
void put_le(std::string& s, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (!host_little_endian()) std::reverse(b, b + sizeof(T));
  s.append(reinterpret_cast<const char*>(b), sizeof(T));
}

}  // namespace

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

}  // namespace orb

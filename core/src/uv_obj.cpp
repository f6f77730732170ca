// OBJ reader for UV layouts (v, vt, f v/vt[/vn]); the mesh readers in io_obj.cpp ignore vt. One
// buffer, two passes (count the statements, then parse into storage of the final size), numbers
// by the mesh readers' from_chars scanners (io_common.h).
#include "orbifold/core/uv_obj.h"
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "huge_pages.h"
#include "io_common.h"
#include "orbifold/core/errors.h"

namespace orb {

using namespace io_detail;

namespace {

std::string quoted(std::string_view t) {
  return "'" + (t.size() > 32 ? std::string(t.substr(0, 32)) + "..." : std::string(t)) + "'";
}

/// An index i (1-based, or negative relative) into `count` items as 0-based; -1 if out of range.
inline long long resolve(long long i, long long count) {
  const long long idx = i > 0 ? i - 1 : count + i;
  return i == 0 || idx < 0 || idx >= count ? -1 : idx;
}

/// One line of the file [p, end) with its line number for messages; a '#' ends it (the text
/// after it is a comment).
struct Line {
  const std::string* name;
  long long no;
  const char* p;
  const char* end;

  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw IOError(*name + ":" + std::to_string(no) + ": expected " + expected + ", found " + found);
  }
  bool token_ends(const char* q) const { return q >= end || is_space(*q) || *q == '#'; }
  /// Skips white space; at a '#' the line ends there.
  void skip_ws() {
    while (p < end && is_space(*p)) ++p;
    if (p < end && *p == '#') end = p;
  }
  /// The next whitespace-separated token (empty at the end of the line).
  std::string_view token() {
    skip_ws();
    const char* b = p;
    while (!token_ends(p)) ++p;
    return {b, static_cast<size_t>(p - b)};
  }
  /// A finite number token; `what` names it in the message.
  double number(const char* what) {
    skip_ws();
    const char* b = p;
    double x = 0;
    const char* after = p < end ? scan_real(p, end, x) : nullptr;
    if (after && token_ends(after)) {
      p = after;
    } else {  // end of line, a malformed token, or what from_chars does not read (hexadecimal): strtod
      const std::string_view t = token();
      if (t.empty()) fail(what, "end of line");
      const std::string s(t);
      char* se = nullptr;
      x = std::strtod(s.c_str(), &se);
      if (se == s.c_str() || *se != '\0') fail(what, quoted(t));
    }
    if (!std::isfinite(x)) fail(std::string("a finite ") + what, quoted({b, static_cast<size_t>(p - b)}));
    return x;
  }
  /// A 1-based (or negative relative) index token into `count` items; returns 0-based.
  int index(std::string_view t, long long count, const char* what) const {
    const char* b = t.data();
    const char* e = b + t.size();
    if (b < e && *b == '+' && b + 1 < e && b[1] != '-' && b[1] != '+') ++b;  // strtoll's optional '+'
    long long i = 0;
    const auto r = std::from_chars(b, e, i);
    if (t.empty() || r.ec != std::errc() || r.ptr != e) fail(std::string("a ") + what + " index", quoted(t));
    const long long idx = resolve(i, count);
    if (idx < 0)
      fail(std::string("a ") + what + " index in 1.." + std::to_string(count) + " (or -" + std::to_string(count) +
               "..-1)",
           quoted(t) + " (" + std::to_string(count) + " " + what + " lines so far)");
    return static_cast<int>(idx);
  }
};

enum class Statement { Other, V, Vt, F };

/// The statement of the line [p, eol) (its first token, up to a '#': the rest is a comment) and
/// where it ends.
inline Statement statement(const char* p, const char* eol, const char** kw_end) {
  std::string_view kw = obj_keyword(p, eol);
  // (an empty keyword may have no data pointer: memchr must not see it)
  if (const void* hash = kw.empty() ? nullptr : std::memchr(kw.data(), '#', kw.size()))
    kw = kw.substr(0, static_cast<size_t>(static_cast<const char*>(hash) - kw.data()));
  *kw_end = kw.data() + kw.size();
  if (kw.size() == 1) return kw[0] == 'v' ? Statement::V : kw[0] == 'f' ? Statement::F : Statement::Other;
  return kw.size() == 2 && kw[0] == 'v' && kw[1] == 't' ? Statement::Vt : Statement::Other;
}

/// The common face line "f v/vt[/vn] v/vt[/vn] v/vt[/vn]" with indices in range, read in one
/// pass into v[3], t[3]; false for anything else (the exact reading then judges the line).
inline bool simple_face(Line& l, long long nv, long long nt, int v[3], int t[3]) {
  for (int k = 0; k < 3; ++k) {
    l.skip_ws();
    long long i = 0, j = 0;
    auto r = std::from_chars(l.p, l.end, i);
    if (r.ec != std::errc() || r.ptr >= l.end || *r.ptr != '/') return false;
    r = std::from_chars(r.ptr + 1, l.end, j);
    if (r.ec != std::errc()) return false;
    const char* q = r.ptr;
    if (q < l.end && *q == '/')
      while (!l.token_ends(++q)) {}  // the normal index is not needed (nor read)
    else if (!l.token_ends(q))
      return false;
    const long long iv = resolve(i, nv), it = resolve(j, nt);
    if (iv < 0 || it < 0) return false;
    v[k] = static_cast<int>(iv);
    t[k] = static_cast<int>(it);
    l.p = q;
  }
  l.skip_ws();
  return l.p >= l.end;
}

template <class M>
void resize_huge(M& m, Eigen::Index rows) {
  m.resize(rows, m.cols());
  detail::advise_huge_pages(m.data(), static_cast<size_t>(m.size()) * sizeof(typename M::Scalar));
}

}  // namespace

UvObj read_uv_obj_buffer(std::string_view bytes, const std::string& name) {
  check_text(bytes, name);
  const char* p = bytes.data();
  const char* const end = p + bytes.size();
  if (end - p >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;  // UTF-8 byte order mark
  // First pass: count the statements so that the matrices are allocated once, at their final
  // size (every v, vt and f line below either fills its row or throws).
  Eigen::Index count_v = 0, count_vt = 0, count_f = 0;
  for (const char* q = p; q < end;) {
    const char* eol = static_cast<const char*>(std::memchr(q, '\n', static_cast<size_t>(end - q)));
    if (!eol) eol = end;
    const char* kw_end;
    switch (statement(q, eol, &kw_end)) {
      case Statement::V: ++count_v; break;
      case Statement::Vt: ++count_vt; break;
      case Statement::F: ++count_f; break;
      case Statement::Other: break;
    }
    q = eol < end ? eol + 1 : end;
  }
  UvObj o;
  o.source = name;
  resize_huge(o.V, count_v);
  resize_huge(o.uv, count_vt);
  resize_huge(o.F, count_f);
  resize_huge(o.Fuv, count_f);
  Eigen::Index nv = 0, nt = 0, faces = 0;
  long long line = 0, bare_line = 0;  // a corner without vt before any vt line: judged at the end
  std::string bare_corner;
  while (p < end) {
    ++line;
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    if (!eol) eol = end;
    const char* kw_end;
    const Statement s = statement(p, eol, &kw_end);
    Line l{&name, line, kw_end, eol};
    p = eol < end ? eol + 1 : end;
    if (s == Statement::V) {
      ORB_ASSERT(nv < count_v, "read_uv_obj: more v lines than counted");
      o.V(nv, 0) = l.number("x coordinate");
      o.V(nv, 1) = l.number("y coordinate");
      o.V(nv, 2) = l.number("z coordinate");
      ++nv;
    } else if (s == Statement::Vt) {
      ORB_ASSERT(nt < count_vt, "read_uv_obj: more vt lines than counted");
      o.uv(nt, 0) = l.number("u coordinate");
      o.uv(nt, 1) = l.number("v coordinate");
      ++nt;
    } else if (s == Statement::F) {
      ORB_ASSERT(faces < count_f, "read_uv_obj: more f lines than counted");
      int fv[3], ft[3];
      const Line start = l;
      if (simple_face(l, nv, nt, fv, ft)) {
        for (int k = 0; k < 3; ++k) o.F(faces, k) = fv[k], o.Fuv(faces, k) = ft[k];
        ++faces;
        continue;
      }
      l = start;
      std::string_view corners[3];
      int n = 0;
      for (std::string_view t = l.token(); !t.empty(); t = l.token()) {
        if (n < 3) corners[n] = t;
        ++n;
      }
      if (n != 3) l.fail("a triangle (3 corners)", "a face with " + std::to_string(n) + " corners");
      const Eigen::Index f = faces++;
      for (int k = 0; k < 3; ++k) {
        const std::string_view c = corners[k];
        const size_t s1 = c.find('/');
        if (s1 == std::string_view::npos || s1 + 1 >= c.size() || c[s1 + 1] == '/') {
          if (nt) l.fail("a corner with a texture index (v/vt or v/vt/vn)", quoted(c));
          if (!bare_line) bare_line = line, bare_corner = std::string(c);
          break;
        }
        const size_t s2 = c.find('/', s1 + 1);
        o.F(f, k) = l.index(c.substr(0, s1), nv, "v");
        o.Fuv(f, k) = l.index(c.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1),
                              nt, "vt");
      }
    }
    // vn, vp, g, o, s, usemtl, mtllib, l, ...: not needed for a layout.
  }
  if (nt == 0)
    throw IOError(name + ": no vt lines (" + std::to_string(nv) + " v lines, " + std::to_string(faces) +
                  " faces): not a UV layout; expected vt lines and faces f v/vt");
  if (bare_line)
    Line{&name, bare_line, nullptr, nullptr}.fail("a corner with a texture index (v/vt or v/vt/vn)", quoted(bare_corner));
  if (faces == 0) throw IOError(name + ": no faces (expected f v/vt v/vt v/vt lines)");
  ORB_ASSERT(nv == count_v && nt == count_vt && faces == count_f,
             "read_uv_obj: statement counts changed between passes");
  return o;
}

UvObj read_uv_obj(const std::string& path) { return read_uv_obj_buffer(read_whole_file(path).view(), path); }

}  // namespace orb

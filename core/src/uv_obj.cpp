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

/// One line of the file: the text before its first '#', with the line number for messages.
struct Line {
  const std::string* name;
  long long no;
  const char* p;
  const char* end;

  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw IOError(*name + ":" + std::to_string(no) + ": expected " + expected + ", found " + found);
  }
  /// The next whitespace-separated token (empty at the end of the line).
  std::string_view token() {
    while (p < end && is_space(*p)) ++p;
    const char* b = p;
    while (p < end && !is_space(*p)) ++p;
    return {b, static_cast<size_t>(p - b)};
  }
  /// A finite number token; `what` names it in the message.
  double number(const char* what) {
    const std::string_view t = token();
    if (t.empty()) fail(what, "end of line");
    const char* e = t.data() + t.size();
    double x = 0;
    const char* after = scan_real(t.data(), e, x);
    if (after != e) {  // what from_chars does not read (hexadecimal floats): strtod, as before
      const std::string s(t);
      char* se = nullptr;
      x = std::strtod(s.c_str(), &se);
      if (se == s.c_str() || *se != '\0') fail(what, quoted(t));
    }
    if (!std::isfinite(x)) fail(std::string("a finite ") + what, quoted(t));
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
    const long long idx = i > 0 ? i - 1 : count + i;
    if (i == 0 || idx < 0 || idx >= count)
      fail(std::string("a ") + what + " index in 1.." + std::to_string(count) + " (or -" + std::to_string(count) +
               "..-1)",
           quoted(t) + " (" + std::to_string(count) + " " + what + " lines so far)");
    return static_cast<int>(idx);
  }
};

enum class Statement { Other, V, Vt, F };

/// The statement of the line [p, eol) (text after a '#' is a comment) and where it ends.
inline Statement statement(const char* p, const char* eol, const char** text_end, const char** kw_end) {
  const void* hash = std::memchr(p, '#', static_cast<size_t>(eol - p));
  *text_end = hash ? static_cast<const char*>(hash) : eol;
  const std::string_view kw = obj_keyword(p, *text_end);
  *kw_end = kw.data() + kw.size();
  if (kw.size() == 1) return kw[0] == 'v' ? Statement::V : kw[0] == 'f' ? Statement::F : Statement::Other;
  return kw.size() == 2 && kw[0] == 'v' && kw[1] == 't' ? Statement::Vt : Statement::Other;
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
    const char *text_end, *kw_end;
    switch (statement(q, eol, &text_end, &kw_end)) {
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
    const char *text_end, *kw_end;
    const Statement s = statement(p, eol, &text_end, &kw_end);
    Line l{&name, line, kw_end, text_end};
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
      std::string_view corners[3];
      int n = 0;
      for (std::string_view t = l.token(); !t.empty(); t = l.token()) {
        if (n < 3) corners[n] = t;
        ++n;
      }
      if (n != 3) l.fail("a triangle (3 corners)", "a face with " + std::to_string(n) + " corners");
      ORB_ASSERT(faces < count_f, "read_uv_obj: more f lines than counted");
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
  if (bare_line) Line{&name, bare_line, nullptr, nullptr}.fail("a corner with a texture index (v/vt or v/vt/vn)", quoted(bare_corner));
  if (faces == 0) throw IOError(name + ": no faces (expected f v/vt v/vt v/vt lines)");
  ORB_ASSERT(nv == count_v && nt == count_vt && faces == count_f, "read_uv_obj: statement counts changed between passes");
  return o;
}

UvObj read_uv_obj(const std::string& path) { return read_uv_obj_buffer(read_whole_file(path).view(), path); }

}  // namespace orb

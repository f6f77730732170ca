// OBJ reader for UV layouts (v, vt, f v/vt[/vn]); the mesh readers in io.cpp ignore vt.
#include "orbifold/core/uv_obj.h"
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>
#include "orbifold/core/errors.h"

namespace orb {

namespace {

std::string quoted(const std::string& t) { return "'" + (t.size() > 32 ? t.substr(0, 32) + "..." : t) + "'"; }

struct Line {
  const std::string* name;
  long long no;
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw IOError(*name + ":" + std::to_string(no) + ": expected " + expected + ", found " + found);
  }
};

double number(std::istringstream& in, const Line& l, const char* what) {
  std::string tok;
  if (!(in >> tok)) l.fail(what, "end of line");
  const char* s = tok.c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s, &end);
  if (end == s || *end != '\0') l.fail(what, quoted(tok));
  if (!std::isfinite(x)) l.fail(std::string("a finite ") + what, quoted(tok));
  return x;
}

/// A 1-based (or negative relative) index into `count` items; returns 0-based.
int index_of(const std::string& tok, long long count, const Line& l, const char* what) {
  char* end = nullptr;
  errno = 0;
  const long long i = std::strtoll(tok.c_str(), &end, 10);
  if (tok.empty() || *end != '\0' || errno) l.fail(std::string("a ") + what + " index", quoted(tok));
  const long long idx = i > 0 ? i - 1 : count + i;
  if (i == 0 || idx < 0 || idx >= count)
    l.fail(std::string("a ") + what + " index in 1.." + std::to_string(count) + " (or -" + std::to_string(count) +
               "..-1)",
           quoted(tok) + " (" + std::to_string(count) + " " + what + " lines so far)");
  return static_cast<int>(idx);
}

}  // namespace

UvObj read_uv_obj_buffer(std::string_view bytes, const std::string& name) {
  std::vector<double> xyz, st;
  std::vector<int> fv, ft;
  std::istringstream file{std::string(bytes)};
  std::string text;
  Line l{&name, 0};
  long long faces = 0, bare_line = 0;  // a corner without vt before any vt line: judged at the end
  std::string bare_corner;
  while (std::getline(file, text)) {
    ++l.no;
    const size_t hash = text.find('#');
    if (hash != std::string::npos) text.resize(hash);
    std::istringstream in(text);
    std::string kw;
    if (!(in >> kw)) continue;
    if (kw == "v") {
      for (const char* c : {"x coordinate", "y coordinate", "z coordinate"}) xyz.push_back(number(in, l, c));
    } else if (kw == "vt") {
      st.push_back(number(in, l, "u coordinate"));
      st.push_back(number(in, l, "v coordinate"));
    } else if (kw == "f") {
      std::vector<std::string> corners;
      for (std::string c; in >> c;) corners.push_back(c);
      if (corners.size() != 3)
        l.fail("a triangle (3 corners)", "a face with " + std::to_string(corners.size()) + " corners");
      ++faces;
      for (const auto& c : corners) {
        const size_t s1 = c.find('/');
        if (s1 == std::string::npos || s1 + 1 >= c.size() || c[s1 + 1] == '/') {
          if (!st.empty()) l.fail("a corner with a texture index (v/vt or v/vt/vn)", quoted(c));
          if (!bare_line) bare_line = l.no, bare_corner = c;
          break;
        }
        const size_t s2 = c.find('/', s1 + 1);
        fv.push_back(index_of(c.substr(0, s1), static_cast<long long>(xyz.size() / 3), l, "v"));
        ft.push_back(index_of(c.substr(s1 + 1, s2 == std::string::npos ? std::string::npos : s2 - s1 - 1),
                              static_cast<long long>(st.size() / 2), l, "vt"));
      }
    }
    // vn, vp, g, o, s, usemtl, mtllib, l, ...: not needed for a layout.
  }
  if (st.empty())
    throw IOError(name + ": no vt lines (" + std::to_string(xyz.size() / 3) + " v lines, " + std::to_string(faces) +
                  " faces): not a UV layout; expected vt lines and faces f v/vt");
  if (bare_line) Line{&name, bare_line}.fail("a corner with a texture index (v/vt or v/vt/vn)", quoted(bare_corner));
  if (fv.empty()) throw IOError(name + ": no faces (expected f v/vt v/vt v/vt lines)");
  UvObj o;
  o.source = name;
  o.V = Eigen::Map<const RowMat3d>(xyz.data(), static_cast<Eigen::Index>(xyz.size() / 3), 3);
  o.uv = Eigen::Map<const RowMat2d>(st.data(), static_cast<Eigen::Index>(st.size() / 2), 2);
  o.F = Eigen::Map<const RowMat3i>(fv.data(), static_cast<Eigen::Index>(fv.size() / 3), 3);
  o.Fuv = Eigen::Map<const RowMat3i>(ft.data(), static_cast<Eigen::Index>(ft.size() / 3), 3);
  return o;
}

UvObj read_uv_obj(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw IOError(path + ": cannot open for reading");
  std::ostringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw IOError(path + ": read error");
  return read_uv_obj_buffer(ss.str(), path);
}

}  // namespace orb

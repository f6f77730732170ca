// OFF: reader (header, counts, vertex and face lines, '#' comments) and writer.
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

PolyMesh read_off(const std::string& path) { return read_off_buffer(read_whole_file(path).view(), path); }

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

}  // namespace orb

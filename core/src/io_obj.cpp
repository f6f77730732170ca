// Wavefront OBJ: reader (v and f statements; vt/vn indices and other statements ignored) and
// writer (positions, optional per-corner UVs).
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

PolyMesh read_obj(const std::string& path) { return read_obj_buffer(read_whole_file(path).view(), path); }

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
  // Formatted in a reused 1 MB buffer, written piece by piece (no string of the whole file).
  AtomicFileWriter out(path);
  std::string s;
  s.reserve(AtomicFileWriter::kChunk + 256);
  s += "# orbifold\n";
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) {
    append_numbers_line(s, "v ", m.V.row(i).data(), 3);
    out.write_if_full(s);
  }
  if (uv)
    for (Eigen::Index i = 0; i < uv->rows(); ++i) {
      append_numbers_line(s, "vt ", uv->row(i).data(), 2);
      out.write_if_full(s);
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
    out.write_if_full(s);
  }
  out.write(s);
  out.commit();
}


}  // namespace orb

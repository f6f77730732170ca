// Wavefront OBJ: reader (v and f statements; vt/vn indices and other statements ignored) and
// writer (positions, optional per-corner UVs).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <system_error>
#include <thread>
#include <vector>

#include "huge_pages.h"
#include "io_common.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"

namespace orb {

using namespace io_detail;

namespace {

/// One piece [begin, end) of an OBJ file (whole lines), read on its own thread: its counts from
/// the first pass, then its vertices (into the shared coordinates at its offset) and faces (CSR,
/// offsets local to the piece). Everything that depends on what came before (line numbers,
/// relative indices, the vertex count) comes from the pieces before it.
struct ObjPiece {
  const char* begin = nullptr;
  const char* end = nullptr;
  long long lines = 0, count_v = 0, count_f = 0;  // first pass
  long long first_line = 0, v_before = 0;        // from the pieces before
  std::vector<int> fstart, fidx;                 // CSR from 0, offsets local to the piece
  long long max_index = -1, max_index_line = 0;  // positive references are checked at the end
  std::exception_ptr error;

  void count() {
    for (const char* q = begin; q < end;) {
      const char* eol = static_cast<const char*>(std::memchr(q, '\n', static_cast<size_t>(end - q)));
      if (!eol) eol = end;
      const std::string_view kw = obj_keyword(q, eol);
      if (kw.size() == 1) {
        count_v += kw[0] == 'v';
        count_f += kw[0] == 'f';
      }
      ++lines;
      q = eol < end ? eol + 1 : end;
    }
  }

  /// Parses the piece; xyz has room for this piece's vertices at 3 v_before. The face arrays are
  /// reserved for `faces` faces (the first piece: the whole file's, as it becomes the mesh's).
  void parse(double* xyz, long long faces, const std::string& name) {
    detail::reserve_huge(fstart, static_cast<size_t>(faces) + 1);
    detail::reserve_huge(fidx, 3 * static_cast<size_t>(faces));  // grows (once) for polygons
    fstart.push_back(0);
    long long line = first_line - 1;
    long long nv = v_before;  // vertices so far, in the whole file
    for (const char* p = begin; p < end;) {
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
        if (nv >= kMaxCount) c.fail("fewer vertices");
        double* out = xyz + 3 * nv;
        out[0] = c.number("x coordinate");
        out[1] = c.number("y coordinate");
        out[2] = c.number("z coordinate");
        ++nv;
        // Anything after x y z (w, vertex colours) is ignored.
      } else if (kwlen == 1 && kw[0] == 'f') {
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
        // Only a single piece can reach the limits (several are used for files under 2 GB only).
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
  }
};

/// Runs fn(i) for i in [0, n) on n threads (the calling thread takes i = 0).
template <class Fn>
void on_threads(int n, Fn&& fn) {
  std::vector<std::thread> threads;
  for (int i = 1; i < n; ++i) threads.emplace_back([&fn, i] { fn(i); });
  fn(0);
  for (auto& t : threads) t.join();
}

}  // namespace

PolyMesh read_obj_buffer(std::string_view bytes, const std::string& name) {
  // One piece: two (2 threads) measured slower on this project's 2-core VM, 0.11-0.13 s of CPU
  // against 0.085 for the 70 MB 655K OBJ under load 4, the second thread's page faults contending.
  return read_obj_buffer(bytes, name, 1);
}

PolyMesh read_obj_buffer(std::string_view bytes, const std::string& name, int pieces) {
  check_text(bytes, name);
  const char* p = bytes.data();
  const char* const end = p + bytes.size();
  if (end - p >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;  // UTF-8 byte order mark
  if (bytes.size() >= (size_t(1) << 31)) pieces = 1;  // the size limits are checked by a single piece
  pieces = std::max(1, std::min(pieces, 16));
  // Split at line starts near equal sizes (a piece may be empty).
  std::vector<ObjPiece> piece(static_cast<size_t>(pieces));
  const char* b = p;
  for (int i = 0; i < pieces; ++i) {
    const char* e = end;
    if (i + 1 < pieces) {
      e = std::max(b, p + (end - p) * (i + 1) / pieces);
      const void* nl = e < end ? std::memchr(e, '\n', static_cast<size_t>(end - e)) : nullptr;
      e = nl ? static_cast<const char*>(nl) + 1 : end;
    }
    piece[static_cast<size_t>(i)].begin = b;
    piece[static_cast<size_t>(i)].end = e;
    b = e;
  }
  // First pass: count v and f lines so that storage is allocated once, at its final size.
  on_threads(pieces, [&](int i) { piece[static_cast<size_t>(i)].count(); });
  long long count_v = 0, count_f = 0, lines = 0;
  for (ObjPiece& q : piece) {
    q.first_line = lines + 1;
    q.v_before = count_v;
    lines += q.lines;
    count_v += q.count_v;
    count_f += q.count_f;
  }
  if (count_v > kMaxCount) pieces = 1;  // the single piece below names the line of the limit
  if (pieces == 1 && piece.size() > 1) {  // merge into one piece
    piece[0].end = piece.back().end;
    piece[0].lines = lines;
    piece[0].count_v = count_v;
    piece[0].count_f = count_f;
    piece.resize(1);
  }
  PolyMesh m;
  m.source = name;
  // Beyond the vertex limit the single piece fails at the line of the first vertex too many.
  const long long rows = std::min(count_v, kMaxCount);
  m.V.resize(static_cast<Eigen::Index>(rows), 3);
  detail::advise_huge_pages(m.V.data(), sizeof(double) * 3 * static_cast<size_t>(rows));
  double* const xyz = m.V.data();
  on_threads(static_cast<int>(piece.size()), [&](int i) {
    ObjPiece& q = piece[static_cast<size_t>(i)];
    try {
      q.parse(xyz, i == 0 ? count_f : q.count_f, name);
    } catch (...) {
      q.error = std::current_exception();
    }
  });
  for (const ObjPiece& q : piece)  // the first error in the file is the one a single reader meets
    if (q.error) std::rethrow_exception(q.error);
  long long max_index = -1, max_index_line = 0;
  for (const ObjPiece& q : piece)
    if (q.max_index > max_index) {  // strictly greater: the first line with the largest index
      max_index = q.max_index;
      max_index_line = q.max_index_line;
    }
  if (max_index >= count_v)
    throw IOError(name + ":" + std::to_string(max_index_line) + ": expected a vertex index in 1.." +
                  std::to_string(count_v) + ", found " + std::to_string(max_index + 1));
  if (count_f == 0) throw IOError(name + ": expected at least one face, found none");
  // Faces: the first piece's arrays (reserved for every face) become the mesh's; the others are
  // appended, their offsets shifted.
  m.face_start = std::move(piece[0].fstart);
  m.face_index = std::move(piece[0].fidx);
  for (size_t i = 1; i < piece.size(); ++i) {
    const int base = static_cast<int>(m.face_index.size());
    m.face_index.insert(m.face_index.end(), piece[i].fidx.begin(), piece[i].fidx.end());
    for (size_t f = 1; f < piece[i].fstart.size(); ++f) m.face_start.push_back(base + piece[i].fstart[f]);
  }
  return m;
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

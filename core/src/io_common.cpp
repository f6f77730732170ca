// Mesh I/O shared by every format: the whole-file buffer, messages, CSR checks, PolyMesh ->
// TriMesh, polygon triangulation, the format dispatch of read_poly_mesh / write_mesh and the
// atomic file writers. The formats are io_obj.cpp, io_off.cpp and io_ply.cpp.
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

namespace io_detail {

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

void check_text(std::string_view bytes, const std::string& name) {
  const void* z = std::memchr(bytes.data(), 0, bytes.size());
  if (!z) return;
  const char* zp = static_cast<const char*>(z);
  long long line = 1 + std::count(bytes.data(), zp, '\n');
  throw IOError(name + ":" + std::to_string(line) + ": expected text, found a NUL byte (binary file?)");
}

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

void check_faces(const TriMesh& m, const std::string& path) {
  const int nv = m.num_vertices();
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) < 0 || m.F(f, k) >= nv)
        throw MeshError(path + ": cannot write face " + std::to_string(f) + ": vertex index " +
                        std::to_string(m.F(f, k)) + " outside 0.." + std::to_string(nv - 1));
}

void append_ascii_body(std::string& s, const TriMesh& m) {
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) append_numbers_line(s, "", m.V.row(i).data(), 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    s += '3';
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      append_int(s, m.F(f, k));
    }
    s += '\n';
  }
}

}  // namespace io_detail

using namespace io_detail;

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

AtomicFileWriter::AtomicFileWriter(const std::string& path) : path_(path), tmp_(path + ".tmp") {
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw IOError(path + ": cannot write: folder '" + parent.string() + "' does not exist");
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw IOError(tmp_ + ": cannot open for writing (" + std::strerror(errno) + ")");
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!f_) return;
  std::fclose(f_);
  std::remove(tmp_.c_str());
}

void AtomicFileWriter::write(const char* data, size_t n) {
  ORB_ASSERT(f_, "AtomicFileWriter: write after commit");
  if (n == 0) return;
  if (std::fwrite(data, 1, n, f_) != n) {
    const int err = errno;
    std::fclose(f_);
    f_ = nullptr;
    std::remove(tmp_.c_str());
    throw IOError(tmp_ + ": write failed (" + std::strerror(err) + ")");
  }
}

void AtomicFileWriter::commit() {
  ORB_ASSERT(f_, "AtomicFileWriter: commit twice");
  const bool flush_ok = std::fflush(f_) == 0;
  const int err = errno;
  const bool close_ok = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!flush_ok || !close_ok) {
    std::remove(tmp_.c_str());
    throw IOError(tmp_ + ": write failed (" + std::strerror(flush_ok ? errno : err) + ")");
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int rerr = errno;
    std::remove(tmp_.c_str());
    throw IOError(path_ + ": cannot rename '" + tmp_ + "' to it (" + std::strerror(rerr) + ")");
  }
}

void write_binary_file_atomic(const std::string& path, const std::string& bytes) {
  AtomicFileWriter out(path);
  out.write(bytes);
  out.commit();
}

void write_text_file_atomic(const std::string& path, const std::string& content) {
  write_binary_file_atomic(path, content);
}

void write_mesh(const std::string& path, const TriMesh& m) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return write_obj(path, m);
  if (ext == ".off") return write_off(path, m);
  if (ext == ".ply") return write_ply(path, m, true);
  throw IOError(path + ": expected a mesh file extension (.obj, .off, .ply), found '" + ext + "'");
}

}  // namespace orb

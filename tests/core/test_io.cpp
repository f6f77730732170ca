// Mesh file readers and writers: every format read and written on small meshes in a temp folder,
// exact round trips, and every malformed-file case giving an IOError that names the file and the
// line (byte offset for binary PLY).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/uv_obj.h"

namespace fs = std::filesystem;

namespace {

/// A fresh folder under the system temp dir, removed at the end of the test.
class IoTest : public ::testing::Test {
protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("orb_test_io_" + std::to_string(rd()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = path(name);
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }
  static std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

/// The message of the IOError thrown by f (test failure if none or another type).
template <class F>
std::string io_error(F&& f) {
  try {
    f();
  } catch (const orb::IOError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected orb::IOError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected orb::IOError, nothing was thrown";
  return {};
}

#define EXPECT_CONTAINS(haystack, needle)                                                            \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos)                                  \
      << "message: \"" << (haystack) << "\"\n does not contain: \"" << (needle) << "\""

std::vector<std::vector<int>> faces_of(const orb::PolyMesh& m) {
  std::vector<std::vector<int>> f;
  for (int i = 0; i < m.num_faces(); ++i)
    f.emplace_back(m.face_index.begin() + m.face_start[i], m.face_index.begin() + m.face_start[i + 1]);
  return f;
}

/// Tetrahedron with awkward coordinates (shortest round-trip forms, tiny and huge magnitudes).
orb::TriMesh awkward_tet() {
  orb::TriMesh m;
  m.V.resize(4, 3);
  m.V << 1.0 / 3.0, -2.0 / 7.0, 3.141592653589793, 1e-300, 5e-324, -1e300, 0.1, 0.2, 0.30000000000000004,
      -123456789.123456789, 6.02214076e23, -0.0;
  m.F.resize(4, 3);
  m.F << 0, 1, 2, 0, 3, 1, 1, 3, 2, 2, 3, 0;
  return m;
}

bool host_le() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

/// Typed binary writer for hand-made PLY files.
struct Bytes {
  std::string s;
  bool little = true;
  template <class T>
  Bytes& put(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (little != host_le()) std::reverse(b, b + sizeof(T));
    s.append(reinterpret_cast<const char*>(b), sizeof(T));
    return *this;
  }
};

/// Binary PLY of a unit square split into two triangles, with extra properties of many types and
/// an extra element with a list, in the given endianness.
std::string square_ply_binary(bool little, bool double_coords) {
  std::string h = std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
                  " 1.0\ncomment made by test_io\n"
                  "element vertex 4\n"
                  "property uchar red\n"
                  "property " + (double_coords ? "double" : "float") + " x\n"
                  "property short s\n"
                  "property " + (double_coords ? "double" : "float") + " y\n"
                  "property list uchar float extra\n"
                  "property " + (double_coords ? "double" : "float") + " z\n"
                  "property uint u\n"
                  "element face 2\n"
                  "property int flags\n"
                  "property list int uint vertex_index\n"
                  "property double quality\n"
                  "element edge 1\n"
                  "property list ushort int ends\n"
                  "property char c\n"
                  "end_header\n";
  Bytes b;
  b.little = little;
  b.s = h;
  const double xyz[4][3] = {{0, 0, 0}, {1, 0, 0.5}, {1, 1, -0.25}, {0, 1, 2}};
  for (int i = 0; i < 4; ++i) {
    b.put<std::uint8_t>(200);
    if (double_coords) b.put<double>(xyz[i][0]); else b.put<float>(static_cast<float>(xyz[i][0]));
    b.put<std::int16_t>(-7);
    if (double_coords) b.put<double>(xyz[i][1]); else b.put<float>(static_cast<float>(xyz[i][1]));
    b.put<std::uint8_t>(2).put<float>(1.5f).put<float>(2.5f);
    if (double_coords) b.put<double>(xyz[i][2]); else b.put<float>(static_cast<float>(xyz[i][2]));
    b.put<std::uint32_t>(0xdeadbeef);
  }
  b.put<std::int32_t>(1).put<std::int32_t>(3).put<std::uint32_t>(0).put<std::uint32_t>(1).put<std::uint32_t>(2);
  b.put<double>(0.5);
  b.put<std::int32_t>(2).put<std::int32_t>(3).put<std::uint32_t>(0).put<std::uint32_t>(2).put<std::uint32_t>(3);
  b.put<double>(0.25);
  b.put<std::uint16_t>(2).put<std::int32_t>(0).put<std::int32_t>(2).put<std::int8_t>(-1);
  return b.s;
}

}  // namespace

// ----------------------------------------------------------------------------------------- OBJ

TEST_F(IoTest, ObjReadsAllFaceFormsNegativeIndicesAndIgnoresOtherLines) {
  const std::string p = write("forms.obj",
                              "# a comment\r\n"
                              "mtllib x.mtl\r\n"
                              "o thing\n"
                              "v 0 0 0\n"
                              "v\t1.5  0 0 # trailing comment\n"
                              "v 0 1 0 0.2 0.3 0.4\n"  // vertex colours ignored
                              "vt 0 0\nvt 1 0\nvt 0 1\n"
                              "vn 0 0 1\n"
                              "v +2 -1e-3 3E2\n"
                              "g group\ns off\nusemtl m\n"
                              "f 1/1/1 2/2/1 3/3/1\n"
                              "f 1//1 3//1 4//1\r\n"
                              "f -4 -2 -1\n"
                              "f 2/1 4/2 3/3 # comment after a face\n"
                              "l 1 2\n"
                              "\n   \n");
  const orb::PolyMesh m = orb::read_obj(p);
  EXPECT_EQ(m.source, p);
  ASSERT_EQ(m.V.rows(), 4);
  EXPECT_EQ(m.V(1, 0), 1.5);
  EXPECT_EQ(m.V(2, 1), 1.0);
  EXPECT_EQ(m.V(3, 0), 2.0);
  EXPECT_EQ(m.V(3, 1), -1e-3);
  EXPECT_EQ(m.V(3, 2), 300.0);
  const std::vector<std::vector<int>> want = {{0, 1, 2}, {0, 2, 3}, {0, 2, 3}, {1, 3, 2}};
  EXPECT_EQ(faces_of(m), want);
}

TEST_F(IoTest, ObjPolygonsToTrimeshAndTriangulate) {
  const std::string p = write("quads.obj",
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nv 3 0.5 0\n"
                              "f 1 2 3\nf 2 5 6 3\nf 5 7 6\n");
  const orb::PolyMesh m = orb::read_poly_mesh(p);
  ASSERT_EQ(m.num_faces(), 3);
  EXPECT_EQ(m.face_size(1), 4);
  try {
    orb::to_trimesh(m);
    ADD_FAILURE() << "to_trimesh accepted a quad";
  } catch (const orb::MeshError& e) {
    EXPECT_CONTAINS(e.what(), "face 1 with 4 vertices");
    EXPECT_CONTAINS(e.what(), "1 of 3 faces");
    EXPECT_CONTAINS(e.what(), "quads.obj");
  }
  const orb::PolyMesh t = orb::triangulate_polygons(m);
  const std::vector<std::vector<int>> want = {{0, 1, 2}, {1, 4, 5}, {1, 5, 2}, {4, 6, 5}};
  EXPECT_EQ(faces_of(t), want);
  const orb::TriMesh tm = orb::to_trimesh(t);
  EXPECT_EQ(tm.num_faces(), 4);
  EXPECT_EQ(tm.F(2, 1), 5);
  EXPECT_EQ(tm.V, m.V);
  // A pentagon fan-splits into three triangles around its first vertex.
  orb::PolyMesh pent;
  pent.V = m.V.topRows(5);
  pent.face_index = {0, 1, 4, 2, 3};
  pent.face_start = {0, 5};
  const std::vector<std::vector<int>> fan = {{0, 1, 4}, {0, 4, 2}, {0, 2, 3}};
  EXPECT_EQ(faces_of(orb::triangulate_polygons(pent)), fan);
}

// ----------------------------------------------------------------------------------------- OFF

TEST_F(IoTest, OffReadsCommentsPolygonsAndVariants) {
  const std::string p = write("cube.off",
                              "# leading comment\n"
                              "OFF\n"
                              "# counts follow\n"
                              "8 6 12\n"
                              "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                              "0 0 1 # a comment after a vertex\n1 0 1\n1 1 1\n\n0 1 1\n"
                              "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7 255 0 0\n");
  const orb::PolyMesh m = orb::read_off(p);
  ASSERT_EQ(m.V.rows(), 8);
  ASSERT_EQ(m.num_faces(), 6);
  EXPECT_EQ(m.V(6, 0), 1.0);
  EXPECT_EQ(m.V(7, 2), 1.0);
  const std::vector<int> last = {3, 0, 4, 7};
  EXPECT_EQ(faces_of(m)[5], last);
  // Counts on the header line; COFF with per-vertex colours.
  const orb::PolyMesh c = orb::read_poly_mesh(
      write("tri.OFF", "COFF 3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n"));
  ASSERT_EQ(c.V.rows(), 3);
  EXPECT_EQ(c.V(1, 0), 1.0);
  EXPECT_EQ(faces_of(c)[0], (std::vector<int>{0, 1, 2}));
}

// ----------------------------------------------------------------------------------------- PLY

TEST_F(IoTest, PlyAsciiWithExtraPropertiesAndElements) {
  const std::string p = write("sq.ply",
                              "ply\r\nformat ascii 1.0\r\ncomment hi\r\nobj_info x\r\n"
                              "element vertex 4\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
                              "property float nx\r\nproperty uchar red\r\n"
                              "element face 2\r\nproperty list uchar int vertex_indices\r\nproperty int tag\r\n"
                              "element material 1\r\nproperty list uchar uchar name\r\n"
                              "end_header\r\n"
                              "0 0 0 1 255\r\n1 0 0.5 1 0\r\n1 1 -0.25 1 0\r\n0 1 2 1 7\r\n"
                              "3 0 1 2 9\r\n3 0 2 3 9\r\n3 65 66 67\r\n");
  const orb::PolyMesh m = orb::read_ply(p);
  ASSERT_EQ(m.V.rows(), 4);
  EXPECT_EQ(m.V(1, 2), 0.5);
  EXPECT_EQ(m.V(3, 2), 2.0);
  const std::vector<std::vector<int>> want = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(faces_of(m), want);
}

TEST_F(IoTest, PlyBinaryBothEndiansFloatAndDouble) {
  const std::vector<std::vector<int>> want = {{0, 1, 2}, {0, 2, 3}};
  for (bool little : {true, false})
    for (bool dbl : {true, false}) {
      SCOPED_TRACE(std::string(little ? "little" : "big") + (dbl ? " double" : " float"));
      const orb::PolyMesh m = orb::read_poly_mesh(write("sq.ply", square_ply_binary(little, dbl)));
      ASSERT_EQ(m.V.rows(), 4);
      EXPECT_EQ(m.V(1, 2), 0.5);
      EXPECT_EQ(m.V(2, 2), -0.25);
      EXPECT_EQ(m.V(3, 1), 1.0);
      EXPECT_EQ(faces_of(m), want);
    }
}

// ----------------------------------------------------------------------------------- round trips

TEST_F(IoTest, RoundTripsAreExact) {
  const orb::TriMesh m = awkward_tet();
  struct Case {
    const char* name;
    void (*write)(const std::string&, const orb::TriMesh&);
  };
  const Case cases[] = {
      {"rt.obj", [](const std::string& p, const orb::TriMesh& t) { orb::write_obj(p, t); }},
      {"rt.off", [](const std::string& p, const orb::TriMesh& t) { orb::write_off(p, t); }},
      {"rt_ascii.ply", [](const std::string& p, const orb::TriMesh& t) { orb::write_ply(p, t, false); }},
      {"rt_binary.ply", [](const std::string& p, const orb::TriMesh& t) { orb::write_ply(p, t, true); }},
      {"rt_mesh.ply", [](const std::string& p, const orb::TriMesh& t) { orb::write_mesh(p, t); }},
      {"rt_mesh.OBJ", [](const std::string& p, const orb::TriMesh& t) { orb::write_mesh(p, t); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string p = path(c.name);
    c.write(p, m);
    EXPECT_FALSE(fs::exists(p + ".tmp"));
    const orb::TriMesh r = orb::read_mesh(p);
    ASSERT_EQ(r.V.rows(), m.V.rows());
    for (int i = 0; i < m.V.rows(); ++i)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(r.V(i, k), m.V(i, k)) << "vertex " << i << " coord " << k;
    EXPECT_EQ(r.F, m.F);
  }
  EXPECT_EQ(slurp(path("rt_mesh.ply")), slurp(path("rt_binary.ply")));
  EXPECT_EQ(slurp(path("rt_binary.ply")).rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
}

TEST_F(IoTest, ObjWithUvWritesVtAndSlashFaces) {
  const orb::TriMesh m = awkward_tet();
  orb::RowMat2d uv(5, 2);
  uv << 0, 0, 1, 0, 0, 1, 0.25, 0.75, 1.0 / 3.0, 2.0 / 3.0;
  orb::RowMat3i ti(4, 3);
  ti << 0, 1, 2, 0, 3, 1, 1, 4, 2, 2, 4, 0;
  const std::string p = path("uv.obj");
  orb::write_obj(p, m, &uv, &ti);
  const std::string text = slurp(p);
  EXPECT_CONTAINS(text, "vt 0.25 0.75\n");
  EXPECT_CONTAINS(text, "f 2/2 4/5 3/3\n");
  const orb::TriMesh r = orb::read_mesh(p);
  EXPECT_EQ(r.F, m.F);
  EXPECT_EQ(r.V, m.V);
  // Per-vertex uv without an index: f v/v.
  orb::RowMat2d uvv = uv.topRows(4);
  orb::write_obj(p, m, &uvv);
  EXPECT_CONTAINS(slurp(p), "f 1/1 2/2 3/3\n");
  EXPECT_THROW(orb::write_obj(p, m, &uv), orb::InputError);  // 5 uvs, no index, 4 vertices
  orb::RowMat3i bad = ti;
  bad(3, 1) = 5;
  EXPECT_THROW(orb::write_obj(p, m, &uv, &bad), orb::InputError);
}

TEST_F(IoTest, WritersFailCleanlyAndAtomically) {
  const orb::TriMesh m = awkward_tet();
  const std::string missing = path("no_such_folder/out.obj");
  const std::string msg = io_error([&] { orb::write_obj(missing, m); });
  EXPECT_CONTAINS(msg, "no_such_folder");
  EXPECT_CONTAINS(msg, "does not exist");
  EXPECT_FALSE(fs::exists(missing));
  EXPECT_FALSE(fs::exists(missing + ".tmp"));
  for (auto* w : {+[](const std::string& p, const orb::TriMesh& t) { orb::write_off(p, t); },
                  +[](const std::string& p, const orb::TriMesh& t) { orb::write_ply(p, t, true); },
                  +[](const std::string& p, const orb::TriMesh& t) { orb::write_ply(p, t, false); }})
    EXPECT_THROW(w(path("no_such_folder/x.off"), m), orb::IOError);
  EXPECT_THROW(orb::write_text_file_atomic(path("nope/a.txt"), "x"), orb::IOError);
  // The final name is a folder: the rename fails, the temp file is removed.
  fs::create_directories(path("occupied.obj"));
  EXPECT_THROW(orb::write_obj(path("occupied.obj"), m), orb::IOError);
  EXPECT_FALSE(fs::exists(path("occupied.obj.tmp")));
  // Overwriting an existing file replaces it completely.
  orb::write_text_file_atomic(path("a.txt"), std::string(1000, 'x'));
  orb::write_text_file_atomic(path("a.txt"), "short");
  EXPECT_EQ(slurp(path("a.txt")), "short");
  orb::write_binary_file_atomic(path("b.bin"), std::string("a\0b", 3));
  EXPECT_EQ(slurp(path("b.bin")), std::string("a\0b", 3));
  // Unknown extensions and out-of-range faces.
  EXPECT_CONTAINS(io_error([&] { orb::write_mesh(path("x.stl"), m); }), "x.stl");
  orb::TriMesh bad = m;
  bad.F(1, 2) = 4;
  EXPECT_THROW(orb::write_off(path("bad.off"), bad), orb::MeshError);
  EXPECT_FALSE(fs::exists(path("bad.off")));
}

TEST_F(IoTest, ObjWrittenInPiecesRoundTripsAndAnAbandonedWriterLeavesNothing) {
  // A mesh whose OBJ is several 1 MB pieces: the pieces join into the exact file (coordinates and
  // UVs read back bit for bit, faces equal).
  const orb::TriMesh m = orb::make_icosphere(6, 0.2, 3);
  orb::RowMat2d uv(m.V.rows(), 2);
  for (int i = 0; i < m.V.rows(); ++i) uv.row(i) << m.V(i, 0) / 3.0, std::exp(m.V(i, 1));
  const std::string p = path("big.obj");
  orb::write_obj(p, m, &uv);
  ASSERT_GT(fs::file_size(p), 4 * orb::AtomicFileWriter::kChunk);
  const orb::TriMesh r = orb::read_mesh(p);
  EXPECT_EQ(r.V, m.V);
  EXPECT_EQ(r.F, m.F);
  const orb::UvObj u = orb::read_uv_obj(p);
  ASSERT_EQ(u.uv.rows(), uv.rows());
  EXPECT_EQ(u.uv, uv);
  // Destroyed before commit (an exception while formatting): the temp file goes, an existing
  // file under the final name stays as it was.
  orb::write_text_file_atomic(path("keep.txt"), "before");
  {
    orb::AtomicFileWriter w(path("keep.txt"));
    w.write(std::string(3 * orb::AtomicFileWriter::kChunk, 'x'));
    EXPECT_TRUE(fs::exists(path("keep.txt.tmp")));
  }
  EXPECT_FALSE(fs::exists(path("keep.txt.tmp")));
  EXPECT_EQ(slurp(path("keep.txt")), "before");
  orb::AtomicFileWriter w(path("keep.txt"));
  std::string piece = "after";
  w.write_if_full(piece, 10);  // below the chunk: kept in the buffer
  EXPECT_EQ(piece, "after");
  w.write(piece);
  w.commit();
  EXPECT_EQ(slurp(path("keep.txt")), "after");
}

TEST_F(IoTest, ReaderFileErrors) {
  EXPECT_CONTAINS(io_error([&] { orb::read_poly_mesh(path("absent.obj")); }), "absent.obj");
  EXPECT_CONTAINS(io_error([&] { orb::read_poly_mesh(write("mesh.xyz", "v 0 0 0\n")); }), "mesh.xyz");
  fs::create_directories(path("dir.obj"));
  EXPECT_CONTAINS(io_error([&] { orb::read_poly_mesh(path("dir.obj")); }), "dir.obj");
}

// ------------------------------------------------------------------------------ malformed files

namespace {
struct Bad {
  const char* name;      // file name (extension picks the reader)
  std::string content;
  const char* where;     // ":<line>:" or "byte offset <n>"
  const char* expected;  // a piece of the "expected ..." text
};
}  // namespace

TEST_F(IoTest, MalformedFilesGiveIOErrorWithFileAndLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // Long enough coordinates that the up-front size check passes and the line checks are reached.
  const std::string off_head = "OFF\n3 1 0\n0.000000 0.000000 0.000000\n1.000000 0.000000 0.000000\n"
                               "0.000000 1.000000 0.000000\n";
  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::vector<Bad> cases = {
      // OBJ
      {"coord.obj", "v 0 0 0\nv 1 abc 0\n", ":2:", "expected y coordinate, found 'abc'"},
      {"few.obj", "v 0 0 0\nv 1 0\n", ":2:", "z coordinate, found end of line"},
      {"nan.obj", tri + "v nan 0 0\nf 1 2 3\n", ":4:", "finite x coordinate, found 'nan'"},
      {"inf.obj", tri + "v 0 -inf 0\nf 1 2 3\n", ":4:", "finite y coordinate"},
      {"huge.obj", tri + "v 0 0 1e999\nf 1 2 3\n", ":4:", "finite z coordinate, found '1e999'"},
      {"trail.obj", "v 0 0 0x\n", ":1:", "z coordinate"},
      {"range.obj", tri + "f 1 2 3\n# x\nf 1 2 9\n", ":6:", "vertex index in 1..3, found 9"},
      {"zero.obj", tri + "f 0 1 2\n", ":4:", "found 0"},
      {"neg.obj", tri + "f -1 -2 -4\n", ":4:", "-3..-1, found -4"},
      {"two.obj", tri + "f 1 2\n", ":4:", "at least 3 vertices, found 2"},
      {"token.obj", tri + "f 1 2 x\n", ":4:", "vertex index"},
      {"slash.obj", tri + "f 1 2 3/a\n", ":4:", "v/vt/vn"},
      {"bigidx.obj", tri + "f 1 2 99999999999999999999\n", ":4:", "vertex index"},
      {"nokw.obj", tri + "123 456\n", ":4:", "an OBJ statement"},
      {"nul.obj", tri + std::string("f 1 2 3\n\0\0\x01garbage", 18), ":5:", "NUL byte"},
      {"empty.obj", "# nothing\n", "empty.obj: expected", "at least one face"},
      // OFF
      {"hdr.off", "HELLO\n3 1 0\n", ":1:", "'OFF' header, found 'HELLO'"},
      {"binary.off", "OFF BINARY\n", ":1:", "binary OFF is not supported"},
      {"counts.off", "OFF\nthree 1 0\n", ":2:", "vertex count"},
      {"absurd.off", "OFF\n1000000000 2000000000 0\n0 0 0\n", ":2:", "counts that fit"},
      {"negcount.off", "OFF\n-3 1 0\n", ":2:", "non-negative counts"},
      {"truncv.off", "OFF\n4 0 0\n0.000000 0.000000 0.000000\n1.000000 0.000000 0.000000\n"
                     "0.000000 1.000000 0.000000\n", ":5:", "vertex 4 of 4, found end of file"},
      {"truncf.off", off_head.substr(0, 4) + "3 2 0\n" + off_head.substr(10) + "3 0 1 2\n", ":6:",
       "face 2 of 2, found end of file"},
      {"cut.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", ":2:", "counts that fit in the 12 remaining bytes"},
      {"size.off", off_head + "2 0 1\n", ":6:", "polygon size >= 3, found '2'"},
      {"bigsize.off", off_head + "300 0 1 2\n", ":6:", "polygon size matching"},
      {"idx.off", off_head + "3 0 1 3\n", ":6:", "vertex index in 0..2, found '3'"},
      {"negidx.off", off_head + "3 0 -1 2\n", ":6:", "vertex index in 0..2, found '-1'"},
      {"nan.off", "OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n", ":4:", "finite y coordinate"},
      {"nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "nofaces.off: expected", "at least one face"},
      {"nul.off", std::string("OFF\n3 1 0\n\0\0\0", 13), ":3:", "NUL byte"},
      // PLY header
      {"magic.ply", "plx\nformat ascii 1.0\nend_header\n", ":1:", "'ply'"},
      {"fmt.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", ":2:", "binary_middle_endian"},
      {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", ":4:", "'end_header', found end of file"},
      {"type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\nend_header\n", ":4:",
       "a PLY type, found 'float128'"},
      {"propfirst.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", ":3:", "'element' before 'property'"},
      {"kw.ply", "ply\nformat ascii 1.0\nbogus line\nend_header\n", ":3:", "PLY header line"},
      {"count.ply", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", ":3:", "element count, found '-3'"},
      {"noxyz.ply",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n", ":3:",
       "properties x, y and z"},
      {"noidx.ply",
       "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list uchar int verts\nend_header\n",
       ":7:", "'vertex_indices'"},
      {"floatidx.ply",
       "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list uchar float vertex_indices\nend_header\n",
       ":7:", "integer vertex index type"},
      {"noformat.ply", "ply\nelement vertex 0\nend_header\n", ":3:", "'format' line"},
      {"noface.ply",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
       "end_header\n0 0 0\n",
       "noface.ply: expected", "element 'face'"},
      // PLY ascii data
      {"absurd_a.ply",
       "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
       ":3:", "fewer vertices, found 4000000000"},
      {"absurd_b.ply",
       "ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
       ":3:", "element count that fits"},
      {"tok.ply", ply_head + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", ":11:", "y coordinate of vertex 1, found 'x'"},
      {"nan.ply", ply_head + "0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n", ":12:", "finite y coordinate of vertex 2"},
      {"trunc.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1", ":13:", "vertex index of face 0, found end of file"},
      {"range.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ":13:", "vertex index in 0..2, found 3"},
      {"neg.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", ":13:", "vertex index >= 0"},
      {"two.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", ":13:", "at least 3 vertices"},
  };
  for (const Bad& b : cases) {
    SCOPED_TRACE(b.name);
    const std::string p = write(b.name, b.content);
    const std::string msg = io_error([&] { orb::read_poly_mesh(p); });
    EXPECT_CONTAINS(msg, p);
    EXPECT_CONTAINS(msg, b.where);
    EXPECT_CONTAINS(msg, b.expected);
  }
}

TEST_F(IoTest, MalformedBinaryPlyGivesByteOffsets) {
  const std::string good = square_ply_binary(true, false);
  const size_t data = good.find("end_header\n") + 11;
  const size_t vsize = 1 + 4 + 2 + 4 + (1 + 8) + 4 + 4;  // one vertex record
  struct Case {
    const char* name;
    std::string bytes;
    std::string where, expected;
  };
  std::vector<Case> cases;
  // Truncated inside the vertex records: fewer bytes than the vertices need, caught before reading.
  cases.push_back({"trunc_v.ply", good.substr(0, data + 30), ":4:", "fits in the 30 bytes of data left"});
  // Truncated inside the index list of face 1 (the up-front check counts only fixed-size fields).
  cases.push_back({"trunc_f.ply", good.substr(0, data + 4 * vsize + 40), "byte offset " + std::to_string(data + 4 * vsize + 40),
                   "vertex index of face 1, found end of file"});
  // NaN coordinate: x of vertex 2 (offset of its x field).
  {
    std::string s = good;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&s[data + 2 * vsize + 1], &nan, 4);
    cases.push_back({"nan.ply", s, "byte offset " + std::to_string(data + 2 * vsize + 1), "finite x coordinate of vertex 2"});
  }
  // Index out of range in face 1 (third index).
  {
    std::string s = good;
    const size_t at = data + 4 * vsize + (4 + 4 + 12 + 8) + 4 + 4 + 8;
    const std::uint32_t big = 77;
    std::memcpy(&s[at], &big, 4);
    cases.push_back({"range.ply", s, "byte offset " + std::to_string(at), "vertex index in 0..3, found 77"});
  }
  // A negative count (int) for the index list of face 0.
  {
    std::string s = good;
    const size_t at = data + 4 * vsize + 4;
    const std::int32_t neg = -5;
    std::memcpy(&s[at], &neg, 4);
    cases.push_back({"negcount.ply", s, "byte offset " + std::to_string(at), "at least 3 vertices (face 0), found -5"});
  }
  // A huge count for the index list of face 0.
  {
    std::string s = good;
    const size_t at = data + 4 * vsize + 4;
    const std::int32_t huge = 2000000000;
    std::memcpy(&s[at], &huge, 4);
    cases.push_back({"hugecount.ply", s, "byte offset " + std::to_string(at), "to fit in the file"});
  }
  // A huge list length in a skipped list property (vertex 0 'extra').
  {
    std::string s = good;
    s[data + 1 + 4 + 2 + 4] = static_cast<char>(250);
    cases.push_back({"skiplist.ply", s, "byte offset", ""});
  }
  // Absurd element counts for the bytes that follow the header.
  {
    std::string s = good;
    s.replace(s.find("element vertex 4"), 16, "element vertex 400000000");
    cases.push_back({"absurd.ply", s, ":4:", "element count that fits"});
    std::string t = good;
    t.replace(t.find("element edge 1"), 14, "element edge 18446744073709551615");
    cases.push_back({"absurd_edge.ply", t, ":16:", "element count that fits"});
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string p = write(c.name, c.bytes);
    const std::string msg = io_error([&] { orb::read_poly_mesh(p); });
    EXPECT_CONTAINS(msg, p);
    EXPECT_CONTAINS(msg, c.where);
    EXPECT_CONTAINS(msg, c.expected);
  }
}

TEST_F(IoTest, HeaderCountsAreNeverTrusted) {
  // Elements without properties and a giant count occupy no bytes: read without looping over them.
  const std::string s =
      "ply\nformat binary_little_endian 1.0\nelement nothing 18446744073709551615\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  Bytes b;
  b.s = s;
  for (int i = 0; i < 9; ++i) b.put<float>(i == 3 || i == 7 ? 1.0f : 0.0f);
  b.put<std::uint8_t>(3).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int32_t>(2);
  const auto t0 = std::chrono::steady_clock::now();
  const orb::PolyMesh m = orb::read_ply(write("empty_elems.ply", b.s));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_EQ(m.num_faces(), 1);
  // OBJ and OFF with claimed sizes far beyond the file fail at once.
  EXPECT_CONTAINS(io_error([&] { orb::read_off(write("a.off", "OFF\n999999999 1 0\n")); }), "counts that fit");
  EXPECT_CONTAINS(io_error([&] { orb::read_off(write("b.off", "OFF\n99999999999 1 0\n")); }),
                  "b.off:2: expected a vertex count, found '99999999999'");
}

// A cheap in-process fuzz: random byte edits of valid files in every format only ever give
// orb::IOError (the libFuzzer targets in fuzz/ do this at scale).
TEST_F(IoTest, MutatedFilesOnlyThrowIOError) {
  const orb::TriMesh m = awkward_tet();
  orb::write_obj(path("s.obj"), m);
  orb::write_off(path("s.off"), m);
  orb::write_ply(path("s_a.ply"), m, false);
  orb::write_ply(path("s_b.ply"), m, true);
  std::vector<std::pair<std::string, std::string>> seeds = {
      {"obj", slurp(path("s.obj"))},
      {"off", slurp(path("s.off"))},
      {"ply", slurp(path("s_a.ply"))},
      {"ply", slurp(path("s_b.ply"))},
      {"ply", square_ply_binary(false, true)}};
  std::mt19937 rng(12345);
  int accepted = 0, rejected = 0;
  for (int it = 0; it < 3000; ++it) {
    const auto& seed = seeds[static_cast<size_t>(it) % seeds.size()];
    std::string s = seed.second;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      const size_t at = rng() % s.size();
      switch (rng() % 4) {
        case 0: s[at] = static_cast<char>(rng() % 256); break;
        case 1: s.erase(at, 1 + rng() % 8); break;
        case 2: s.insert(at, 1, "0123456789 -.\n/#eE"[rng() % 18]); break;
        case 3: s.resize(at); break;
      }
    }
    try {
      orb::PolyMesh p = seed.first == "obj"   ? orb::read_obj_buffer(s, "mut.obj")
                        : seed.first == "off" ? orb::read_off_buffer(s, "mut.off")
                                              : orb::read_ply_buffer(s, "mut.ply");
      ++accepted;
      for (int f = 0; f < p.num_faces(); ++f) {
        ASSERT_GE(p.face_size(f), 3);
        for (int c = p.face_start[f]; c < p.face_start[f + 1]; ++c) {
          ASSERT_GE(p.face_index[c], 0);
          ASSERT_LT(p.face_index[c], p.V.rows());
        }
      }
      ASSERT_TRUE(p.V.allFinite());
    } catch (const orb::IOError& e) {
      ++rejected;
      ASSERT_EQ(std::string(e.what()).rfind("mut.", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(rejected, 0);
}

TEST(IoBuffer, BufferReadersMatchFileReaders) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const orb::PolyMesh m = orb::read_obj_buffer(obj, "mem.obj");
  EXPECT_EQ(m.source, "mem.obj");
  EXPECT_EQ(m.num_faces(), 1);
  // Buffers need not be NUL-terminated: a number running to the very end of the buffer.
  const std::string off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2";
  const orb::PolyMesh o = orb::read_off_buffer(std::string_view(off.data(), off.size()), "mem.off");
  EXPECT_EQ(o.face_index.back(), 2);
  EXPECT_THROW(orb::read_off_buffer(std::string_view(off.data(), off.size() - 2), "mem.off"), orb::IOError);
  // Underflow below the smallest denormal reads as (signed) zero; denormals are kept; overflow fails.
  const orb::PolyMesh u =
      orb::read_obj_buffer("v 1e-400 -0.0001e-320 5e-324\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "u.obj");
  EXPECT_EQ(u.V(0, 0), 0.0);
  EXPECT_TRUE(std::signbit(u.V(0, 1)));
  EXPECT_EQ(u.V(0, 2), 5e-324);
  EXPECT_THROW(orb::read_obj_buffer("v 0.5e309 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "o.obj"), orb::IOError);
  EXPECT_THROW(orb::read_obj_buffer("v 1000000000000000000000000000000000000000000000000000000000000000000000000000"
                                    "000000000000000000000000000000000000000000000000000000000000000000000000000000"
                                    "000000000000000000000000000000000000000000000000000000000000000000000000000000"
                                    "000000000000000000000000000000000000000000000000000000000000000000000000000000"
                                    "0000000000000e-1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                                    "o.obj"),
               orb::IOError);
}

namespace {
/// The mesh of read_obj_buffer(text, name, pieces), or the message it threw.
std::string obj_in_pieces(const std::string& text, int pieces, orb::PolyMesh* out) {
  try {
    *out = orb::read_obj_buffer(text, "p.obj", pieces);
    return "";
  } catch (const orb::IOError& e) {
    return e.what();
  }
}
}  // namespace

TEST(IoBuffer, ObjInPiecesIsTheSerialMeshAndTheSerialError) {
  // Every statement kind, relative and absolute indices, polygons, comments, CRLF, blank lines,
  // a byte order mark and no final newline, with vertices between faces.
  std::string good = "\xEF\xBB\xBF# header\r\nmtllib x.mtl\n";
  std::mt19937 rng(7);
  int nv = 0;
  for (int i = 0; i < 400; ++i) {
    for (int k = 0; k < 3; ++k, ++nv)
      good += "v " + std::to_string(i) + ".5 " + std::to_string(k) + "e-3 -" + std::to_string(rng() % 1000) + "\n";
    good += i % 7 == 0 ? "\n" : "vt 0.1 0.2\r\n";
    if (i % 5 == 0) good += "f -1 -2 -3 # relative\n";
    else if (i % 5 == 1) good += "f " + std::to_string(nv) + "/1/1 " + std::to_string(nv - 1) + "//2 " + std::to_string(nv - 2) + "/3\n";
    else if (i % 5 == 2 && nv >= 6) good += "f 1 2 " + std::to_string(nv) + " " + std::to_string(nv - 3) + "\n";  // quad
    else good += "f\t" + std::to_string(nv - 2) + "  " + std::to_string(nv - 1) + " " + std::to_string(nv) + "\r\n";
  }
  good += "f 1 2 3";  // no final newline
  orb::PolyMesh serial;
  ASSERT_EQ(obj_in_pieces(good, 1, &serial), "");
  EXPECT_EQ(serial.V.rows(), nv);
  EXPECT_EQ(serial.num_faces(), 401);
  for (int pieces = 2; pieces <= 7; ++pieces) {
    orb::PolyMesh m;
    ASSERT_EQ(obj_in_pieces(good, pieces, &m), "") << pieces;
    EXPECT_EQ(m.source, serial.source);
    EXPECT_TRUE(m.V == serial.V) << pieces;
    EXPECT_EQ(m.face_start, serial.face_start) << pieces;
    EXPECT_EQ(m.face_index, serial.face_index) << pieces;
  }
  // Malformed files: an error early, in the middle and at the end, two errors (the first one is
  // named), a relative index reaching back across a piece boundary, the largest index out of
  // range on two lines (the first is named), no faces.
  const size_t mid = good.find('\n', good.size() / 2) + 1, late = good.find('\n', good.size() * 9 / 10) + 1;
  auto at = [&](size_t pos, const std::string& line) { return good.substr(0, pos) + line + good.substr(pos); };
  const std::vector<std::string> bad = {
      at(40, "v 1 abc 0\n"),
      at(mid, "f 1 2\n"),
      at(late, "v 0 0 nan\n"),
      good + "\nf 1 0 2\n",
      at(mid, "123 x\n").substr(0, late) + "f 1 2 x\n" + good.substr(late),
      at(40, "f 1 2 3/q\n").substr(0, mid) + "f 1 2\n" + good.substr(mid),
      at(mid, "f -1 -2 -" + std::to_string(nv + 5) + "\n"),
      at(mid, "f 1 2 " + std::to_string(nv + 9) + "\n").substr(0, late) + "f 3 2 " + std::to_string(nv + 9) + "\n" +
          good.substr(late),
      at(mid, "f 1 2 " + std::to_string(nv + 2) + "\n").substr(0, late) + "f 3 2 " + std::to_string(nv + 9) + "\n" +
          good.substr(late),
      std::string("v 0 0 0\n# only vertices\n").append(20000, '#') + "\nv 1 1 1\n",
      good.substr(0, mid) + std::string("\0", 1) + good.substr(mid),
  };
  for (size_t i = 0; i < bad.size(); ++i) {
    orb::PolyMesh m;
    const std::string want = obj_in_pieces(bad[i], 1, &m);
    ASSERT_NE(want, "") << "case " << i << " was read";
    EXPECT_NE(want.find("p.obj"), std::string::npos) << want;
    for (int pieces = 2; pieces <= 7; ++pieces) EXPECT_EQ(obj_in_pieces(bad[i], pieces, &m), want) << "case " << i << ", " << pieces << " pieces";
  }
}

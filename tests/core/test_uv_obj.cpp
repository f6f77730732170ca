// read_uv_obj (UV layouts: v, vt, f v/vt[/vn]): what write_obj writes reads back bit-equal, the
// OBJ forms UV tools write (comments, CRLF, byte order mark, v/vt/vn, relative indices) give the
// same layout, and malformed files are refused naming the line and what was found.
#include <gtest/gtest.h>
#include <cmath>
#include <cstring>
#include <string>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/core/uv_obj.h"
#include "test_helpers.h"

using namespace orb;

namespace {

std::string error_of(const std::string& text) {
  return test::message_of<IOError>([&] { read_uv_obj_buffer(text, "t.obj"); });
}

bool same_bits(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
}

}  // namespace

TEST(UvObj, WhatWriteObjWritesReadsBackBitEqual) {
  const test::TempDir t("orb_uv_obj");
  const TriMesh m = make_icosphere(3, 0.2, 7);
  RowMat2d uv(m.V.rows(), 2);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) uv.row(v) << std::atan2(m.V(v, 1), m.V(v, 0)) / 3, m.V(v, 2) * 1e-7;
  RowMat3i fuv = m.F.colwise().reverse();  // another index per corner than the vertex's
  write_obj(t / "l.obj", m, &uv, &fuv);
  const UvObj o = read_uv_obj(t / "l.obj");
  EXPECT_EQ(o.source, t / "l.obj");
  EXPECT_TRUE(same_bits(o.V, m.V));
  EXPECT_TRUE(same_bits(o.uv, uv));
  EXPECT_EQ(o.F, m.F);
  EXPECT_EQ(o.Fuv, fuv);
}

TEST(UvObj, TheFormsUvToolsWriteGiveTheSameLayout) {
  const std::string plain = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
  const UvObj a = read_uv_obj_buffer(plain, "a.obj");
  const std::string other =
      "\xEF\xBB\xBF# made by a UV tool\r\nmtllib x.mtl\r\nv 0 0 0 1\r\nv 1.0 0 0 # a comment\r\nv 0 +1 0\r\n"
      "vn 0 0 1\r\nvt 0 0 0\r\nvt 0x1p0 0#c\r\nvt 0 1e0\r\ng part\r\nusemtl m\r\n  f\t1/1/1 -2/-2/ 3/-1#c\r\n";
  const UvObj b = read_uv_obj_buffer(other, "b.obj");
  EXPECT_TRUE(same_bits(a.V, b.V));
  EXPECT_TRUE(same_bits(a.uv, b.uv));
  EXPECT_EQ(a.F, b.F);
  EXPECT_EQ(a.Fuv, b.Fuv);
}

TEST(UvObj, MalformedFilesNameTheLineAndWhatWasFound) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n";
  EXPECT_EQ(error_of(v + "f 1/1 2/1\n"), "t.obj:5: expected a triangle (3 corners), found a face with 2 corners");
  EXPECT_EQ(error_of("v 0 0\n"), "t.obj:1: expected z coordinate, found end of line");
  EXPECT_EQ(error_of("v 0 0 1x\n"), "t.obj:1: expected z coordinate, found '1x'");
  EXPECT_EQ(error_of("v 0 0 1#x\nvt 0 0\n"), "t.obj: no faces (expected f v/vt v/vt v/vt lines)");
  EXPECT_EQ(error_of("v 0 0 1e999\n"), "t.obj:1: expected a finite z coordinate, found '1e999'");
  EXPECT_EQ(error_of(v + "f 1/1 2/1 0/1\n"),
            "t.obj:5: expected a v index in 1..3 (or -3..-1), found '0' (3 v lines so far)");
  EXPECT_EQ(error_of(v + "f 1/1 2/1 3/99999999999999999999\n"), "t.obj:5: expected a vt index, found '99999999999999999999'");
  EXPECT_EQ(error_of(v + "f 1/1 2/1 3/+-1\n"), "t.obj:5: expected a vt index, found '+-1'");
  EXPECT_EQ(error_of(v + "f 1/1 2/1 /1\n"), "t.obj:5: expected a v index, found ''");
  EXPECT_EQ(error_of(v + "f 1/1 2/1 3//1\n"),
            "t.obj:5: expected a corner with a texture index (v/vt or v/vt/vn), found '3//1'");
  // A corner without vt before any vt line: judged at the end (a mesh without vt is not a layout).
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            "t.obj: no vt lines (3 v lines, 1 faces): not a UV layout; expected vt lines and faces f v/vt");
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nvt 0 0\nf 1/1 2/1 3/1\n"),
            "t.obj:4: expected a corner with a texture index (v/vt or v/vt/vn), found '1'");
  std::string nul = v + "f 1/1 2/1 3/1\n";
  nul[2] = '\0';
  EXPECT_EQ(error_of(nul), "t.obj:1: expected text, found a NUL byte (binary file?)");
  const test::TempDir t("orb_uv_obj_missing");
  EXPECT_NE(test::message_of<IOError>([&] { read_uv_obj(t / "missing.obj"); }).find("missing.obj: cannot open for reading"),
            std::string::npos);
}

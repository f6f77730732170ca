// Shortest round-trip number text (core/number_text.h): every double reads back bit-equal, and
// the mesh writers built on it keep random full-precision coordinates exactly.
#include <gtest/gtest.h>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include "orbifold/core/io.h"
#include "orbifold/core/number_text.h"
#include "test_helpers.h"

namespace {

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

double read_back(const std::string& s) {
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(r.ec, std::errc()) << s;
  EXPECT_EQ(r.ptr, s.data() + s.size()) << s;
  return v;
}

TEST(NumberText, EveryDoubleReadsBackBitEqual) {
  std::mt19937_64 rng(5);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    std::uint64_t b = rng();
    double x;
    std::memcpy(&x, &b, sizeof x);
    if (!std::isfinite(x)) continue;
    EXPECT_EQ(bits(read_back(orb::shortest_text(x))), bits(x)) << orb::shortest_text(x);
    ++checked;
  }
  EXPECT_GT(checked, 190000);
  for (double x : {0.0, -0.0, 0.1, 1.0 / 3.0, 1e-310, std::numeric_limits<double>::denorm_min(),
                   std::numeric_limits<double>::max(), -std::numeric_limits<double>::min()})
    EXPECT_EQ(bits(read_back(orb::shortest_text(x))), bits(x)) << orb::shortest_text(x);
  EXPECT_EQ(orb::shortest_text(0.1), "0.1") << "shortest, not 17 digits";
  EXPECT_EQ(orb::shortest_text(std::numeric_limits<double>::infinity()), "inf");
  std::string s;
  orb::append_integer(s, -1234567890123LL);
  EXPECT_EQ(s, "-1234567890123");
}

TEST(NumberText, MeshWritersKeepRandomCoordinatesBitEqual) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  orb::TriMesh m;
  m.V.resize(300, 3);
  for (int i = 0; i < 300; ++i)
    for (int k = 0; k < 3; ++k) m.V(i, k) = u(rng) * std::pow(10.0, static_cast<int>(rng() % 41) - 20);
  m.F.resize(100, 3);
  for (int f = 0; f < 100; ++f) m.F.row(f) << 3 * f, 3 * f + 1, 3 * f + 2;
  orb::test::TempDir dir("number_text");
  for (const char* name : {"a.obj", "a.off", "a.ply"}) {
    const std::string path = dir / name;
    if (std::string(name) == "a.ply") orb::write_ply(path, m, false);  // the ascii form
    else orb::write_mesh(path, m);
    const orb::TriMesh back = orb::read_mesh(path);
    ASSERT_EQ(back.V.rows(), m.V.rows()) << name;
    for (int i = 0; i < 300; ++i)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(bits(back.V(i, k)), bits(m.V(i, k))) << name << " vertex " << i;
    EXPECT_EQ(back.F, m.F) << name;
  }
}

}  // namespace

// Statistics away from the marks (edge-graph distance mask) and the per-face PLY.
#include <gtest/gtest.h>
#include <sstream>
#include "orbifold/analysis/face_ply.h"
#include "orbifold/analysis/measure_table.h"
#include "orbifold/analysis/geodesic_mask.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"

using namespace orb;

namespace {

/// A strip of unit squares along x, two triangles each: vertices (i, 0) and (i, 1), i = 0..n.
TriMesh strip(int n) {
  TriMesh m;
  m.V.resize(2 * (n + 1), 3);
  for (int i = 0; i <= n; ++i) {
    m.V.row(2 * i) << i, 0, 0;
    m.V.row(2 * i + 1) << i, 1, 0;
  }
  m.F.resize(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    m.F.row(2 * i) << 2 * i, 2 * i + 2, 2 * i + 3;
    m.F.row(2 * i + 1) << 2 * i, 2 * i + 3, 2 * i + 1;
  }
  return m;
}

TEST(GeodesicMask, EdgeGraphDistancesAndTheFacesBeyondARadius) {
  const TriMesh m = strip(6);
  const Eigen::VectorXd d = edge_graph_distance(m, {0});
  // Along the bottom row: i; top row via the diagonal: sqrt(2) + (i - 1), or 1 for (0, 1).
  for (int i = 0; i <= 6; ++i) {
    EXPECT_DOUBLE_EQ(d[2 * i], i);
    EXPECT_NEAR(d[2 * i + 1], i == 0 ? 1.0 : std::sqrt(2.0) + (i - 1), 1e-15);
  }
  const std::vector<char> away = faces_away_from(m, {0}, 2.5);
  for (int f = 0; f < m.num_faces(); ++f) {
    const bool far = d[m.F(f, 0)] > 2.5 && d[m.F(f, 1)] > 2.5 && d[m.F(f, 2)] > 2.5;
    EXPECT_EQ(away[f] != 0, far) << f;
  }
  EXPECT_EQ(std::count(away.begin(), away.end(), 1), 6);  // squares 3, 4, 5
  // Statistics over the mask: values = face index, so the mean of the far faces is known.
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(m.num_faces(), 0, m.num_faces() - 1);
  const MeasureStats s = measure_stats_where(v, Eigen::VectorXd::Ones(m.num_faces()), away);
  EXPECT_EQ(s.count, 6);
  EXPECT_DOUBLE_EQ(s.weighted_mean, (6 + 7 + 8 + 9 + 10 + 11) / 6.0);
  // No marks (a group without cones, e.g. xx): no face is near one.
  const std::vector<char> all = faces_away_from(m, {}, 1.0);
  EXPECT_EQ(all.size(), static_cast<size_t>(m.num_faces()));
  EXPECT_EQ(std::count(all.begin(), all.end(), 1), m.num_faces());
  EXPECT_THROW(faces_away_from(m, {}, -1.0), InputError);
  EXPECT_THROW(faces_away_from(m, {99}, 1.0), InputError);
  EXPECT_THROW(faces_away_from(m, {0}, -1.0), InputError);
  EXPECT_THROW(edge_graph_distance(m, {}), InputError);
  EXPECT_THROW(measure_stats_where(v, {}, std::vector<char>(3, 1)), InputError);
  EXPECT_DOUBLE_EQ(bounding_box_diagonal(m), std::sqrt(37.0));
}

TEST(FacePly, EveryMeasureIsAFacePropertyWithItsValue) {
  const TriMesh m = strip(2);
  RowMat2d uv = m.V.leftCols(2);
  uv.col(0) *= 2;  // stretch: K = 2 on every face
  const FaceMeasures fm = face_measures(m.V, m.F, uv, m.F);
  const std::string ply = face_measures_ply(m.V, m.F, fm, &uv);
  std::istringstream in(ply);
  std::string line;
  std::vector<std::string> face_props;
  bool in_face = false;
  while (std::getline(in, line) && line != "end_header") {
    if (line.rfind("element face", 0) == 0) in_face = true;
    else if (line.rfind("element", 0) == 0) in_face = false;
    else if (in_face && line.rfind("property double ", 0) == 0) face_props.push_back(line.substr(16));
  }
  const auto& table = measure_table();
  ASSERT_EQ(face_props.size(), table.size() + 1);
  EXPECT_EQ(face_props[0], "area_3d");
  for (size_t i = 0; i < table.size(); ++i) EXPECT_EQ(face_props[i + 1], table[i].name);
  for (int i = 0; i < m.num_vertices(); ++i) {
    double x, y, z, u, v;
    in >> x >> y >> z >> u >> v;
    EXPECT_EQ(u, uv(i, 0));
    EXPECT_EQ(v, uv(i, 1));
  }
  for (int f = 0; f < m.num_faces(); ++f) {
    int n, a, b, c;
    in >> n >> a >> b >> c;
    EXPECT_EQ(n, 3);
    EXPECT_EQ(a, m.F(f, 0));
    double area;
    in >> area;
    EXPECT_DOUBLE_EQ(area, 0.5);
    for (size_t q = 0; q < table.size(); ++q) {
      double val;
      in >> val;
      EXPECT_EQ(val, fm.values[q][f]) << table[q].name;
      if (std::string(table[q].name) == "conformal") EXPECT_NEAR(val, 2.0, 1e-14);
    }
  }
  EXPECT_TRUE(static_cast<bool>(in));
  RowMat3i bad = m.F;
  bad(0, 0) = 42;
  EXPECT_THROW(face_measures_ply(m.V, bad, fm), InputError);
}

}  // namespace

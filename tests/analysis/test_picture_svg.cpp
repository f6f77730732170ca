// The SVG picture (write_picture with an .svg path): the mesh written by orbifold itself inside
// Cairo's document of the rest. It parses as XML, holds the same elements as Cairo's own drawing
// of the whole picture (PictureOptions::cairo_reference), and its fills are exactly the faces:
// one triangle per face, all under one similarity of the uv plane, one fill colour per class.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/render.h"
#include "orbifold/core/warped_grid.h"
#include "test_helpers.h"

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Element {
  std::string tag;
  std::map<std::string, std::string> attr;
};

// A small XML reader for what the pictures write: declaration, elements with quoted attributes,
// text. Fails the test on a tag that does not close in order. Returns the elements in document order.
std::vector<Element> parse_xml(const std::string& s) {
  std::vector<Element> out;
  std::vector<std::string> open;
  size_t i = 0;
  while ((i = s.find('<', i)) != std::string::npos) {
    if (s.compare(i, 2, "<?") == 0) {
      i = s.find("?>", i);
      if (i == std::string::npos) break;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      i = s.find("-->", i);
      continue;
    }
    const size_t end = s.find('>', i);
    if (end == std::string::npos) {
      ADD_FAILURE() << "unterminated tag at " << i;
      break;
    }
    std::string body = s.substr(i + 1, end - i - 1);
    i = end + 1;
    if (!body.empty() && body[0] == '/') {
      const std::string name = body.substr(1);
      if (open.empty() || open.back() != name) {
        ADD_FAILURE() << "</" << name << "> closes " << (open.empty() ? std::string("nothing") : "<" + open.back() + ">");
        return out;
      }
      open.pop_back();
      continue;
    }
    const bool self = !body.empty() && body.back() == '/';
    if (self) body.pop_back();
    Element e;
    size_t k = body.find_first_of(" \n\t");
    e.tag = body.substr(0, k);
    while (k != std::string::npos && k < body.size()) {
      k = body.find_first_not_of(" \n\t", k);
      if (k == std::string::npos) break;
      const size_t eq = body.find('=', k);
      if (eq == std::string::npos || eq + 1 >= body.size() || body[eq + 1] != '"') {
        ADD_FAILURE() << "bad attribute in <" << e.tag << ">";
        return out;
      }
      const size_t close = body.find('"', eq + 2);
      if (close == std::string::npos) {
        ADD_FAILURE() << "unterminated attribute in <" << e.tag << ">";
        return out;
      }
      e.attr[body.substr(k, eq - k)] = body.substr(eq + 2, close - eq - 2);
      k = close + 1;
    }
    if (!self) open.push_back(e.tag);
    out.push_back(std::move(e));
  }
  EXPECT_TRUE(open.empty()) << open.size() << " elements left open";
  return out;
}

// The triangles of a path made of "M x yL x yL x yZ" pieces.
std::vector<std::array<Eigen::Vector2d, 3>> triangles(const std::string& d) {
  std::vector<std::array<Eigen::Vector2d, 3>> out;
  const char* p = d.c_str();
  while (*p) {
    std::array<Eigen::Vector2d, 3> t;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(*p, k == 0 ? 'M' : 'L') << d.substr(0, 80);
      if (*p != (k == 0 ? 'M' : 'L')) return out;
      char* e;
      t[k].x() = std::strtod(p + 1, &e);
      t[k].y() = std::strtod(e, &e);
      p = e;
    }
    EXPECT_EQ(*p, 'Z');
    if (*p != 'Z') return out;
    ++p;
    out.push_back(t);
  }
  return out;
}

}  // namespace

TEST(PictureSvg, HoldsEveryFaceOnceAndCairosElementsForTheRest) {
  const int n = 10;
  orb::RowMat2d uv;
  orb::RowMat3i F;
  orb::make_warped_grid(n, uv, F);
  Eigen::VectorXd val(F.rows());
  for (int f = 0; f < F.rows(); ++f) val[f] = 1 + 0.15 * (f % 9);
  orb::Picture pic;
  pic.uv = &uv;
  pic.F = &F;
  pic.face_value = val;
  pic.tile = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  pic.marks.push_back({Eigen::Vector2d(0, 0), "4"});
  pic.seams.push_back({{{0, 0}, {0.5, 0.1}, {1, 0}}, orb::seam_colour(0)});
  orb::PictureOptions po;
  po.width = 700;
  po.title = "a <title> & more";
  orb::test::TempDir dir("orb_picture_svg");
  const std::string ours = dir / "ours.svg", cairo = dir / "cairo.svg";
  orb::write_picture(pic, po, "", ours);
  po.cairo_reference = true;
  orb::write_picture(pic, po, "", cairo);
  const std::string text = read_all(ours);
  ASSERT_EQ(text.rfind("<?xml", 0), 0u);
  const std::vector<Element> a = parse_xml(text), b = parse_xml(read_all(cairo));
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a[0].tag, "svg");
  EXPECT_EQ(a[0].attr.at("viewBox"), b[0].attr.at("viewBox"));
  // The same elements but for the group holding our fills.
  std::map<std::string, int> ca, cb;
  for (const Element& e : a) ca[e.tag] += e.tag != "g";
  for (const Element& e : b) cb[e.tag] += e.tag != "g";
  EXPECT_EQ(ca, cb);
  EXPECT_GE(ca["path"], 5);  // fills, edges, tile, seam (two passes), mark

  // Our fills: every face once, under one map x -> s (x - x0) with y flipped.
  std::vector<std::array<Eigen::Vector2d, 3>> tris;
  std::set<std::string> colours;
  for (const Element& e : a)
    if (e.tag == "path" && e.attr.count("fill") && e.attr.at("fill") != "none") {
      const auto t = triangles(e.attr.at("d"));
      tris.insert(tris.end(), t.begin(), t.end());
      colours.insert(e.attr.at("fill"));
    }
  ASSERT_EQ(tris.size(), static_cast<size_t>(F.rows()));
  EXPECT_EQ(colours.size(), 9u);  // 9 values, 9 colour bins
  // The map from the first vertex of the first face and the picture's scale from the bounding box.
  double lo = 1e300, hi = -1e300;
  for (const auto& t : tris)
    for (const auto& p : t) lo = std::min(lo, p.x()), hi = std::max(hi, p.x());
  const double s = (hi - lo) / (uv.col(0).maxCoeff() - uv.col(0).minCoeff());
  ASSERT_GT(s, 100);
  std::multiset<std::pair<long, long>> want, got;
  const Eigen::Vector2d origin(lo - s * uv.col(0).minCoeff(), 0);
  double top = -1e300;
  for (const auto& t : tris)
    for (const auto& p : t) top = std::max(top, p.y());
  const double y0 = top + s * uv.col(1).minCoeff();  // device y of uv y = 0
  for (const auto& t : tris)
    for (const auto& p : t) got.insert({std::lround(p.x() * 20), std::lround(p.y() * 20)});
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d q(origin.x() + s * uv(F(f, k), 0), y0 - s * uv(F(f, k), 1));
      want.insert({std::lround(q.x() * 20), std::lround(q.y() * 20)});
    }
  // Corners agree to 1/20 device unit (the file keeps 1/100; rounding to the 1/20 grid may split a pair).
  size_t matched = 0;
  for (const auto& w : want)
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        if (auto it = got.find({w.first + dx, w.second + dy}); it != got.end()) {
          got.erase(it);
          ++matched;
          dx = dy = 2;
        }
  EXPECT_EQ(matched, want.size());
  // The title is Cairo's, drawn as glyphs: no unescaped text from it in the document.
  EXPECT_EQ(text.find("<title>"), std::string::npos);
}

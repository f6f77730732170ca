// Histogram and line plots: bar heights in the PNG follow the counts (linear and log axes),
// overlaid histograms must share bins, the CSV lists every bin of every series.
#include <gtest/gtest.h>
#include <cairo.h>
#include <cmath>
#include <algorithm>
#include <filesystem>
#include <Eigen/QR>
#include "orbifold/analysis/histogram_plot.h"
#include "orbifold/analysis/line_plot.h"
#include "orbifold/core/errors.h"
#include "test_helpers.h"

using namespace orb;

namespace {

/// Per image column: how many pixels are strongly blue (the first series' colour, 0x1f61b3 at
/// 85% over white), i.e. the bar height in pixels at that column.
std::vector<int> blue_heights(const std::string& png, int* width = nullptr) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << png;
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  std::vector<int> col(w, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = reinterpret_cast<const std::uint32_t*>(data + static_cast<size_t>(y) * stride)[x];
      const int r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
      if (b > 150 && b - r > 70 && b - g > 40) ++col[x];
    }
  if (width) *width = w;
  cairo_surface_destroy(s);
  return col;
}

Histogram hist_of(std::vector<double> counts, double lo = 1.0, double hi = 2.0) {
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts = std::move(counts);
  return h;
}

/// Bar heights sampled at the middle of each of the histogram's bars: the bars fill the plot
/// width, so bar b's centre is where the b-th of `n` equal runs of non-zero columns lies.
std::vector<int> bar_heights(const std::vector<int>& col, int n) {
  int x0 = -1, x1 = -1;
  for (int x = 0; x < static_cast<int>(col.size()); ++x)
    if (col[x] > 0) { if (x0 < 0) x0 = x; x1 = x; }
  std::vector<int> out;
  for (int b = 0; b < n; ++b) out.push_back(col[x0 + static_cast<int>((b + 0.5) * (x1 - x0 + 1) / n)]);
  return out;
}

TEST(HistogramPlot, BarHeightsAreProportionalToCounts) {
  test::TempDir dir("orb_hist_plot");
  HistogramPlotOptions o;
  write_histogram_png({{"", hist_of({1, 2, 4, 3})}}, o, dir / "h.png");
  EXPECT_FALSE(std::filesystem::exists(dir / "h.png.tmp"));
  const std::vector<int> h = bar_heights(blue_heights(dir / "h.png"), 4);
  ASSERT_GT(h[0], 20);
  EXPECT_NEAR(h[1] / double(h[0]), 2.0, 0.1);
  EXPECT_NEAR(h[2] / double(h[0]), 4.0, 0.2);
  EXPECT_NEAR(h[3] / double(h[0]), 3.0, 0.15);
}

TEST(HistogramPlot, LogCountAxisGivesHeightsLinearInTheLogarithm) {
  test::TempDir dir("orb_hist_plot");
  HistogramPlotOptions o;
  o.log_counts = true;
  // The axis starts a decade below the smallest count: heights ~ log10(c) + 1 = 1, 2, 3.
  write_histogram_png({{"", hist_of({1, 10, 100})}}, o, dir / "h.png");
  const std::vector<int> h = bar_heights(blue_heights(dir / "h.png"), 3);
  ASSERT_GT(h[0], 20);
  EXPECT_NEAR(h[1] / double(h[0]), 2.0, 0.1);
  EXPECT_NEAR(h[2] / double(h[0]), 3.0, 0.15);
}

TEST(HistogramPlot, OverlaidSeriesMustShareBinsAndCsvListsEach) {
  const Histogram a = hist_of({1, 2, 3}), b = hist_of({4, 5, 6});
  const std::string csv = histogram_csv({{"orbifold", a}, {"fixed,square", b}});
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "bin_lo,bin_hi,orbifold,fixed_square");
  EXPECT_NE(csv.find("\n1.3333333333333333,1.6666666666666665,2,5\n"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  test::TempDir dir("orb_hist_plot");
  write_histogram_png({{"orbifold", a}, {"fixed-square", b}}, {}, dir / "two.png");
  EXPECT_TRUE(std::filesystem::exists(dir / "two.png"));
  const std::string msg = test::message_of<InputError>(
      [&] { write_histogram_png({{"a", a}, {"b", hist_of({1, 2})}}, {}, dir / "bad.png"); });
  EXPECT_NE(msg.find("must share their bins"), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
  EXPECT_THROW(write_histogram_png({}, {}, dir / "none.png"), InputError);
  HistogramPlotOptions tiny;
  tiny.width = 10;
  EXPECT_THROW(write_histogram_png({{"a", a}}, tiny, dir / "tiny.png"), InputError);
}

TEST(LinePlot, LogLogLineOfAPowerLawIsStraight) {
  test::TempDir dir("orb_line_plot");
  LineSeries s;
  s.label = "";
  s.x = Eigen::VectorXd::LinSpaced(5, 0, 4).unaryExpr([](double e) { return std::pow(2.0, -e); });
  s.y = s.x.array().square();  // slope 2 in log-log
  write_line_plot_png({s}, {}, dir / "l.png");
  // The curve is blue: its mean row per column is a straight function of the column.
  cairo_surface_t* img = cairo_image_surface_create_from_png((dir / "l.png").c_str());
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
  const int stride = cairo_image_surface_get_stride(img);
  const unsigned char* data = cairo_image_surface_get_data(img);
  std::vector<double> xs, ys;
  for (int x = 0; x < w; ++x) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < h; ++y) {
      const std::uint32_t p = reinterpret_cast<const std::uint32_t*>(data + static_cast<size_t>(y) * stride)[x];
      const int r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
      if (b > 120 && b - r > 70 && b - g > 40) sum += y, ++n;
    }
    if (n > 0 && n < 6) xs.push_back(x), ys.push_back(sum / n);  // the line, not a marker
  }
  cairo_surface_destroy(img);
  ASSERT_GT(xs.size(), 100u);
  // Least-squares line through the samples: residuals of a pixel or two.
  const Eigen::Map<Eigen::VectorXd> X(xs.data(), xs.size()), Y(ys.data(), ys.size());
  Eigen::MatrixXd A(X.size(), 2);
  A << X, Eigen::VectorXd::Ones(X.size());
  const Eigen::Vector2d c = A.colPivHouseholderQr().solve(Y);
  EXPECT_LT((A * c - Y).cwiseAbs().maxCoeff(), 3.0);
  EXPECT_LT(c[0], 0);  // y grows upwards with x: image rows decrease
  LineSeries bad = s;
  bad.y.resize(2);
  EXPECT_THROW(write_line_plot_png({bad}, {}, dir / "bad.png"), InputError);
  LineSeries neg = s;
  neg.y.setConstant(-1);
  EXPECT_THROW(write_line_plot_png({neg}, {}, dir / "neg.png"), InputError);  // nothing drawable on a log axis
}

}  // namespace

// Colour maps (analysis/colour_map.h): endpoints, monotone luminance, clamping, exact Lab
// reference points, mixing and normalization.
#include <gtest/gtest.h>
#include <cmath>
#include "orbifold/analysis/colour_map.h"
#include "orbifold/core/errors.h"

using namespace orb;

namespace {

TEST(ColourMap, LabReferencePoints) {
  const Rgb white = lab_to_srgb(100, 0, 0), black = lab_to_srgb(0, 0, 0), grey = lab_to_srgb(53.389, 0, 0);
  EXPECT_NEAR(white.r, 1.0, 1e-3);
  EXPECT_NEAR(white.g, 1.0, 1e-3);
  EXPECT_NEAR(white.b, 1.0, 1e-3);
  EXPECT_NEAR(black.r + black.g + black.b, 0.0, 1e-12);
  // L* 53.389 is luminance 0.2140, which the sRGB curve encodes as 0.5; neutral.
  EXPECT_NEAR(grey.g, 0.5, 2e-3);
  EXPECT_NEAR(luminance(grey), 0.2140, 1e-3);
  EXPECT_NEAR(grey.r, grey.g, 2e-3);
  EXPECT_NEAR(grey.b, grey.g, 2e-3);
  EXPECT_NEAR(luminance(white), 1.0, 1e-2);
  EXPECT_NEAR(luminance(black), 0.0, 1e-12);
  // Out-of-gamut input clamps into [0, 1].
  const Rgb vivid = lab_to_srgb(50, 200, -200);
  for (double c : {vivid.r, vivid.g, vivid.b}) {
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, 1.0);
  }
}

TEST(ColourMap, EndpointsAndMonotoneLuminance) {
  const ColourMap& m = ColourMap::distortion();
  ASSERT_EQ(m.bins(), 256);
  // Light cream at 0, dark red at 1.
  const Rgb lo = m.at(0), hi = m.at(1);
  EXPECT_GT(luminance(lo), 0.85);
  EXPECT_LT(luminance(hi), 0.10);
  EXPECT_GT(hi.r, 2 * hi.g);
  EXPECT_GT(hi.r, 2 * hi.b);
  EXPECT_GT(lo.r, lo.b);  // warm, not blue
  double prev = 2;
  for (int i = 0; i < m.bins(); ++i) {
    const double y = luminance(m.bin_colour(i));
    EXPECT_LT(y, prev) << "luminance not falling at bin " << i;
    prev = y;
  }
}

TEST(ColourMap, ClampsAndBins) {
  const ColourMap m(5);
  EXPECT_EQ(m.bin(-3), 0);
  EXPECT_EQ(m.bin(0), 0);
  EXPECT_EQ(m.bin(0.5), 2);
  EXPECT_EQ(m.bin(1), 4);
  EXPECT_EQ(m.bin(7), 4);
  EXPECT_EQ(m.bin(std::nan("")), 0);
  EXPECT_EQ(m.bin(0.124), 0);
  EXPECT_EQ(m.bin(0.126), 1);
  const Rgb a = m.at(2.0), b = m.bin_colour(4);
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.b, b.b);
  EXPECT_THROW(ColourMap(1), InputError);
  // The same construction at any resolution: its ends agree.
  const ColourMap fine(1024);
  EXPECT_NEAR(fine.at(1).r, ColourMap::distortion().at(1).r, 1e-12);
  EXPECT_NEAR(fine.at(0).g, ColourMap::distortion().at(0).g, 1e-12);
}

TEST(ColourMap, NormalizeAndMix) {
  EXPECT_DOUBLE_EQ(normalized(1.0, 1.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(normalized(2.0, 1.0, 3.0), 0.5);
  EXPECT_DOUBLE_EQ(normalized(3.0, 1.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(normalized(1e9, 1.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(normalized(-1, 1.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(normalized(std::nan(""), 1.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(normalized(INFINITY, 1.0, 3.0), 1.0);
  const Rgb a{0.2, 0.4, 0.6}, w{1, 1, 1};
  const Rgb q = mix(a, w, 0.25);
  EXPECT_DOUBLE_EQ(q.r, 0.4);
  EXPECT_DOUBLE_EQ(q.g, 0.55);
  EXPECT_DOUBLE_EQ(q.b, 0.7);
  EXPECT_DOUBLE_EQ(mix(a, w, 0).g, 0.4);
  EXPECT_DOUBLE_EQ(mix(a, w, 2).g, 1.0);
}

}  // namespace

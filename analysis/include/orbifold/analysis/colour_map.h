#pragma once
// Colour maps for pictures: a perceptual sequential map (CIE LCh, lightness falling linearly) for
// face values such as conformal distortion, value normalization and mixing. Pure functions, no
// drawing; render.h and any new picture use them.
#include <vector>

namespace orb {

struct Rgb {
  double r = 0, g = 0, b = 0;  ///< sRGB components in [0, 1]
};

/// CIE L*a*b* (D65 white, L in [0, 100]) to sRGB, each component clamped to [0, 1].
Rgb lab_to_srgb(double L, double a, double b);

/// Relative luminance of an sRGB colour (0 black .. 1 white).
double luminance(const Rgb& c);

/// a + t (b - a) per component, t clamped to [0, 1].
Rgb mix(const Rgb& a, const Rgb& b, double t);

/// (v - lo) / (hi - lo) clamped to [0, 1]; 0 for NaN. Precondition: lo < hi.
double normalized(double v, double lo, double hi);

/// A sequential colour map sampled into `bins` colours: at(0) is the lightest colour (a pale
/// cream), at(1) the darkest (a dark red); luminance falls monotonically in between.
class ColourMap {
public:
  explicit ColourMap(int bins = 256);  ///< throws InputError unless 2 <= bins <= 65536
  int bins() const { return bins_; }
  Rgb at(double t) const;     ///< t clamped to [0, 1]; NaN gives at(0)
  int bin(double t) const;    ///< the bin of t (0 .. bins-1), as at() uses it
  Rgb bin_colour(int i) const;  ///< colour of bin i (clamped to the range)
  static const ColourMap& distortion();  ///< the map of every distortion picture (256 bins)

private:
  int bins_;
  std::vector<Rgb> table_;
};

/// Categorical colours shared by the 2D and 3D pictures, so a seam or a mark has the same colour
/// in both. seam_colour(i): seam pair i (both sides of a cut; 8 saturated colours, none near the
/// distortion map's cream-to-red, repeating after 8); mirror_colour(): mirror sides; mark_colour(k):
/// the k-th mark (6 colours, repeating). Negative arguments count as 0.
Rgb seam_colour(int i);
Rgb mirror_colour();
Rgb mark_colour(int k);
int seam_colour_count();  ///< 8
int mark_colour_count();  ///< 6

}  // namespace orb

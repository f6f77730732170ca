#pragma once
// Pictures of an embedding in the plane: PNG (Cairo image surface) and SVG (Cairo SVG surface).
#include <string>
#include <vector>
#include <Eigen/Core>
#include "orbifold/analysis/colour_map.h"
#include "orbifold/core/mesh.h"
#include "orbifold/groups/isometry.h"

namespace orb {

struct PictureOptions {
  int width = 1200;               ///< pixels (PNG) / points (SVG); height follows the aspect ratio
  bool draw_edges = true;         ///< mesh edges as thin dark lines (skipped above max_edges faces)
  int max_edge_faces = 200000;
  /// Edges are drawn only when their mean length on the picture is at least this many pixels
  /// (shorter ones only tint the fills grey; a tiling's images shrink its edges below it).
  double min_edge_pixels = 2.0;
  /// PNG drawn the previous way, the reference the default is tested and benchmarked against:
  /// fills as Cairo paths, one per colour class and image (faces x images path segments), edges
  /// as Cairo strokes, and Cairo's PNG writer. Default: the faces rasterized once at the picture's resolution
  /// (analysis/plane_raster.h), a tiling's images stamped from that raster under the group's
  /// isometries (or rasterized again when faces are large on the picture), the edges drawn into
  /// the same pixels (plane_raster.h draw_segments), png_encode.h.
  bool cairo_reference = false;
  double distortion_cap = 3.0;    ///< colour scale for face values: 1 (white/blue) .. cap (red)
  std::string title;              ///< drawn at the top left if non-empty
  /// What face_value measures, written beside the colour bar ("" = no label).
  std::string value_label = "conformal distortion (sigma_max / sigma_min)";
  bool valid(std::string* why) const;
};

/// A coloured polyline in the plane (a seam of the cut disk, a mirror side).
struct Polyline2 {
  std::vector<Eigen::Vector2d> points;
  Rgb colour;
};

/// What to draw. uv: #UV by 2 positions; F: #F by 3 indices into uv; face_value: #F (e.g.
/// conformal distortion sigma_max/sigma_min, >= 1) or empty for a flat colour; flipped faces
/// (negative signed area) are drawn in black. tile: polygon outline (CCW); marks: points to circle
/// with labels. elements: group elements whose images of the mesh are also drawn (tiling picture;
/// the identity draws the embedding itself, others are drawn lighter). seams: polylines drawn over
/// every image (thick on the embedding itself, thin on the others). mark_colours: empty, or one
/// fill colour per mark (default white).
struct Picture {
  const RowMat2d* uv = nullptr;
  const RowMat3i* F = nullptr;
  Eigen::VectorXd face_value;
  std::vector<Eigen::Vector2d> tile;
  std::vector<std::pair<Eigen::Vector2d, std::string>> marks;
  std::vector<Isometry> elements;  ///< empty = identity only
  std::vector<Polyline2> seams;
  std::vector<Rgb> mark_colours;
};

/// Loads the font the pictures' text is drawn in (fontconfig's first use costs about 30 ms), so
/// that a picture drawn later does not wait for it; e.g. on another thread while a solve runs.
/// Thread-safe; without effect on any picture's pixels.
void preload_picture_fonts();

/// Writes PNG and/or SVG (either path may be empty) atomically (temp name + rename).
/// Throws IOError if a file cannot be written, InputError on inconsistent sizes.
void write_picture(const Picture& pic, const PictureOptions& opt, const std::string& png_path,
                   const std::string& svg_path);

}  // namespace orb

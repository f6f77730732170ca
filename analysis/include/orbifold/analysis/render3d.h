#pragma once
// 3D pictures of a mesh: a software rasterizer (z-buffer, supersampled anti-aliasing, flat
// shading with a head light) writing PNG through Cairo. The surface is coloured by a per-face or
// per-vertex value (a colour map), or textured through corner UVs (checkerboard or an image);
// marks are drawn as spheres and cut paths as tubes, in the same depth buffer.
#include <cstdint>
#include <string>
#include <vector>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include "orbifold/analysis/colour_map.h"
#include "orbifold/core/mesh.h"

namespace orb {

/// A pinhole camera (fov_deg > 0, vertical field of view) or an orthographic one (fov_deg == 0,
/// showing ortho_height world units vertically). Looks from eye at target, `up` roughly up.
struct Camera {
  Eigen::Vector3d eye{0, 0, 3}, target{0, 0, 0}, up{0, 1, 0};
  double fov_deg = 30;
  double ortho_height = 2;
  bool valid(std::string* why) const;  ///< finite, eye != target, up not along the view, fov in [0, 120)
};

/// Unit direction from the target towards the eye: azimuth around +y from +z, elevation above
/// the xz plane (degrees); (0, 0) looks along -z (the eye on +z).
Eigen::Vector3d view_direction(double azimuth_deg, double elevation_deg);

/// A camera looking along -dir at the bounding box centre of the points (#V by 3), far enough
/// that their bounding sphere fits in a picture of the given aspect (width / height) with a small
/// margin; up = +y unless dir is (nearly) vertical, then -z. Throws InputError on no points.
Camera fit_camera(const RowMat3d& points, const Eigen::Vector3d& dir, double fov_deg, double aspect);

struct Sphere3 {
  Eigen::Vector3d centre;
  double radius = 0;  ///< > 0
  Rgb colour;
};

/// A tube of constant radius along a polyline (#points >= 2), with round joints.
struct Tube3 {
  std::vector<Eigen::Vector3d> points;
  double radius = 0;  ///< > 0
  Rgb colour;
};

/// An RGB image, row-major from the top left, 3 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3
  Rgb at(int x, int y) const;     ///< precondition: inside
};

/// What to draw. V: #V by 3, F: #F by 3 (indices into V). At most one colouring:
///  face_value (#F), vertex_value (#V, interpolated, then mapped), or uv + uv_faces (#F by 3
///  indices into uv, one UV per corner: a checkerboard, or `texture` when it is set); none = a
///  flat colour. NaN values are drawn grey.
struct Scene3d {
  const RowMat3d* V = nullptr;
  const RowMat3i* F = nullptr;
  Eigen::VectorXd face_value;
  Eigen::VectorXd vertex_value;
  const RowMat2d* uv = nullptr;
  const RowMat3i* uv_faces = nullptr;
  const Image* texture = nullptr;  ///< repeated with period 1 in u and v (v up)
  std::vector<Sphere3> spheres;
  std::vector<Tube3> tubes;
};

struct Render3dOptions {
  int width = 1200, height = 900;  ///< pixels
  int supersample = 3;              ///< samples per pixel along each axis (1 = no anti-aliasing)
  bool auto_camera = true;          ///< fit_camera(V, view_direction(azimuth, elevation), fov)
  double azimuth_deg = 0, elevation_deg = 15, fov_deg = 30;
  Eigen::Vector3d view_dir = Eigen::Vector3d::Zero();  ///< non-zero: the fitted camera's direction instead of azimuth/elevation
  Camera camera;                    ///< used when !auto_camera
  double value_lo = 1, value_hi = 3;  ///< value range mapped onto the colour map (lo < hi)
  const ColourMap* colour_map = nullptr;  ///< nullptr = ColourMap::distortion()
  double checker_cells = 8;         ///< checkerboard cells per UV unit
  Rgb checker_a{0.96, 0.96, 0.96}, checker_b{0.20, 0.36, 0.62};
  Rgb flat{0.80, 0.82, 0.86};       ///< surface colour without a field
  Rgb background{1, 1, 1};
  /// Lighting: colour x (ambient + diffuse |n . l|), l a head light from the upper left
  /// (camera space (-0.35, 0.45, 1) normalized); faces are lit from both sides.
  double ambient = 0.35, diffuse = 0.65;
  int threads = 0;                  ///< 0 = hardware threads (at most 8); the image does not depend on it
  bool valid(std::string* why) const;
};

/// Unit vector towards the head light in camera space (x right, y up, z towards the eye).
Eigen::Vector3d head_light();

/// Renders the scene. Triangles with a vertex behind the near plane are not drawn.
/// Throws InputError on bad options or inconsistent sizes / out-of-range indices / non-finite
/// positions.
Image render_scene(const Scene3d& scene, const Render3dOptions& opt);

/// Writes the image as PNG atomically (temp name + rename). Throws IOError.
void write_png(const Image& img, const std::string& path);

}  // namespace orb

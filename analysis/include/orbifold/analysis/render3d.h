#pragma once
// 3D pictures of a mesh: a software rasterizer (z-buffer, supersampled anti-aliasing, flat
// shading with a head light). The surface is coloured by a per-face or per-vertex value (a
// colour map), or textured through corner UVs (checkerboard or an image); marks are drawn as
// spheres and cut paths as tubes, in the same depth buffer. The geometry is rasterized once
// (SceneRaster) and shaded per colouring.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/image.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/name_table.h"

namespace orb {

/// A pinhole camera (fov_deg > 0, vertical field of view) or an orthographic one (fov_deg == 0,
/// showing ortho_height world units vertically). Looks from eye at target, `up` roughly up.
struct Camera {
  Eigen::Vector3d eye{0, 0, 3}, target{0, 0, 0}, up{0, 1, 0};
  double fov_deg = 30;
  double ortho_height = 2;
  bool valid(std::string* why) const;  ///< finite, eye != target, up not along the view, fov in [0, 120)
};

/// The world axis that points up in a picture (meshes are y-up or z-up by convention).
enum class UpAxis { Y, Z, X, NegY, NegZ, NegX };
const char* to_string(UpAxis a);  ///< "y", "z", "x", "-y", "-z", "-x"
const std::vector<UpAxis>& all_up_axes();
UpAxis up_axis_from_string(const std::string& s);  ///< inverse of to_string; throws InputError listing the names
template <> const NameTable<UpAxis>& name_table<UpAxis>();  ///< core/name_table.h

/// The view frame of an up axis: rows side, up, front, a rotation (det 1). Y: (x, y, z);
/// Z: (x, z, -y) (the front view looks along +y); the others likewise.
Eigen::Matrix3d up_frame(UpAxis up);

/// Unit direction from the target towards the eye: azimuth around the up axis from its front,
/// elevation above the plane normal to it (degrees). With up = Y, (0, 0) looks along -z (the eye
/// on +z) and azimuth 90 puts the eye on +x; with up = Z, (0, 0) puts the eye on -y.
Eigen::Vector3d view_direction(double azimuth_deg, double elevation_deg, UpAxis up = UpAxis::Y);

/// A camera looking along -dir at the bounding box centre of the points (#V by 3), far enough
/// that their bounding sphere fits in a picture of the given aspect (width / height) with a small
/// margin; up = the up axis unless dir is (nearly) along it, then minus its front (up_frame).
/// Throws InputError on no points.
Camera fit_camera(const RowMat3d& points, const Eigen::Vector3d& dir, double fov_deg, double aspect,
                  UpAxis up = UpAxis::Y);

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
  bool round_joints = true;  ///< a sphere at every point (false: bare cylinders, for many short tubes)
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
  bool auto_camera = true;          ///< fit_camera(V, view_direction(azimuth, elevation, up), fov, up)
  double azimuth_deg = 0, elevation_deg = 15, fov_deg = 30;
  UpAxis up = UpAxis::Y;            ///< the world axis drawn upwards (and azimuth turns around)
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
  /// The mesh is closed and the eye outside it: faces turned away from the eye are hidden behind
  /// the others and are not drawn (half the rasterization; the same image). The outward side is
  /// read off the sign of the enclosed volume. Leave false for open meshes or an eye inside.
  bool closed_surface = false;
  bool valid(std::string* why) const;
};

/// Unit vector towards the head light in camera space (x right, y up, z towards the eye).
Eigen::Vector3d head_light();

/// Renders the scene: shade_scene(rasterize_scene(scene, opt), scene, opt). Triangles with a
/// vertex behind the near plane are not drawn. Throws InputError on bad options or inconsistent
/// sizes / out-of-range indices / non-finite positions.
Image render_scene(const Scene3d& scene, const Render3dOptions& opt);

/// The supersampled triangle-id buffer of a scene's geometry (V, F, spheres, tubes) seen through
/// the camera of the options (width, height, supersample, camera, closed_surface), with what
/// shading needs (projected vertices). Rasterize once, shade several colourings of the same mesh
/// (render.png and render_uv.png). Refers to the scene's V and F: keep them alive and unchanged.
class SceneRaster {
 public:
  struct Impl;
  SceneRaster() = default;

 private:
  std::shared_ptr<const Impl> impl_;
  friend SceneRaster rasterize_scene(const Scene3d&, const Render3dOptions&);
  friend Image shade_scene(const SceneRaster&, const Scene3d&, const Render3dOptions&);
};

/// The raster of the scene's geometry (its colouring is ignored). Throws as render_scene.
SceneRaster rasterize_scene(const Scene3d& scene, const Render3dOptions& opt);

/// The picture of `scene` coloured and lit by `opt`, from the raster of the same geometry (the
/// same V and F objects, equal spheres and tubes but for their colours) and the same size,
/// supersample, camera and closed_surface: the pixels of render_scene(scene, opt). Throws
/// InputError when they differ, or as render_scene.
Image shade_scene(const SceneRaster& raster, const Scene3d& scene, const Render3dOptions& opt);

/// The camera render_scene uses for the scene: opt.camera, or the fitted one. Throws as render_scene.
Camera scene_camera(const Scene3d& scene, const Render3dOptions& opt);

/// Where p lands in a width x height picture taken by cam: pixel coordinates (x right, y down;
/// pixel (i, j) covers [i, i+1) x [j, j+1)) and the depth along the view (> 0 in front).
Eigen::Vector3d project_to_pixel(const Camera& cam, const Eigen::Vector3d& p, int width, int height);

}  // namespace orb

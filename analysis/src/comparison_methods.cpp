#include "orbifold/analysis/comparison_methods.h"
#include <cmath>
#include "orbifold/analysis/affine_fix.h"
#include "orbifold/analysis/cetm.h"
#include "orbifold/embeddings/measure.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/tutte_fixed_boundary.h"

namespace orb {

TriMesh cut_disk_mesh(const TriMesh& input, const EmbedResult& r) {
  return to_trimesh(r.cut.cut, r.mesh(input));
}

std::vector<int> tile_corner_vertices(const EmbedResult& r) {
  ORB_ASSERT(!r.cut.cut.boundary_loops.empty(), "an orbifold cut disk has a boundary loop");
  const std::vector<int>& loop = r.cut.cut.boundary_loops.front();
  std::vector<int> out;
  for (int p : r.cut.corner_position) {
    ORB_ASSERT(p >= 0 && p < static_cast<int>(loop.size()), "tile corner off the boundary loop");
    out.push_back(loop[static_cast<size_t>(p)]);
  }
  return out;
}

TutteOptions tutte_options_like(const EmbedOptions& o, BoundaryShape b) {
  TutteOptions t;
  t.weights = o.weights;
  t.negative_weights = o.negative_weights;
  t.boundary = b;
  t.solver = o.solver;
  t.cg_tolerance = o.cg_tolerance;
  t.amg_min_unknowns = o.amg_min_unknowns;
  t.amg = o.amg;
  t.ordering = o.ordering;
  t.memory_budget_mb = o.memory_budget_mb;
  t.max_residual = o.max_residual;
  return t;
}

namespace {

template <class R>
MethodResult owned(R r) { return std::make_shared<const R>(std::move(r)); }

/// The fixed-boundary map of the orbifold cut disk: the square with the tile's 4 corners at its
/// corners when the tile has 4 vertices (else by arc length), or the circle.
ParameterizationResult fixed_boundary(const MethodInput& in, BoundaryShape b) {
  TutteOptions t = tutte_options_like(in.options, b);
  if (b == BoundaryShape::Square) {
    const std::vector<int> corners = tile_corner_vertices(in.orbifold);
    if (corners.size() == 4) t.square_corners = corners;
  }
  ParameterizationResult r = tutte_fixed_boundary(in.cut_mesh, t);
  r.method = std::string("tutte-fixed-") + to_string(b);
  return r;
}

/// The orbifold result post-multiplied by the type (iv) LSCM affine fix (with the run's
/// shape_fix_weights): with shape_fix off in the run, the pair orbifold / orbifold-affine-fix is
/// Fig 11's before / after.
ParameterizationResult orbifold_affine_fix(const MethodInput& in) {
  ParameterizationResult r = in.orbifold;
  const AffineFixResult fix = lscm_affine_fix(in.cut_mesh.V, in.cut_mesh.F, r.uv, r.uv_faces, in.options.shape_fix_weights);
  r.method = "orbifold-tutte+affine-fix";
  r.uv = fix.uv;
  r.options["affine_fix"] = {{"L", {{fix.L(0, 0), fix.L(0, 1)}, {fix.L(1, 0), fix.L(1, 1)}}},
                             {"weights", to_string(in.options.shape_fix_weights)},
                             {"lscm_before", fix.lscm_before},
                             {"lscm_after", fix.lscm_after}};
  const FaceDistortion d = face_conformal_distortion(in.cut_mesh.V, in.cut_mesh.F, r.uv, r.uv_faces);
  r.distortion = d.per_face;
  r.distortion_mean = d.mean;
  r.distortion_max = d.max;
  return r;
}

std::vector<Eigen::Vector2d> tile_outline(const MethodInput& in, const Eigen::Matrix2d& L) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& v : in.orbifold.tile.vertices) out.push_back(L * v.pos);
  return out;
}

std::vector<Eigen::Vector2d> square_outline(const MethodInput&, const ParameterizationResult&) {
  return {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
}

std::vector<Eigen::Vector2d> circle_outline(const MethodInput&, const ParameterizationResult&) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < 180; ++i) out.push_back({std::cos(i * M_PI / 90), std::sin(i * M_PI / 90)});
  return out;
}

Eigen::Matrix2d affine_fix_of(const ParameterizationResult& r) {
  Eigen::Matrix2d L = Eigen::Matrix2d::Identity();
  if (r.options.contains("affine_fix")) {
    const auto& m = r.options["affine_fix"]["L"];
    L << m[0][0].get<double>(), m[0][1].get<double>(), m[1][0].get<double>(), m[1][1].get<double>();
  }
  return L;
}

/// CETM on the orbifold result's cut (analysis/cetm.h) with the given minimizer.
MethodResult cetm_method(const MethodInput& in, CetmMinimizer m) {
  CetmOptions o;
  o.minimizer = m;
  return owned(cetm_on_cut(in.orbifold.mesh(in.mesh), in.group, in.orbifold.cut, o));
}

/// The tile as laid out by a method that places the tile's vertices itself (CETM's own shape).
std::vector<Eigen::Vector2d> corner_outline(const MethodInput& in, const ParameterizationResult& r) {
  std::vector<Eigen::Vector2d> out;
  for (int c : tile_corner_vertices(in.orbifold)) out.push_back(r.uv.row(c).transpose());
  return out;
}

}  // namespace

const std::vector<ComparisonMethod>& comparison_methods() {
  static const std::vector<ComparisonMethod> methods = {
      {"orbifold", "the orbifold Tutte embedding (the run's group, marks and options)",
       [](const MethodInput& in) { return MethodResult(MethodResult(), &in.orbifold); },
       [](const MethodInput& in, const ParameterizationResult&) { return tile_outline(in, Eigen::Matrix2d::Identity()); }},
      {"fixed-square",
       "Tutte map of the same cut disk, boundary fixed to a square by arc length (the tile's 4 corners at its corners)",
       [](const MethodInput& in) { return owned(fixed_boundary(in, BoundaryShape::Square)); }, square_outline},
      {"fixed-circle", "Tutte map of the same cut disk, boundary fixed to a circle by arc length",
       [](const MethodInput& in) { return owned(fixed_boundary(in, BoundaryShape::Circle)); }, circle_outline},
      {"orbifold-affine-fix",
       "the orbifold result after the type (iv) LSCM affine fix (analysis/affine_fix.h); with shape_fix false: Fig 11",
       [](const MethodInput& in) { return owned(orbifold_affine_fix(in)); },
       [](const MethodInput& in, const ParameterizationResult& r) { return tile_outline(in, affine_fix_of(r)); }},
      {"cetm", "CETM (Springborn et al. 2008, analysis/cetm.h) on the same cut, Newton; Fig 12",
       [](const MethodInput& in) { return cetm_method(in, CetmMinimizer::Newton); }, corner_outline},
      {"cetm-ceres", "CETM on the same cut with Ceres as the minimizer",
       [](const MethodInput& in) { return cetm_method(in, CetmMinimizer::Ceres); }, corner_outline},
  };
  return methods;
}

const std::vector<std::string>& default_comparison_methods() {
  static const std::vector<std::string> names = {"orbifold", "fixed-square", "fixed-circle"};
  return names;
}

const ComparisonMethod& find_comparison_method(const std::string& name) {
  std::string names;
  for (const auto& m : comparison_methods()) {
    if (m.name == name) return m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  throw InputError("unknown method '" + name + "' (valid: " + names + ")");
}

}  // namespace orb

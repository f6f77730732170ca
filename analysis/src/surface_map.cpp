#include "orbifold/analysis/surface_map.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include "orbifold/analysis/point_location.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/progress.h"
#include "orbifold/core/refine.h"
#include "orbifold/groups/group_elements.h"

namespace orb {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool has_mirrors(const WallpaperGroup& g) {
  for (const Tile& t : g.tiles)
    for (const TileSide& s : t.sides)
      if (s.kind == SideKind::Mirror) return true;
  return false;
}

Eigen::Vector2d tile_centroid(const Tile& t) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& v : t.vertices) c += v.pos;
  return t.vertices.empty() ? c : Eigen::Vector2d(c / static_cast<double>(t.vertices.size()));
}

double max_distance(const RowMat2d& uv, const Eigen::Vector2d& c) {
  double r = 0;
  for (int i = 0; i < uv.rows(); ++i) r = std::max(r, (Eigen::Vector2d(uv.row(i)) - c).norm());
  return r;
}
}  // namespace

bool SurfaceMapOptions::valid(std::string* why) const {
  std::string w;
  if (!embed.valid(&w)) {
    if (why) *why = "embed options: " + w;
    return false;
  }
  if (!(locate_tolerance >= 0 && locate_tolerance < 0.1)) {
    if (why) *why = "locate_tolerance must be in [0, 0.1), found " + std::to_string(locate_tolerance);
    return false;
  }
  return true;
}

SurfacePoint MappedSurface::point_of(int f_cut, const Eigen::Vector3d& l) const {
  const RowMat3i& Fc = embedding.uv_faces;
  const int nv = mesh.num_vertices();
  const int parent = parent_face.empty() ? f_cut : parent_face[static_cast<size_t>(f_cut)];
  SurfacePoint p;
  p.face = parent;
  for (int j = 0; j < 3; ++j) {
    const int r = embedding.cut.cut.orig[static_cast<size_t>(Fc(f_cut, j))];
    const auto add = [&](int v, double w) {
      int k = 0;
      while (k < 3 && mesh.F(parent, k) != v) ++k;
      ORB_ASSERT(k < 3, "surface map: a refined face's vertex is not on its parent face");
      p.bary(k) += w;
    };
    if (r < nv) {
      add(r, l(j));
    } else {
      const auto& e = split_edge.at(static_cast<size_t>(r - nv));
      add(e[0], 0.5 * l(j));
      add(e[1], 0.5 * l(j));
    }
  }
  return p;
}

Eigen::Vector3d MappedSurface::position(const SurfacePoint& p) const {
  if (p.face < 0) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) x += p.bary(k) * mesh.V.row(mesh.F(p.face, k)).transpose();
  return x;
}

double MappedSurface::diagonal() const {
  if (mesh.num_vertices() == 0) return 0;
  return (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
}

MappedSurface embed_for_map(const TriMesh& m, const WallpaperGroup& group, const std::vector<int>& marks,
                            const EmbedOptions& options) {
  MappedSurface s;
  s.mesh = m;
  s.refined = m;
  if (options.split_boundary_chords && has_mirrors(group))
    split_boundary_chords(s.refined, &s.parent_face, &s.split_edge);
  if (s.parent_face.empty()) {
    s.parent_face.resize(static_cast<size_t>(m.num_faces()));
    for (int f = 0; f < m.num_faces(); ++f) s.parent_face[static_cast<size_t>(f)] = f;
  }
  EmbedOptions o = options;
  o.shape_fix = false;
  s.embedding = embed(s.refined, group, marks, o);
  // embed() splits nothing more (every chord is split), so the cut refers to `refined`.
  ORB_ASSERT(s.embedding.added_vertices == 0, "surface map: embed() split chords of a refined mesh");
  return s;
}

nlohmann::json MapDirection::to_json() const {
  return {{"vertices", image.size()},
          {"located", static_cast<long>(image.size()) - not_located},
          {"not_located", not_located},
          {"multiply_located", multiply_located},
          {"located_exactly_once", static_cast<long>(image.size()) - not_located - multiply_located},
          {"group_elements_searched", group_elements},
          {"locate_seconds", locate_seconds},
          {"check_seconds", check_seconds}};
}

MapDirection map_vertices(const MappedSurface& src, const MappedSurface& dst, double tolerance) {
  MapDirection out;
  const int nv = src.mesh.num_vertices();
  const EmbedResult& es = src.embedding;
  const EmbedResult& ed = dst.embedding;
  const Eigen::Vector2d c = tile_centroid(ed.tile);
  const double radius = max_distance(es.uv, c) + max_distance(ed.uv, c);
  auto t0 = Clock::now();
  const GroupPointLocator loc(ed.uv, ed.uv_faces, group_elements_near(ed.tile, radius));
  out.group_elements = static_cast<int>(loc.elements().size());
  out.image.assign(static_cast<size_t>(nv), SurfacePoint{});
  out.positions.setConstant(nv, 3, std::numeric_limits<double>::quiet_NaN());
  std::vector<Eigen::Vector2d> p(static_cast<size_t>(nv));
  for (int v = 0; v < nv; ++v) p[static_cast<size_t>(v)] = es.uv.row(es.cut.reference_copy[static_cast<size_t>(v)]);
  for (int v = 0; v < nv; ++v) {
    if (v % 4096 == 0) progress_fraction(0.5 * v / std::max(1, nv));
    const PlaneLocation l = loc.locate(p[static_cast<size_t>(v)], tolerance);
    if (!l.found) {
      ++out.not_located;
      continue;
    }
    SurfacePoint sp = dst.point_of(l.face, l.barycentric);
    sp.bary /= sp.bary.sum();
    out.image[static_cast<size_t>(v)] = sp;
    out.positions.row(v) = dst.position(sp).transpose();
  }
  out.locate_seconds = seconds_since(t0);
  t0 = Clock::now();
  const double same = 1e-7 * std::max(dst.diagonal(), 1e-300);
  for (int v = 0; v < nv; ++v) {
    if (v % 4096 == 0) progress_fraction(0.5 + 0.5 * v / std::max(1, nv));
    if (out.image[static_cast<size_t>(v)].face < 0) continue;
    const Eigen::Vector3d x = out.positions.row(v).transpose();
    for (const PlaneLocation& l : loc.locate_all(p[static_cast<size_t>(v)], tolerance)) {
      if ((dst.position(dst.point_of(l.face, l.barycentric)) - x).norm() > same) {
        ++out.multiply_located;
        break;
      }
    }
  }
  out.check_seconds = seconds_since(t0);
  progress_detail(std::to_string(nv - out.not_located) + " of " + std::to_string(nv) + " vertices located");
  return out;
}

namespace {

/// a -> b -> a at the vertices of `src`: interpolate the back map's vertex images on each image face.
MeasureStats round_trip(const MappedSurface& src, const MapDirection& there, const MappedSurface& dst,
                        const MapDirection& back) {
  const int nv = src.mesh.num_vertices();
  Eigen::VectorXd d(nv);
  const double diag = std::max(src.diagonal(), 1e-300);
  for (int v = 0; v < nv; ++v) {
    const SurfacePoint& sp = there.image[static_cast<size_t>(v)];
    if (sp.face < 0) {
      d(v) = std::numeric_limits<double>::infinity();
      continue;
    }
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) x += sp.bary(k) * back.positions.row(dst.mesh.F(sp.face, k)).transpose();
    d(v) = (x - src.mesh.V.row(v).transpose()).norm() / diag;
  }
  return measure_stats(d);
}

Eigen::Vector3d face_normal(const TriMesh& m, int f) {
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  return (b - a).cross(c - a);
}

}  // namespace

SurfaceMapResult compute_surface_map(const TriMesh& A, const TriMesh& B, const WallpaperGroup& group,
                                     const std::vector<int>& marks_a, const std::vector<int>& marks_b,
                                     const SurfaceMapOptions& options) {
  std::string why;
  if (!options.valid(&why)) throw InputError("invalid surface map options: " + why);
  if (marks_a.size() != marks_b.size())
    throw InputError("surface map: " + std::to_string(marks_a.size()) + " marks on A but " +
                     std::to_string(marks_b.size()) + " on B (each mark of A needs its partner on B)");
  const auto t_all = Clock::now();
  SurfaceMapResult r;
  auto t0 = Clock::now();
  r.a = embed_for_map(A, group, marks_a, options.embed);
  r.seconds_embed_a = seconds_since(t0);
  t0 = Clock::now();
  r.b = embed_for_map(B, group, marks_b, options.embed);
  r.seconds_embed_b = seconds_since(t0);
  r.times_a = r.a.embedding.times;
  r.times_b = r.b.embedding.times;
  progress_stage("locate a -> b");
  r.a_to_b = map_vertices(r.a, r.b, options.locate_tolerance);
  progress_stage("locate b -> a");
  r.b_to_a = map_vertices(r.b, r.a, options.locate_tolerance);
  progress_stage("map measures");
  t0 = Clock::now();
  for (size_t k = 0; k < marks_a.size(); ++k) {
    const Eigen::Vector3d fa = r.a_to_b.positions.row(marks_a[k]).transpose();
    const Eigen::Vector3d fb = r.b_to_a.positions.row(marks_b[k]).transpose();
    r.mark_error_a.push_back((fa - B.V.row(marks_b[k]).transpose()).norm() / std::max(r.b.diagonal(), 1e-300));
    r.mark_error_b.push_back((fb - A.V.row(marks_a[k]).transpose()).norm() / std::max(r.a.diagonal(), 1e-300));
  }
  r.round_trip_a = round_trip(r.a, r.a_to_b, r.b, r.b_to_a);
  r.round_trip_b = round_trip(r.b, r.b_to_a, r.a, r.a_to_b);
  // The piecewise-linear map from A's faces to the triangles spanned by their vertices' images,
  // each image triangle laid flat in its own plane (orientation: against B's face normal = reversed).
  const int nf = A.num_faces();
  RowMat2d uv(3 * nf, 2);
  RowMat3i Fuv(nf, 3);
  for (int f = 0; f < nf; ++f) {
    Eigen::Vector3d P[3];
    Eigen::Vector3d nb = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      P[k] = r.a_to_b.positions.row(A.F(f, k)).transpose();
      const int fb = r.a_to_b.image[static_cast<size_t>(A.F(f, k))].face;
      if (fb >= 0) nb += face_normal(B, fb).normalized();
    }
    const Eigen::Vector3d n = (P[1] - P[0]).cross(P[2] - P[0]);
    const Eigen::Vector3d e1 = (P[1] - P[0]).normalized();
    const Eigen::Vector3d e2 = n.normalized().cross(e1);
    const double s = n.dot(nb) < 0 ? -1.0 : 1.0;
    if (n.dot(nb) < 0) ++r.reversed_faces;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d q = P[k] - P[0];
      uv.row(3 * f + k) << q.dot(e1), s * q.dot(e2);
      Fuv(f, k) = 3 * f + k;
    }
  }
  r.distortion = face_measures(A.V, A.F, uv, Fuv);
  r.seconds_measures = seconds_since(t0);
  r.seconds_total = seconds_since(t_all);

  std::vector<std::string> problems;
  if (!r.a.embedding.usable()) problems.push_back("embedding of A: " + std::string(to_string(r.a.embedding.status)) + " (" + r.a.embedding.message + ")");
  if (!r.b.embedding.usable()) problems.push_back("embedding of B: " + std::string(to_string(r.b.embedding.status)) + " (" + r.b.embedding.message + ")");
  const auto count = [&](const MapDirection& d, const char* name) {
    if (d.not_located) problems.push_back(std::to_string(d.not_located) + " vertices of " + name + " not located");
    if (d.multiply_located) problems.push_back(std::to_string(d.multiply_located) + " vertices of " + name + " located twice (overlap)");
  };
  count(r.a_to_b, "A");
  count(r.b_to_a, "B");
  double mark_max = 0;
  for (double e : r.mark_error_a) mark_max = std::max(mark_max, std::isfinite(e) ? e : 1e300);
  for (double e : r.mark_error_b) mark_max = std::max(mark_max, std::isfinite(e) ? e : 1e300);
  if (mark_max > 1e-9) problems.push_back("marks do not map to their partners (error " + std::to_string(mark_max) + " of the diagonal)");
  if (!problems.empty()) {
    const bool embed_bad = !r.a.embedding.usable() || !r.b.embedding.usable();
    r.status = embed_bad && !r.a.embedding.usable() ? r.a.embedding.status
               : embed_bad                          ? r.b.embedding.status
                                                    : MapStatus::FlippedFaces;
    for (const auto& p : problems) r.message += (r.message.empty() ? "" : "; ") + p;
  }
  progress_end_stage();
  return r;
}

nlohmann::json SurfaceMapResult::to_json() const {
  using nlohmann::json;
  const auto stats_or_null = [](const MeasureStats& s) { return s.to_json(); };
  double mark_max = 0;
  for (double e : mark_error_a) mark_max = std::max(mark_max, e);
  for (double e : mark_error_b) mark_max = std::max(mark_max, e);
  json j = {
      {"status", to_string(status)},
      {"usable", status == MapStatus::Ok},
      {"message", message},
      {"group", a.embedding.group_conway},
      {"vertices", {{"a", a.mesh.num_vertices()}, {"b", b.mesh.num_vertices()}}},
      {"faces", {{"a", a.mesh.num_faces()}, {"b", b.mesh.num_faces()}}},
      {"a_to_b", a_to_b.to_json()},
      {"b_to_a", b_to_a.to_json()},
      {"marks", {{"error_a_to_b", mark_error_a}, {"error_b_to_a", mark_error_b}, {"max_error", mark_max},
                 {"relative_to", "bounding-box diagonal of the target"}}},
      {"round_trip", {{"a_b_a", stats_or_null(round_trip_a)}, {"b_a_b", stats_or_null(round_trip_b)},
                      {"relative_to", "bounding-box diagonal of the source"}}},
      {"distortion", measures_to_json(distortion)},
      {"reversed_faces", reversed_faces},
      {"embedding_a", a.embedding.to_json()},
      {"embedding_b", b.embedding.to_json()},
      {"timings_s", {{"embed_a", seconds_embed_a}, {"embed_b", seconds_embed_b}, {"measures", seconds_measures},
                     {"locate_a_to_b", a_to_b.locate_seconds}, {"locate_b_to_a", b_to_a.locate_seconds},
                     {"check_a_to_b", a_to_b.check_seconds}, {"check_b_to_a", b_to_a.check_seconds},
                     {"total", seconds_total}}},
  };
  return j;
}

}  // namespace orb

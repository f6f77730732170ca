// The orbifold-Tutte result and options as records: to_json (summary.json) and brief_report.
#include <cmath>
#include "orbifold/embeddings/mark_placement.h"
#include <sstream>
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/option_table.h"

namespace orb {

nlohmann::json to_json(const EmbedOptions& o) { return write_options(run_option_table(), o); }

namespace {
double finite_or(double x, double alt) { return std::isfinite(x) ? x : alt; }
}  // namespace

std::string EmbedResult::brief_report() const {
  std::ostringstream s;
  s.precision(4);
  s << method << " " << group_conway << " (" << group_iuc << "): " << to_string(status) << ", " << uv_faces.rows()
    << " faces, " << flipped_faces << " flipped, " << degenerate_faces << " degenerate, " << collapsed_faces << " collapsed; distortion mean "
    << distortion_mean << " max " << distortion_max << "; residuals harmonic " << residuals.harmonic << " twin "
    << residuals.twin << "; " << times.total << " s";
  s << "\n  " << unknowns << " unknowns, solver: " << (solver.empty() ? "none" : solver);
  if (solver_iterations > 0) s << " (" << solver_iterations << " iterations)";
  if (!message.empty()) s << "\n  " << message;
  return s.str();
}

nlohmann::json EmbedResult::to_json() const {
  nlohmann::json j = ParameterizationResult::to_json();
  j["group"] = {{"conway", group_conway}, {"iuc", group_iuc}, {"paper_type", group_paper_type}};
  j["tile"] = {{"name", cut.tile.name}, {"orientation_reversed", cut.orientation_reversed}, {"area", tile.area()}};
  nlohmann::json verts = nlohmann::json::array();
  for (const auto& v : tile.vertices) verts.push_back({{"role", v.role}, {"pos", {v.pos.x(), v.pos.y()}}});
  j["tile"]["vertices"] = verts;
  nlohmann::json roles = nlohmann::json::object();
  for (const auto& [name, v] : cut.role_vertex) roles[name] = v;
  j["roles"] = roles;
  // Where every mark actually went (read off the UVs): mark index, vertex, role, uv, tile point.
  nlohmann::json placed = nlohmann::json::array();
  for (const MarkPlacement& p : mark_placements(*this))
    placed.push_back({{"mark", p.index}, {"vertex", p.vertex}, {"role", p.role}, {"at_role", p.at_role},
                      {"uv", {p.uv.x(), p.uv.y()}}, {"tile_point", {p.tile_point.x(), p.tile_point.y()}},
                      {"error", p.error}});
  j["marks_placed"] = placed;
  j["weights"] = options.value("weights", "");
  j["negative_weight_policy"] = options.value("negative_weights", "");       // as requested
  j["negative_weight_policy_applied"] = orb::to_string(weight_stats.policy);  // after any fall-back
  j["negative_weight_fallback"] = weight_fallback;                           // why it fell back ("" = it did not)
  j["negative_cotan_edges"] = weight_stats.negative_edges;
  j["clamped_edges"] = weight_stats.clamped_edges;
  j["fell_back_to_mvc"] = weight_stats.fell_back_to_mvc;
  j["weights_symmetrized"] = weights_symmetrized;
  j["predicted_factor_mb"] = predicted_factor_mb;
  if (conditioning.computed || !conditioning.message.empty())
    j["conditioning"] = {{"computed", conditioning.computed},
                         {"converged", conditioning.converged},
                         {"lambda_min", conditioning.lambda_min},
                         {"lambda_max", conditioning.lambda_max},
                         {"condition_number", std::isfinite(conditioning.condition) ? nlohmann::json(conditioning.condition)
                                                                                     : nlohmann::json(nullptr)},
                         {"products", conditioning.products},
                         {"solves", conditioning.solves},
                         {"seconds", conditioning.seconds},
                         {"message", conditioning.message},
                         {"what", "extreme eigenvalues of the glued system solved (Spectra Lanczos; lambda_min "
                                  "through the factor's solves), in the normalized mesh (bounding-box diagonal 1)"}};
  j["added_vertices"] = added_vertices;
  j["cut_vertices"] = cut.cut.num_vertices();
  int seam_pairs = 0;
  for (const auto& s : cut.seams) seam_pairs += static_cast<int>(s.a.size());
  j["seam_vertex_pairs"] = seam_pairs;
  j["residuals"] = {{"twin", residuals.twin},         {"fixed", residuals.fixed},
                    {"mirror", residuals.mirror},     {"harmonic", residuals.harmonic},
                    {"area", residuals.area}};
  j["distortion"] = {{"area_weighted_mean", distortion_mean}, {"max", finite_or(distortion_max, -1)}};
  j["shape_fix"] = {{"applied", shape_fix_applied},
                    {"kind", orb::to_string(shape_fix_kind)},
                    {"map", {{shape_map(0, 0), shape_map(0, 1)}, {shape_map(1, 0), shape_map(1, 1)}}},
                    {"lscm_before", lscm_before},
                    {"lscm_after", lscm_after}};
  return j;
}

}  // namespace orb

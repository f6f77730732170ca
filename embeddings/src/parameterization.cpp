#include "orbifold/embeddings/parameterization.h"
#include <cmath>
#include <sstream>
#include "orbifold/core/errors.h"

namespace orb {

namespace {
double finite_or(double x, double alt) { return std::isfinite(x) ? x : alt; }
}  // namespace

double StageTimes::sum() const {
  return validate + cut + weights + assemble + analyze + factorize + solve + shape_fix + measure;
}

nlohmann::json StageTimes::to_json() const {
  return {{"validate", validate}, {"cut", cut},         {"weights", weights},
          {"assemble", assemble}, {"analyze", analyze}, {"factorize", factorize},
          {"solve", solve},       {"shape_fix", shape_fix}, {"measure", measure},
          {"total", total}};
}

std::string ParameterizationResult::brief_report() const {
  std::ostringstream s;
  s.precision(4);
  s << method << ": " << to_string(status) << ", " << uv_faces.rows() << " faces, " << flipped_faces << " flipped, "
    << degenerate_faces << " degenerate, " << collapsed_faces << " collapsed; distortion mean " << distortion_mean << " max " << distortion_max
    << "; harmonic residual " << harmonic_residual << "; " << times.total << " s";
  s << "\n  " << unknowns << " unknowns, solver: " << (solver.empty() ? "none" : solver);
  if (solver_iterations > 0) s << " (" << solver_iterations << " iterations)";
  if (!message.empty()) s << "\n  " << message;
  return s.str();
}

nlohmann::json ParameterizationResult::to_json() const {
  nlohmann::json j;
  j["method"] = method;
  j["options"] = options;
  j["status"] = to_string(status);
  j["usable"] = usable();
  j["message"] = message;
  j["uv_vertices"] = uv.rows();
  j["faces"] = uv_faces.rows();
  j["flipped_faces"] = flipped_faces;
  j["degenerate_faces"] = degenerate_faces;
  j["collapsed_faces"] = collapsed_faces;
  nlohmann::json fj = nlohmann::json::array();
  for (const MapWarning& w : findings) fj.push_back(w.to_json());
  j["findings"] = fj;
  j["distortion"] = {{"area_weighted_mean", distortion_mean}, {"max", finite_or(distortion_max, -1)}};
  j["harmonic_residual"] = harmonic_residual;
  j["unknowns"] = unknowns;
  j["solver"] = solver;
  j["solver_iterations"] = solver_iterations;
  j["solver_residual"] = solver_residual;
  j["timings_s"] = times.to_json();
  return j;
}

}  // namespace orb

// orbifold_weight_policies: every negative-cotan-weight policy on every closed genus-0 mesh of a
// mesh folder's MANIFEST.tsv (column sphere_clean = yes), one group, automatic marks. Prints the
// README table (mean K, max K, flips, collapsed-or-degenerate faces, time) and optionally JSON.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/apps/process_tuning.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"

namespace {

struct Args {
  std::string meshes;         // folder with MANIFEST.tsv
  std::string group = "442";
  std::string json;           // optional output file
  std::vector<std::string> only;  // restrict to these file names
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "orbifold_weight_policies: %s\n"
               "usage: orbifold_weight_policies --meshes DIR [--group 442] [--only a.obj,b.off] [--json OUT]\n",
               why.c_str());
  std::exit(1);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage(s + " needs a value");
      return argv[++i];
    };
    if (s == "--meshes") a.meshes = next();
    else if (s == "--group") a.group = next();
    else if (s == "--json") a.json = next();
    else if (s == "--only") {
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) a.only.push_back(t);
    } else usage("unknown option " + s);
  }
  if (a.meshes.empty()) usage("--meshes is required");
  return a;
}

/// File names of MANIFEST.tsv rows whose sphere_clean column is "yes".
std::vector<std::string> sphere_meshes(const std::string& dir) {
  std::ifstream in(dir + "/MANIFEST.tsv");
  if (!in) throw orb::IOError(dir + "/MANIFEST.tsv: cannot open");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '\t');) head.push_back(c);
  }
  int col = -1;
  for (size_t i = 0; i < head.size(); ++i) if (head[i] == "sphere_clean") col = static_cast<int>(i);
  if (col < 0) throw orb::IOError(dir + "/MANIFEST.tsv: no sphere_clean column");
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '\t');) cells.push_back(c);
    if (static_cast<int>(cells.size()) > col && cells[col] == "yes") out.push_back(cells[0]);
  }
  return out;
}

std::string fmt(double v, int prec) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}
std::string fmtg(double v) {
  char b[64];
  std::snprintf(b, sizeof b, v >= 1e4 ? "%.2e" : "%.4g", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  orb::tune_allocator(argv);
  const Args a = parse(argc, argv);
  try {
    const orb::WallpaperGroup& g = orb::find_group(a.group);
    auto files = sphere_meshes(a.meshes);
    if (!a.only.empty()) {
      std::vector<std::string> keep;
      for (const auto& f : files)
        for (const auto& o : a.only) if (f == o) keep.push_back(f);
      files = keep;
    }
    nlohmann::json rows = nlohmann::json::array();
    // Every policy on its own (no fall-back), then the policies that can flip with their
    // fall-back (EmbedOptions::flip_fallback) as the extra columns "keep+fallback".
    struct Column { orb::NegativeWeightPolicy p; bool fallback; std::string name; };
    std::vector<Column> cols;
    for (auto p : orb::all_negative_policies()) cols.push_back({p, false, orb::to_string(p)});
    for (auto p : orb::all_negative_policies())
      if (orb::can_flip(p)) cols.push_back({p, true, std::string(orb::to_string(p)) + "+fallback"});
    std::printf("| mesh | vertices | negative edges |");
    for (const auto& c : cols) std::printf(" %s |", c.name.c_str());
    std::printf("\n|---|---|---|");
    for (size_t i = 0; i < cols.size(); ++i) std::printf("---|");
    std::printf("\n");
    for (const auto& f : files) {
      const orb::TriMesh m = orb::read_mesh(a.meshes + "/" + f);
      std::vector<int> marks;
      try {
        marks = orb::suggest_marks(m, g);
      } catch (const orb::Error& e) {
        std::printf("| %s | %d | - | marks: %s |\n", f.c_str(), m.num_vertices(), e.what());
        continue;
      }
      std::string line;
      int negative = -1;
      for (const auto& col : cols) {
        orb::EmbedOptions o;
        o.negative_weights = col.p;
        o.flip_fallback = col.fallback;
        nlohmann::json j = {{"mesh", f}, {"vertices", m.num_vertices()}, {"group", g.conway},
                            {"policy", col.name}, {"marks", marks}};
        const auto t0 = std::chrono::steady_clock::now();
        try {
          const orb::EmbedResult r = orb::embed(m, g, marks, o);
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          negative = r.weight_stats.negative_edges;
          j.update({{"status", orb::to_string(r.status)}, {"negative_edges", negative},
                    {"clamped_entries", r.weight_stats.clamped_edges}, {"mean_K", r.distortion_mean},
                    {"max_K", std::isfinite(r.distortion_max) ? r.distortion_max : -1.0},
                    {"flipped", r.flipped_faces}, {"degenerate", r.degenerate_faces},
                    {"collapsed", r.collapsed_faces}, {"total_s", r.times.total},
                    {"wall_s", wall}, {"solver", r.solver}, {"applied", orb::to_string(r.weight_stats.policy)},
                    {"fallback", r.weight_fallback}});
          line += " " + fmt(r.distortion_mean, 3) + " / " +
                  (std::isfinite(r.distortion_max) ? fmtg(r.distortion_max) : std::string("inf")) + ", " +
                  std::to_string(r.flipped_faces) + " fl" +
                  (r.degenerate_faces ? ", " + std::to_string(r.degenerate_faces) + " deg" : std::string()) +
                  (r.collapsed_faces ? ", " + std::to_string(r.collapsed_faces) + " coll" : std::string()) + ", " +
                  fmt(wall, 2) + " s" + (r.weight_fallback.empty() ? "" : " (fell back)") + " |";
        } catch (const orb::Error& e) {
          j["error"] = e.what();
          line += std::string(" error: ") + e.what() + " |";
        }
        rows.push_back(j);
      }
      std::printf("| %s | %d | %d |%s\n", f.c_str(), m.num_vertices(), negative, line.c_str());
      std::fflush(stdout);
    }
    if (!a.json.empty()) {
      std::ofstream out(a.json);
      out << rows.dump(2) << "\n";
      if (!out) throw orb::IOError(a.json + ": cannot write");
    }
  } catch (const orb::Error& e) {
    std::fprintf(stderr, "orbifold_weight_policies: %s\n", e.what());
    return 2;
  }
  return 0;
}

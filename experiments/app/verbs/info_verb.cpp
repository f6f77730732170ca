// `orbifold info`: the mesh report (topology, manifoldness, problems), text or JSON.
#include "verb.h"
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include "cli_common.h"
#include "orbifold/core/io.h"

namespace orb::cli {
namespace {

int cmd_info(const std::string& path, bool as_json, bool do_repair, bool keep_largest) {
  PolyMesh p = read_poly_mesh(path);
  RepairLog log;
  if (do_repair) p = repaired(p, keep_largest, &log);
  const MeshReport r = make_report(p);
  if (as_json) {
    nlohmann::json j = {{"file", path}, {"vertices", r.vertices}, {"faces", r.faces}, {"edges", r.edges},
                        {"components", r.components}, {"boundary_loops", r.boundary_loops},
                        {"euler_characteristic", r.euler_characteristic}, {"genus", r.genus},
                        {"surface", to_string(r.surface)}, {"edge_manifold", r.edge_manifold},
                        {"vertex_manifold", r.vertex_manifold}, {"oriented", r.oriented}, {"orientable", r.orientable},
                        {"degenerate_faces", r.degenerate_faces}, {"non_triangle_faces", r.non_triangle_faces},
                        {"unreferenced_vertices", r.unreferenced_vertices}, {"clean", r.clean()},
                        {"problems", r.problems()}};
    if (do_repair) j["repairs"] = log.actions;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << path << "\n" << r.text();
  }
  std::cout.flush();
  if (r.clean()) return 0;
  std::fprintf(stderr, "orbifold: %s\n", problems_line(path, r, do_repair).c_str());
  return 2;
}

}  // namespace

Verb info_verb(CLI::App& app) {
  struct Args {
    std::string mesh;
    bool json = false, repair = false, largest = false;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("info", "Print the mesh report (topology, manifoldness, problems)");
  c->add_option("mesh", a->mesh, "mesh file (OBJ, OFF, PLY)")->required();
  c->add_flag("--json", a->json, "print JSON");
  auto* rep = c->add_flag("--repair", a->repair,
                          "report on the mesh after the safe repairs (weld duplicates, drop unreferenced "
                          "vertices, triangulate, orient); each repair is printed on stderr");
  c->add_flag("--keep-largest-component", a->largest, "with --repair: also keep only the largest component")->needs(rep);
  return {c, [a] { return cmd_info(a->mesh, a->json, a->repair, a->largest); }};
}

}  // namespace orb::cli

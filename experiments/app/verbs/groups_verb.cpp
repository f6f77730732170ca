// `orbifold groups`: the table of the 17 wallpaper groups, as text or JSON, optionally verified.
#include "verb.h"
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include "orbifold/groups/group_json.h"
#include "orbifold/groups/verify.h"

namespace orb::cli {
namespace {

int cmd_groups(bool as_json, bool verify) {
  if (as_json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& g : builtin_groups()) j.push_back(group_to_json(g));
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  int bad = 0;
  std::printf("%-6s %-7s %-5s %-17s %-28s %s\n", "IUC", "Conway", "type", "topology", "user marks", verify ? "verify" : "tile");
  for (const auto& g : builtin_groups()) {
    std::string extra;
    if (verify) {
      const GroupCheck c = verify_group(g);
      extra = c.ok ? "ok" : "FAILED: " + (c.failures.empty() ? std::string() : c.failures.front());
      if (!c.ok) ++bad;
    } else {
      extra = g.tiles.front().name + " (" + std::to_string(g.tiles.front().vertices.size()) + " corners)";
    }
    std::printf("%-6s %-7s %-5s %-17s %-28s %s\n", g.iuc.c_str(), g.conway.c_str(),
                g.paper_type ? std::to_string(g.paper_type).c_str() : "-", to_string(g.topology),
                g.marks_string().c_str(), extra.c_str());
  }
  if (verify) std::printf("%d of %zu groups pass\n", static_cast<int>(builtin_groups().size()) - bad, builtin_groups().size());
  return bad ? 2 : 0;
}

}  // namespace

Verb groups_verb(CLI::App& app) {
  struct Args {
    bool json = false, verify = false;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("groups", "List the 17 wallpaper groups and what each needs");
  c->add_flag("--json", a->json, "export the group table as JSON");
  c->add_flag("--verify", a->verify, "check every built-in group's tile data");
  return {c, [a] { return cmd_groups(a->json, a->verify); }};
}

}  // namespace orb::cli

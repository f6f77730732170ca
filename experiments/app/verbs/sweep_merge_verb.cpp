// `orbifold sweep-merge`: the tables of several sweep folders (shards) as one folder.
#include "verb.h"
#include <cstdio>
#include <memory>
#include "orbifold/experiments/sweep.h"

namespace orb::cli {

Verb sweep_merge_verb(CLI::App& app) {
  struct Args {
    std::vector<std::string> dirs;
    std::string out;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("sweep-merge", "Merge the tables of sweep folders (e.g. shards) into one sweep folder");
  c->add_option("folders", a->dirs, "sweep folders (each holds sweep.rows.jsonl)")->required();
  c->add_option("--out,-o", a->out, "the merged sweep folder")->required();
  add_force_flag(c, a->force);
  return {c, [a] {
            const auto rows = merge_sweeps(a->dirs, a->out, a->force);
            int ok = 0;
            for (const auto& r : rows) ok += r.status == "ok";
            std::printf("sweep-merge: %zu folders, %zu rows, %d ok; table in %s/sweep.csv\n", a->dirs.size(), rows.size(), ok,
                        a->out.c_str());
            return 0;
          }};
}

}  // namespace orb::cli

// `orbifold options`: every run and output option (JSON key, flag, type, default) as the README's markdown table.
#include "verb.h"
#include <cstdio>
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/outputs.h"

namespace orb::cli {
namespace {

/// The option tables as the README's markdown list (`orbifold options`).
int cmd_options() {
  std::printf("| JSON key | `embed` flag | type | default | what |\n|---|---|---|---|---|\n");
  auto cell = [](std::string t) {
    for (size_t i = 0; (i = t.find('|', i)) != std::string::npos; i += 2) t.insert(i, "\\");
    return t;
  };
  auto row = [&](const std::string& key, const auto& s) {
    std::printf("| `%s` | `%s` | %s | `%s` | %s |\n", key.c_str(), s.first_flag().c_str(), cell(s.type).c_str(),
                default_text(s).c_str(), cell(s.help).c_str());
  };
  for (const auto& s : run_option_table()) row(s.key, s);
  for (const auto& s : output_option_table()) row("outputs." + s.key, s);
  return 0;
}

}  // namespace

Verb options_verb(CLI::App& app) {
  auto* c = app.add_subcommand("options", "Print every run and output option (JSON key, flag, type, default) as markdown");
  return {c, [] { return cmd_options(); }};
}

}  // namespace orb::cli

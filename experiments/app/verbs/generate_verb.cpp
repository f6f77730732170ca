// `orbifold generate`: write a generated mesh (sphere, torus, annulus, ...) to a file.
#include "verb.h"
#include <map>
#include <memory>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"

namespace orb::cli {

Verb generate_verb(CLI::App& app) {
  struct Args {
    std::string name, out;
    std::vector<std::string> params;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("generate", "Write a generated mesh to a file");
  c->add_option("name", a->name, "generator name")->required();
  c->add_option("--param,-p", a->params, "key=value parameters");
  c->add_option("--out,-o", a->out, "output mesh file")->required();
  return {c, [a] {
            std::map<std::string, double> params;
            for (const auto& kv : a->params) {
              const auto eq = kv.find('=');
              if (eq == std::string::npos) throw InputError("--param: expected key=value, found '" + kv + "'");
              try {
                params[kv.substr(0, eq)] = std::stod(kv.substr(eq + 1));
              } catch (...) {
                throw InputError("--param " + kv + ": value is not a number");
              }
            }
            write_mesh(a->out, make_generated(a->name, params));
            return 0;
          }};
}

}  // namespace orb::cli

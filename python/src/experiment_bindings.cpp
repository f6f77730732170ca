// Experiments: orbifold.run_experiment (experiments/experiment.h), an experiment JSON file or dict
// run into an output folder exactly as `orbifold run` does.
#include <pybind11/stl.h>
#include "bindings.h"
#include "json_convert.h"
#include "orbifold/experiments/experiment.h"

namespace py = pybind11;

namespace orbpy {

void bind_experiments(py::module_& m) {
  m.def(
      "run_experiment",
      [](py::handle experiment, py::object out, bool force, std::vector<std::string> overrides, bool progress) {
        std::unique_ptr<orb::Experiment> e;
        if (py::isinstance<py::dict>(experiment)) {
          nlohmann::json j = from_python(experiment, "");
          for (const auto& o : overrides) orb::apply_override(j, o);
          orb::ExperimentSource src;
          src.file = "<dict>";  // relative paths in it resolve against the working directory
          e = orb::parse_experiment(j, src);
        } else {
          const std::string path = py::str(py::module_::import("os").attr("fspath")(experiment));
          e = orb::load_experiment(path, overrides);
        }
        const std::string dir =
            out.is_none() ? "results/" + e->name() : std::string(py::str(py::module_::import("os").attr("fspath")(out)));
        orb::RunExperimentOptions ro;
        ro.force = force;
        ro.progress = progress;
        orb::ExperimentSummary s;
        {
          py::gil_scoped_release nogil;
          s = orb::run_experiment(*e, dir, ro);
        }
        py::list runs;
        for (const auto& r : s.runs)
          runs.append(py::dict(py::arg("name") = r.name, py::arg("status") = r.status, py::arg("message") = r.message,
                               py::arg("exit_code") = r.exit_code, py::arg("seconds") = r.seconds,
                               py::arg("extra") = to_python(r.extra)));
        return py::dict(py::arg("out_dir") = s.out_dir, py::arg("runs") = runs, py::arg("exit_code") = s.exit_code(),
                        py::arg("usable_runs") = s.usable_runs());
      },
      py::arg("experiment"), py::arg("out") = py::none(), py::arg("force") = false,
      py::arg("overrides") = std::vector<std::string>{}, py::arg("progress") = false,
      R"(run_experiment(experiment, out=None, force=False, overrides=[], progress=False) -> dict

Runs an experiment (a JSON file path, or a dict of the same content; README "Experiments") into
the folder `out` (default results/<name>), as `orbifold run` does: staged, with a manifest,
never touching files orbifold did not write (force=True adds its files beside them).
overrides: "key.path=value" strings as --set. Every run is attempted; returns
{"out_dir", "runs": [{"name", "status", "message", "exit_code", "seconds", "extra"}],
"exit_code" (the largest of the runs'), "usable_runs"}. Raises ConfigError (bad JSON, unknown
keys), IOError (output folder refused or unwritable, mesh unreadable).)");
}

}  // namespace orbpy

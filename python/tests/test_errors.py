"""Exceptions: one Python class per C++ error class, with the C++ messages (compared with the
CLI's stderr on the same input), and clear messages for bad arrays."""
import json

import numpy as np
import pytest

import orbifold
from conftest import run_cli


def test_exception_classes_mirror_the_cpp_ones():
    builtin = {"IOError": OSError, "MeshError": ValueError, "InputError": ValueError, "ConfigError": ValueError,
               "SolverError": RuntimeError, "InternalError": RuntimeError}
    classes = [getattr(orbifold, n) for n in builtin]
    assert len(set(classes)) == len(classes)
    for name, base in builtin.items():
        cls = getattr(orbifold, name)
        assert issubclass(cls, orbifold.Error) and issubclass(cls, base) and cls.__name__ == name
        for other in classes:
            assert other is cls or not issubclass(cls, other)
    assert orbifold.IOError is not OSError


def cli_message(cli, *args):
    code, _, err = run_cli(cli, *args)
    assert code == 2, err
    line = err.strip().splitlines()[-1]
    assert line.startswith("orbifold: ")
    return line[len("orbifold: "):]


def test_same_messages_as_the_cli(cli, meshes, tmp_path):
    missing = tmp_path / "missing.obj"
    with pytest.raises(orbifold.IOError) as e:
        orbifold.read_mesh(missing)
    assert str(e.value) == cli_message(cli, "info", missing)

    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    with pytest.raises(orbifold.IOError) as e:
        orbifold.read_mesh(bad)
    assert str(e.value) == cli_message(cli, "info", bad) and "bad.obj:3" in str(e.value)

    torus = meshes["torus"]
    with pytest.raises(orbifold.MeshError) as e:
        orbifold.embed(torus.V, torus.F, group="442", cones=[0, 5, 9])
    assert str(e.value) == cli_message(cli, "embed", torus.path, "--group", "442", "--cones", "0,5,9",
                                       "--out", tmp_path / "o1")

    blob = meshes["blob"]
    with pytest.raises(orbifold.InputError) as e:
        orbifold.embed(blob.V, blob.F, group="442", cones=[0, 0, 9])
    assert str(e.value) == cli_message(cli, "embed", blob.path, "--group", "442", "--cones", "0,0,9",
                                       "--out", tmp_path / "o2")
    with pytest.raises(orbifold.InputError) as e:
        orbifold.embed(blob.V, blob.F, group="p99")
    assert str(e.value) == cli_message(cli, "embed", blob.path, "--group", "p99", "--out", tmp_path / "o3")


def test_option_errors_name_the_key(meshes):
    m = meshes["blob"]
    with pytest.raises(orbifold.ConfigError, match=r"^wieghts: unknown key \(expected one of: .*weights"):
        orbifold.embed(m.V, m.F, wieghts="mvc")
    with pytest.raises(orbifold.ConfigError, match="^weights: unknown weights 'nope'"):
        orbifold.embed(m.V, m.F, weights="nope")
    with pytest.raises(orbifold.ConfigError, match=r"^amg\.sweeps: expected an integer"):
        orbifold.embed(m.V, m.F, amg={"sweeps": "x"})
    with pytest.raises(orbifold.ConfigError, match=r"^amg\.nope: unknown key"):
        orbifold.embed(m.V, m.F, **{"amg.nope": 1})
    with pytest.raises(orbifold.ConfigError, match="^options: "):
        orbifold.embed(m.V, m.F, max_residual=-1.0)
    with pytest.raises(orbifold.InputError, match="cannot be given as JSON: object"):
        orbifold.embed(m.V, m.F, weights=object())


def test_solver_error(meshes):
    m = meshes["blob"]
    with pytest.raises(orbifold.SolverError, match="over the memory budget"):
        orbifold.embed(m.V, m.F, solver="cholmod", memory_budget_mb=1e-9)


@pytest.mark.parametrize("V,F,message", [
    (np.zeros((4, 2)), np.zeros((2, 3), np.int32), r"^V: expected a float array of shape \(n, 3\), found shape \(4, 2\) and dtype float64$"),
    (np.zeros((4, 3), np.int64), np.zeros((2, 3), np.int32), r"^V: .* found shape \(4, 3\) and dtype int64$"),
    (np.zeros(12), np.zeros((2, 3), np.int32), r"^V: .* found shape \(12,\) and dtype float64$"),
    (np.zeros((4, 3)), np.zeros((2, 3)), r"^F: expected an integer array of shape \(n, 3\), found shape \(2, 3\) and dtype float64$"),
    (np.zeros((4, 3)), np.zeros((2, 4), np.int32), r"^F: .* found shape \(2, 4\) and dtype int32$"),
    (np.zeros((4, 3)), np.array([[0, 1, 2**40]]), r"^F: index 1099511627776 at row 0 does not fit a 32-bit vertex id$"),
    ("mesh.obj", np.zeros((2, 3), np.int32), r"^V: .* found shape \(\) and dtype <U8$"),
    (None, np.zeros((2, 3), np.int32), r"^V: .* found shape \(\) and dtype object$"),
])
def test_bad_arrays(V, F, message):
    with pytest.raises(orbifold.InputError, match=message):
        orbifold.embed(V, F)


def test_bad_cones_and_group_arguments(meshes):
    m = meshes["blob"]
    with pytest.raises(orbifold.InputError, match=r"^cones\[1\]: expected a vertex id, found 1.5$"):
        orbifold.embed(m.V, m.F, cones=[0, 1.5, 3])
    with pytest.raises(orbifold.InputError, match="^cones: expected a list of vertex ids"):
        orbifold.embed(m.V, m.F, cones="0,1,2")
    with pytest.raises(orbifold.InputError, match="^give either cones= or marks="):
        orbifold.embed(m.V, m.F, cones=[0, 1, 2], marks=[0, 1, 2])
    with pytest.raises(orbifold.InputError, match="^group: expected a group name"):
        orbifold.embed(m.V, m.F, group=442)
    bad = orbifold.group("442")
    bad["tiles"][0]["sides"] = bad["tiles"][0]["sides"][:-1]
    with pytest.raises(orbifold.ConfigError):
        orbifold.embed(m.V, m.F, group=bad)
    g = orbifold.group("442")
    g["extra"] = 1
    with pytest.raises(orbifold.ConfigError, match="extra"):
        orbifold.group(g)
    json.dumps(orbifold.groups())  # plain JSON types only

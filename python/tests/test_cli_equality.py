"""orbifold.embed gives the C++ CLI's result on the same mesh file: the same UVs (to 1e-12), cut
faces, cut-to-mesh map, and summary() equals summary.json (every key but timings and the keys of
the files written)."""
import math

import numpy as np
import pytest

import orbifold
from conftest import read_embedding_obj, read_json, run_cli

CASES = [
    # (mesh, group, python options, CLI flags)
    ("blob", "442", {}, []),
    ("blob", "632", {"weights": "mvc"}, ["--weights", "mvc"]),
    ("torus", "o", {}, []),
    ("disk", "*442", {"amg": {"sweeps": 2}}, ["--amg-sweeps", "2"]),
]


def assert_same_json(a, b, path="", tol=1e-12):
    if path == ".git_revision":  # asked of git at run time: a tree edited between two runs turns "-dirty"
        a, b = a.removesuffix("-dirty"), b.removesuffix("-dirty")
    if isinstance(a, dict):
        assert isinstance(b, dict) and sorted(a) == sorted(b), f"{path}: keys {sorted(a)} vs {sorted(b)}"
        for k in a:
            assert_same_json(a[k], b[k], f"{path}.{k}", tol)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: {a} vs {b}"
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same_json(x, y, f"{path}[{i}]", tol)
    elif isinstance(a, float) or isinstance(b, float):
        assert math.isclose(a, b, rel_tol=tol, abs_tol=tol), f"{path}: {a} vs {b}"
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"


@pytest.mark.parametrize("mesh,group,opts,flags", CASES, ids=[f"{c[0]}-{c[1]}" for c in CASES])
def test_embed_equals_cli(cli, meshes, tmp_path, mesh, group, opts, flags):
    m = meshes[mesh]
    out = tmp_path / "cli"
    code, stdout, stderr = run_cli(cli, "embed", m.path, "--group", group, "--out", out, "--no-png", "--no-svg", *flags)
    assert code == 0, stderr

    r = orbifold.embed(m.V, m.F, group=group, **opts)
    assert r.status == "ok", r.message
    pos, uv, faces = read_embedding_obj(out / "embedding.obj")
    assert r.uv.shape == uv.shape and r.cut_faces.shape == faces.shape
    assert np.max(np.abs(r.uv - uv)) <= 1e-12
    assert np.array_equal(r.cut_faces, faces)
    csv = np.loadtxt(out / "cut_vertices.csv", delimiter=",", skiprows=1, dtype=np.int64, ndmin=2)
    assert np.array_equal(csv[:, 0], np.arange(len(uv)))
    assert np.array_equal(r.cut_to_original, csv[:, 1])
    # `v` lines are the positions of the mesh vertex each cut vertex copies.
    V, _ = r.mesh
    assert np.array_equal(pos[csv[:, 2] == 0], V[r.cut_to_original][csv[:, 2] == 0])

    cli_summary = read_json(out / "summary.json")
    py_summary = r.summary()
    for key in ("outputs", "mesh"):  # the files written and the file name: the CLI's only
        cli_summary.pop(key)
    cli_summary.pop("timings_s")
    py_summary.pop("timings_s")
    assert_same_json(py_summary, cli_summary)
    marked_roles = [ro for ro in orbifold.group(group)["roles"] if ro["kind"] in ("cone", "corner")]
    assert py_summary["marks"] == r.marks and len(r.marks) == len(marked_roles)

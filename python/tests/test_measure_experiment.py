"""orbifold.measure equals `orbifold measure` on an embedding.obj; orbifold.run_experiment writes
what `orbifold run` writes for the same experiment."""
import json

import numpy as np
import pytest

import orbifold
from conftest import read_embedding_obj, read_json, run_cli
from test_cli_equality import assert_same_json


def test_measure_equals_cli_measure(cli, meshes, tmp_path):
    m = meshes["blob"]
    code, _, err = run_cli(cli, "embed", m.path, "--group", "333", "--out", tmp_path / "e", "--no-png", "--no-svg")
    assert code == 0, err
    code, _, err = run_cli(cli, "measure", tmp_path / "e" / "embedding.obj", "--out", tmp_path / "m")
    assert code == 0, err
    pos, uv, faces = read_embedding_obj(tmp_path / "e" / "embedding.obj")
    got = orbifold.measure(pos, faces, uv, faces)
    want = read_json(tmp_path / "m" / "summary.json")
    assert_same_json(got["distortion"], want["distortion"])
    assert_same_json(got["measures"], want["measures"])
    assert got["flipped_faces"] == want["flipped_faces"] == 0
    csv = np.loadtxt(tmp_path / "m" / "faces.csv", delimiter=",", skiprows=1)
    header = open(tmp_path / "m" / "faces.csv").readline().strip().split(",")
    for name in header[2:]:
        assert np.allclose(got[name], csv[:, header.index(name)], rtol=1e-12, atol=0), name
    # The embedding's own per-face distortion is the same measure.
    r = orbifold.embed(m.V, m.F, group="333")
    assert np.allclose(got["conformal"], r.distortion, rtol=1e-12, atol=0)


def test_measure_errors(meshes):
    m = meshes["blob"]
    r = orbifold.embed(m.V, m.F)
    V, _ = r.mesh
    pos = V[r.cut_to_original]
    with pytest.raises(orbifold.InputError, match="^face count mismatch"):
        orbifold.measure(pos, r.cut_faces[:-1], r.uv, r.cut_faces)
    flat = np.zeros_like(r.uv)
    with pytest.raises(orbifold.InputError, match="degenerate .* in the UV layout"):
        orbifold.measure(pos, r.cut_faces, flat, r.cut_faces)
    with pytest.raises(orbifold.InputError, match=r"^uv: expected a float array of shape \(n, 2\)"):
        orbifold.measure(pos, r.cut_faces, pos, r.cut_faces)
    flipped = r.uv * np.array([1.0, -1.0])
    assert orbifold.measure(pos, r.cut_faces, flipped, r.cut_faces)["flipped_faces"] == len(r.cut_faces)


EXPERIMENT = {
    "name": "py",
    "mesh": {"generator": "bumpy_blob", "params": {"subdivisions": 2, "amplitude": 0.3}},
    "outputs": {"png": False, "svg": False},
    "runs": [{"name": "a", "group": "442"}, {"name": "b", "group": "2222", "weights": "mvc"},
             {"name": "bad", "group": "442", "marks": [0, 0, 1]}],
}


def test_run_experiment_equals_cli_run(cli, tmp_path):
    path = tmp_path / "exp.json"
    path.write_text(json.dumps(EXPERIMENT))
    code, _, err = run_cli(cli, "run", path, "--out", tmp_path / "cli")
    assert code == 2, err  # the bad run
    for source in (EXPERIMENT, path):
        out = tmp_path / ("dict" if source is EXPERIMENT else "file")
        s = orbifold.run_experiment(source, out=out)
        assert s["exit_code"] == 2 and s["usable_runs"] == 2
        assert [r["name"] for r in s["runs"]] == ["a", "b", "bad"] and s["runs"][2]["status"] == "error"
        for run in ("a", "b", "bad"):
            got, want = read_json(out / run / "summary.json"), read_json(tmp_path / "cli" / run / "summary.json")
            got.pop("timings_s", None)
            want.pop("timings_s", None)
            assert_same_json(got, want)
    s = orbifold.run_experiment(path, out=tmp_path / "o", overrides=["runs.1.weights=cotan"])
    assert read_json(tmp_path / "o" / "b" / "summary.json")["weights"] == "cotan"


def test_run_experiment_errors(tmp_path):
    with pytest.raises(orbifold.ConfigError, match="nme"):
        orbifold.run_experiment({"nme": "x"}, out=tmp_path / "x")
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "mine.txt").write_text("keep")
    with pytest.raises(orbifold.Error):
        orbifold.run_experiment(EXPERIMENT, out=foreign)
    assert (foreign / "mine.txt").read_text() == "keep" and sorted(p.name for p in foreign.iterdir()) == ["mine.txt"]

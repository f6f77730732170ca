"""Shared fixtures: small generated meshes written to files, and the built `orbifold` CLI.

ctest sets PYTHONPATH=<build>/python and ORB_CLI=<build>/bin/orbifold; run by hand with
    PYTHONPATH=build/python ORB_CLI=build/bin/orbifold python3 -m pytest python/tests
"""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import orbifold

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("ORB_CLI")
    if path is None:
        path = str(REPO / "build" / "bin" / "orbifold")
        if not os.path.exists(path):
            pytest.skip("the orbifold CLI is not built (set ORB_CLI)")
    assert os.path.exists(path), f"ORB_CLI={path} does not exist"
    return path


def run_cli(cli, *args):
    """Runs the CLI; returns (exit code, stdout, stderr)."""
    p = subprocess.run([cli, *map(str, args)], capture_output=True, text=True,
                       env={**os.environ, "ORB_NO_ALLOCATOR_TUNING": "1"})
    return p.returncode, p.stdout, p.stderr


class MeshFile:
    def __init__(self, path, V, F):
        self.path, self.V, self.F = path, V, F


@pytest.fixture(scope="session")
def meshes(tmp_path_factory):
    """Generated meshes of every topology the tests use, each written to an OBJ and read back."""
    d = tmp_path_factory.mktemp("meshes")
    specs = {
        "blob": ("bumpy_blob", dict(subdivisions=3, amplitude=0.3, seed=2)),
        "torus": ("torus", dict(n=24, m=12)),
        "disk": ("disk", dict(rings=8, noise=0.1)),
    }
    out = {}
    for name, (gen, params) in specs.items():
        V, F = orbifold.generate(gen, **params)
        path = d / f"{name}.obj"
        orbifold.write_mesh(path, V, F)
        V2, F2 = orbifold.read_mesh(path)
        assert np.array_equal(V, V2) and np.array_equal(F, F2)  # OBJ round trip is exact
        out[name] = MeshFile(path, V2, F2)
    return out


def read_embedding_obj(path):
    """(positions of cut vertices, uv per cut vertex, faces) of an embedding.obj."""
    v, vt, f = [], [], []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            v.append([float(x) for x in t[1:4]])
        elif t[0] == "vt":
            vt.append([float(x) for x in t[1:3]])
        elif t[0] == "f":
            corners = [c.split("/") for c in t[1:]]
            assert all(c[0] == c[1] for c in corners)  # vt index = v index (README)
            f.append([int(c[0]) - 1 for c in corners])
    return np.array(v), np.array(vt), np.array(f, dtype=np.int64)


def read_json(path):
    with open(path) as fh:
        return json.load(fh)

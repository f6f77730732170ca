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


def read_png(path):
    """An 8-bit RGB or RGBA non-interlaced PNG (what Cairo writes) as an (h, w, 3) uint8 array;
    alpha is composited over white, as orbifold's read_png does."""
    import struct
    import zlib
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, (depth, colour, interlace)
            ch = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * ch
    out = np.zeros((h, stride), dtype=np.int64)
    prev = np.zeros(stride, dtype=np.int64)
    for y in range(h):
        ftype, line = raw[y * (stride + 1)], np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int64)
        cur = np.zeros(stride, dtype=np.int64)
        if ftype in (0, 2):
            cur = (line + (prev if ftype == 2 else 0)) % 256
        else:  # sub, average, Paeth: sequential over the bytes
            for i in range(stride):
                a = cur[i - ch] if i >= ch else 0
                b, c = prev[i], (prev[i - ch] if i >= ch else 0)
                if ftype == 1:
                    pred = a
                elif ftype == 3:
                    pred = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                cur[i] = (line[i] + pred) % 256
        out[y], prev = cur, cur
    img = out.reshape(h, w, ch)
    if ch == 4:
        alpha = img[:, :, 3:4] / 255.0
        img = np.rint(img[:, :, :3] * alpha + 255 * (1 - alpha))
    return img.astype(np.uint8)

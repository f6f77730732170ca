"""The embedding's arrays mean what their docstrings say (checked with numpy from the definitions),
options go through the option table, the Solver re-solves with a new tile shape, results are
views (no copies), and solves release the GIL."""
import gc
import threading
import time

import numpy as np
import pytest

import orbifold


def signed_areas(uv, faces):
    a, b, c = uv[faces[:, 0]], uv[faces[:, 1]], uv[faces[:, 2]]
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def polygon_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)


@pytest.mark.parametrize("mesh,group", [("blob", "442"), ("blob", "333"), ("torus", "o"), ("disk", "*442")])
def test_arrays_are_a_bijective_map_onto_the_tile(meshes, mesh, group):
    m = meshes[mesh]
    r = orbifold.embed(m.V, m.F, group=group)
    assert r.status == "ok" and r.usable, r.message
    nv_cut, nf = r.uv.shape[0], len(m.F)
    assert r.uv.shape == (nv_cut, 2) and r.uv.dtype == np.float64
    assert r.cut_faces.shape == (nf, 3) and r.cut_faces.dtype == np.int32
    assert r.cut_to_original.shape == (nv_cut,) and r.distortion.shape == (nf,)
    # Faces keep their vertices: cut face f is mesh face f (possibly reversed, never rotated apart).
    V, Fm = r.mesh
    assert np.array_equal(np.sort(r.cut_to_original[r.cut_faces], axis=1), np.sort(Fm, axis=1))
    # No flipped face, and the faces cover the tile exactly once (total signed area = tile area).
    areas = signed_areas(r.uv, r.cut_faces)
    assert np.all(areas > 0)
    assert abs(areas.sum() - polygon_area(r.tile)) <= 1e-9 * abs(polygon_area(r.tile))
    # Every mark (cone or corner) sits on a tile vertex in every copy.
    for v in r.marks:
        for c in np.flatnonzero(r.cut_to_original == v):
            assert np.min(np.linalg.norm(r.tile - r.uv[c], axis=1)) <= 1e-9
    # Per-face measures: the library's conformal distortion, recomputed by the analysis layer.
    fm = r.face_measures()
    assert np.allclose(fm["conformal"], r.distortion, rtol=1e-12, atol=0)
    assert np.all(fm["area3d"] > 0) and set(fm) == {"conformal", "area_log", "dirichlet", "lscm",
                                                    "symmetric_dirichlet", "area3d"}


def test_results_are_views_kept_alive_by_their_arrays(meshes):
    m = meshes["blob"]
    r = orbifold.embed(m.V, m.F)
    uv = r.uv
    assert np.shares_memory(uv, r.uv)  # the same C++ buffer each time: no copy
    assert np.shares_memory(r.cut_faces, r.cut_faces) and np.shares_memory(r.distortion, r.distortion)
    assert not uv.flags.writeable and not r.cut_to_original.flags.writeable
    with pytest.raises(ValueError):
        uv[0, 0] = 1.0
    # The stages the library times run inside the C++ call.
    assert r.call_seconds >= r.timings["total"] * (1 - 1e-9) > 0
    saved = uv.copy()
    del r
    gc.collect()
    assert np.array_equal(uv, saved)  # the view keeps the result alive
    V, F = orbifold.read_mesh(m.path)
    assert V.flags.writeable and V.dtype == np.float64 and F.dtype == np.int32 and V.flags.c_contiguous


def test_inputs_of_any_layout_and_integer_dtype_give_the_same_map(meshes):
    m = meshes["blob"]
    ref = orbifold.embed(m.V, m.F, cones=[0, 100, 300])
    fortran = np.asfortranarray(m.V)
    strided = np.repeat(m.V, 2, axis=1)[:, ::2]  # a non-contiguous view
    for V, F in [(fortran, m.F.astype(np.int64)), (strided, m.F.astype(np.uint32)), (m.V.tolist(), m.F.tolist())]:
        r = orbifold.embed(V, F, cones=[0, 100, 300])
        assert np.max(np.abs(r.uv - ref.uv)) <= 1e-12
    # float32 positions are converted, not refused: the same map as their float64 values.
    V32 = m.V.astype(np.float32)
    r32 = orbifold.embed(V32, m.F, cones=[0, 100, 300])
    r64 = orbifold.embed(V32.astype(np.float64), m.F, cones=[0, 100, 300])
    assert np.max(np.abs(r32.uv - r64.uv)) <= 1e-12


def test_every_option_key_is_accepted_with_its_default(meshes):
    m = meshes["blob"]
    table = orbifold.options()
    defaults = {o["key"]: o["default"] for o in table}
    assert "weights" in defaults and "amg.sweeps" in defaults and len(defaults) == len(table)
    r = orbifold.embed(m.V, m.F, **defaults)  # dotted keys as keywords
    nested = {}
    for k, v in defaults.items():
        d = nested
        *parents, last = k.split(".")
        for p in parents:
            d = d.setdefault(p, {})
        d[last] = v
    assert r.summary()["options"] == nested  # every key arrived with its value
    s = orbifold.embed(m.V, m.F, weights="mvc", amg={"sweeps": 3}, cut_seed=5).summary()
    assert s["options"]["weights"] == "mvc" and s["weights"] == "mvc"
    assert s["options"]["amg"]["sweeps"] == 3 and s["options"]["cut_seed"] == 5


def test_solver_resolves_with_a_new_tile_shape(meshes):
    m = meshes["torus"]
    solver = orbifold.Solver(m.V, m.F, group="o")
    assert solver.setup_times["factorize"] > 0
    first = solver.solve()
    D = np.array([[1.0, 0.0], [0.3, 2.0]])
    again = solver.solve(tile_shape=D)
    # The same map as a fresh embedding with that shape (no shape fix: the tile is the one asked).
    fresh = orbifold.embed(m.V, m.F, group="o", tile_shape=D, shape_fix=False)
    assert again.status == "ok" and np.max(np.abs(again.uv - fresh.uv)) <= 1e-9
    assert np.allclose(again.tile, fresh.tile, atol=1e-12)
    assert np.allclose(again.summary()["tile_shape"]["requested"], D)
    assert abs(polygon_area(again.tile) - np.linalg.det(D) * polygon_area(orbifold.embed(
        m.V, m.F, group="o", shape_fix=False).tile)) <= 1e-12
    assert not np.allclose(first.uv, again.uv)
    with pytest.raises(orbifold.InputError, match="positive determinant"):
        solver.solve(tile_shape=[[1, 0], [0, -1]])
    with pytest.raises(orbifold.InputError, match="tile_shape: expected a 2x2 array"):
        solver.solve(tile_shape=[1, 2, 3])


def test_shape_fix_applied_only_when_the_fix_ran(meshes):
    """A re-solve with a given tile shape never runs the shape fix: its map is the shape asked
    for and summary()["shape_fix"]["applied"] says false (it said true before the fix)."""
    m = meshes["torus"]
    solver = orbifold.Solver(m.V, m.F, group="o", weights="mvc")
    fixed = solver.solve()
    assert fixed.summary()["shape_fix"]["applied"] is True
    assert not np.allclose(fixed.shape_map, np.eye(2))  # the fix did change the map
    D = np.array([[1.0, 0.0], [0.3, 2.0]])
    given = solver.solve(tile_shape=D)
    sf = given.summary()["shape_fix"]
    assert np.allclose(given.shape_map, D, atol=1e-14) and sf["lscm_before"] == sf["lscm_after"]
    assert sf["applied"] is False
    assert orbifold.embed(m.V, m.F, group="o", shape_fix=False).summary()["shape_fix"]["applied"] is False


def test_solves_release_the_gil():
    V, F = orbifold.generate("icosphere", subdivisions=5, noise=0.1)
    window = {}

    def work():
        window["t0"] = time.perf_counter()
        orbifold.embed(V, F)
        window["t1"] = time.perf_counter()

    t = threading.Thread(target=work)
    ticks = []
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
    t.join()
    t0, t1 = window["t0"], window["t1"]
    margin = 0.02  # the thread switch interval is 5 ms
    assert t1 - t0 > 4 * margin, "the embedding is too fast for this test"
    inside = [x for x in ticks if t0 + margin < x < t1 - margin]
    # Holding the GIL for the whole solve would leave this thread no tick inside the window.
    assert len(inside) > 10


def test_groups_table():
    gs = orbifold.groups()
    assert len(gs) == 17 and len({g["conway"] for g in gs}) == 17
    assert orbifold.group("p4") == orbifold.group("442") == next(g for g in gs if g["conway"] == "442")
    assert orbifold.group(orbifold.group("*442"))["iuc"] == "p4m"  # a group dict is read and verified
    with pytest.raises(orbifold.InputError, match="unknown wallpaper group 'nope'"):
        orbifold.group("nope")

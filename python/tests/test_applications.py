"""orbifold.compare, quads and pattern: the mathematics of each result, checked with numpy from
the definitions (compare's orbifold row is embed's distortion, the fixed boundaries lie on the
square / circle, CETM keeps the length cross-ratios, quad vertices are integer points of the map,
the pattern is seamless), and the typed errors for bad input."""
import numpy as np
import pytest

import orbifold
from conftest import run_cli


def boundary_vertices(F):
    """Vertices on edges used by one face only."""
    e = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    u, c = np.unique(e, axis=0, return_counts=True)
    return np.unique(u[c == 1])


def signed_areas(uv, faces):
    a, b, c = uv[faces[:, 0]], uv[faces[:, 1]], uv[faces[:, 2]]
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def test_compare_table_rows_are_the_methods_maps(meshes):
    m = meshes["blob"]
    out = orbifold.compare(m.V, m.F, group="442", weights="mvc")
    t = out["table"]
    assert t["method"] == ["orbifold", "fixed-square", "fixed-circle"]
    assert t["mean_K"].shape == (3,) and t["flips"].dtype == np.int32
    assert t["status"] == ["ok", "ok", "ok"] and np.all(t["flips"] == 0)
    # The orbifold row is embed()'s distortion with the same marks and options.
    r = orbifold.embed(m.V, m.F, group="442", cones=out["marks"], weights="mvc")
    assert t["mean_K"][0] == pytest.approx(r.distortion_mean, rel=1e-12)
    assert t["max_K"][0] == pytest.approx(r.distortion_max, rel=1e-12)
    assert np.allclose(out["methods"]["orbifold"]["uv"], r.uv, atol=1e-12, rtol=0)
    assert out["orbifold"].distortion_mean == pytest.approx(r.distortion_mean, rel=1e-12)
    CV, CF = out["cut_mesh"]
    assert np.array_equal(CF, r.cut_faces)
    assert np.array_equal(CV, m.V[r.cut_to_original])
    bnd = boundary_vertices(CF)
    sq, ci = out["methods"]["fixed-square"], out["methods"]["fixed-circle"]
    # Fixed boundaries: every boundary vertex of the cut disk on the square / the unit circle,
    # the four tile corners at the square's corners, interior vertices strictly inside.
    assert np.max(np.abs(np.max(np.abs(sq["uv"][bnd]), axis=1) - 1)) <= 1e-12
    corners = np.abs(np.abs(sq["uv"][bnd]) - 1).max(axis=1) <= 1e-12
    assert corners.sum() == 4
    assert np.max(np.abs(np.linalg.norm(ci["uv"][bnd], axis=1) - 1)) <= 1e-12
    inner = np.setdiff1d(np.arange(len(CV)), bnd)
    assert np.max(np.abs(sq["uv"][inner])) < 1 and np.max(np.linalg.norm(ci["uv"][inner], axis=1)) < 1
    for meth in (sq, ci):
        assert np.all(signed_areas(meth["uv"], meth["uv_faces"]) > 0)  # mvc: a bijection onto the disk
    # Each row's numbers are those of its own map, measured again by orbifold.measure.
    for i, name in enumerate(t["method"]):
        d = out["methods"][name]
        mm = orbifold.measure(CV, CF, d["uv"], d["uv_faces"])
        assert t["mean_K"][i] == pytest.approx(mm["distortion"]["area_weighted_mean"], rel=1e-9)
        assert np.allclose(d["distortion"], mm["conformal"], rtol=1e-9, atol=0)
        assert sum(d["histogram"]["counts"]) + d["histogram"]["above"] == pytest.approx(len(CF))
    # The fixed boundaries distort more than the orbifold map (Fig. 8).
    assert t["mean_K"][0] < t["mean_K"][1] and t["mean_K"][0] < t["mean_K"][2]


def test_compare_table_equals_the_clis_compare_csv(cli, meshes, tmp_path):
    m = meshes["blob"]
    code, _, err = run_cli(cli, "compare", m.path, "--group", "442", "--weights", "mvc", "--out", tmp_path / "c",
                           "--no-png", "--methods", "orbifold,fixed-circle,orbifold-affine-fix")
    assert code == 0, err
    rows = [line.split(",") for line in open(tmp_path / "c" / "compare.csv").read().split()]
    head, rows = rows[0], rows[1:]
    t = orbifold.compare(m.V, m.F, group="442", weights="mvc",
                         methods=["orbifold", "fixed-circle", "orbifold-affine-fix"])["table"]
    assert [r[0] for r in rows] == t["method"] and [r[1] for r in rows] == t["status"]
    for col in ("mean_K", "median_K", "p95_K", "max_K", "area_distortion_mean"):
        assert np.allclose([float(r[head.index(col)]) for r in rows], t[col], rtol=1e-8, atol=0), col
    assert [int(r[head.index("flips")]) for r in rows] == list(t["flips"])


def test_compare_cetm_keeps_the_length_cross_ratios(meshes):
    """CETM is a discrete conformal map: vertex scale factors change edge lengths by
    e^((u_i + u_j) / 2), which leaves every interior edge's length cross-ratio unchanged."""
    m = meshes["blob"]
    out = orbifold.compare(m.V, m.F, group="2222", methods=["orbifold", "cetm"])
    assert out["table"]["method"] == ["orbifold", "cetm"]
    CV, CF = out["cut_mesh"]

    def cross_ratios(P, faces):
        ratios = {}
        for f in faces:
            for k in range(3):
                i, j, o = f[k], f[(k + 1) % 3], f[(k + 2) % 3]
                ratios.setdefault((min(i, j), max(i, j)), []).append((i, j, o))
        out = []
        L = lambda a, b: np.linalg.norm(P[a] - P[b])
        for (i, j), sides in ratios.items():
            if len(sides) == 2:
                (a, b, k), (_, _, l) = sides
                out.append(L(a, l) * L(b, k) / (L(k, a) * L(l, b)))
        return np.array(out)

    uv3 = lambda uv: np.column_stack([uv, np.zeros(len(uv))])
    c3d = cross_ratios(CV, CF)
    cetm = out["methods"]["cetm"]
    assert cetm["status"] == "ok", cetm["message"]
    ccetm = cross_ratios(uv3(cetm["uv"]), cetm["uv_faces"])
    corb = cross_ratios(uv3(out["methods"]["orbifold"]["uv"]), CF)
    assert np.max(np.abs(np.log(ccetm / c3d))) <= 1e-6
    assert np.max(np.abs(np.log(corb / c3d))) > 1e-3  # the orbifold map is not discrete conformal
    # The method's own record: how CETM's Newton iteration ended, as in the CLI's cetm/summary.json.
    rec = cetm["record"]["cetm"]
    assert rec["converged"] and rec["minimizer"] == "newton"
    assert rec["max_angle_error"] <= 1e-10


def test_compare_error_row_as_the_clis_compare_csv(cli, tmp_path):
    """A method that raises (CETM on xx, a group without cones) gets compare.csv's error row; the
    other methods still run, on the same cut disk as the CLI's."""
    from conftest import read_json
    V, F = orbifold.generate("klein_bottle", n=24, m=12)
    path = tmp_path / "klein.obj"
    orbifold.write_mesh(path, V, F)
    V, F = orbifold.read_mesh(path)
    methods = ["orbifold", "cetm", "fixed-circle"]
    code, _, err = run_cli(cli, "compare", path, "--group", "xx", "--out", tmp_path / "c", "--no-png",
                           "--methods", ",".join(methods))
    assert code == 2 and "1 of 3 runs failed: cetm (error)" in err, err  # the CLI: exit code of the failed run
    rows = [line.split(",") for line in open(tmp_path / "c" / "compare.csv").read().split("\n") if line]
    head, rows = rows[0], rows[1:]
    out = orbifold.compare(V, F, group="xx", methods=methods)
    t = out["table"]
    assert t["method"] == methods == [r[0] for r in rows]
    assert t["status"] == ["ok", "error", "ok"] == [r[1] for r in rows]
    assert all(c == "" for c in rows[1][2:])  # the CLI's error row: no numbers
    for col in ("seconds", "mean_K", "median_K", "p95_K", "max_K", "area_distortion_mean"):
        assert np.isnan(t[col][1]), col
    assert t["flips"][1] == -1 and t["flips"].dtype == np.int32
    cetm = out["methods"]["cetm"]
    summary = read_json(tmp_path / "c" / "summary.json")
    assert cetm == {"status": "error", "usable": False, "message": summary["methods"][1]["message"]}
    assert "CETM does not support group xx" in cetm["message"]
    # No marks: every face counts as away from them; the ok rows are the CLI's numbers.
    assert out["marks"] == [] and out["away_faces"] == len(F) == summary["away_faces"]
    for i in (0, 2):
        for col in ("mean_K", "median_K", "p95_K", "max_K", "area_distortion_mean"):
            assert float(rows[i][head.index(col)]) == pytest.approx(t[col][i], rel=1e-8), col
    # The fixed circle's boundary lies on the unit circle, as on a sphere's cut disk.
    CV, CF = out["cut_mesh"]
    ci = out["methods"]["fixed-circle"]["uv"][boundary_vertices(CF)]
    assert np.max(np.abs(np.linalg.norm(ci, axis=1) - 1)) <= 1e-12


def test_compare_errors(meshes):
    m = meshes["blob"]
    with pytest.raises(orbifold.InputError, match="unknown.*fixed-square"):
        orbifold.compare(m.V, m.F, methods=["orbifold", "fixed-triangle"])
    with pytest.raises(orbifold.InputError, match="methods: expected a list of method names, found (str|int)"):
        orbifold.compare(m.V, m.F, methods="orbifold")
    with pytest.raises(orbifold.InputError, match="methods: expected a list of method names, found int"):
        orbifold.compare(m.V, m.F, methods=3)
    with pytest.raises(orbifold.InputError, match="listed twice"):
        orbifold.compare(m.V, m.F, methods=["orbifold", "orbifold"])
    with pytest.raises(orbifold.InputError, match="away_radius"):
        orbifold.compare(m.V, m.F, away_radius=-0.1)
    with pytest.raises(orbifold.ConfigError, match="histogram"):
        orbifold.compare(m.V, m.F, histogram={"bins": 0})
    with pytest.raises(orbifold.ConfigError, match="^wieghts: unknown key"):
        orbifold.compare(m.V, m.F, wieghts="mvc")


def test_quad_vertices_are_integer_points_of_the_map(meshes):
    m = meshes["blob"]
    N = 6
    q = orbifold.quads(m.V, m.F, group="2222", resolution=N)
    assert q["status"] == "ok", q["message"]
    r = q["embedding"]
    V, F = r.mesh
    assert np.array_equal(F, m.F)  # a sphere: nothing split, the embedded mesh is the input
    Q, QV = q["quads"], q["V"]
    assert Q.shape[1] == 4 and Q.dtype == np.int32 and QV.shape == (len(q["vertex_uv"]), 3)
    # Each quad vertex: a point of a mesh face whose image under the map, scaled by N, is its
    # integer grid point; its 3D position is that point of the face.
    f, l = q["vertex_face"], q["vertex_bary"]
    assert np.all(f >= 0) and np.allclose(l.sum(axis=1), 1, atol=1e-12) and np.all(l >= -1e-9)
    cut_corner = np.empty_like(F)
    for k in range(3):  # which cut vertex of face f copies mesh corner k
        match = r.cut_to_original[r.cut_faces] == F[:, [k]]
        assert np.all(match.sum(axis=1) == 1)
        cut_corner[:, k] = r.cut_faces[np.arange(len(F)), match.argmax(axis=1)]
    uv = np.einsum("nk,nkd->nd", l, r.uv[cut_corner[f]])
    assert np.max(np.abs(N * uv - q["vertex_uv"])) <= 1e-7
    assert np.array_equal(q["vertex_uv"], np.round(q["vertex_uv"]))
    assert np.max(np.linalg.norm(np.einsum("nk,nkd->nd", l, m.V[F[f]]) - QV, axis=1)) <= 1e-12
    # A closed quad mesh of the sphere: every edge in two quads, V - E + F = 2, valence 4 but 2 at
    # the four order-2 cones.
    E = np.sort(np.concatenate([Q[:, [k, (k + 1) % 4]] for k in range(4)]), axis=1)
    edges, uses = np.unique(E, axis=0, return_counts=True)
    assert np.all(uses == 2)
    assert len(QV) - len(edges) + len(Q) == 2 == q["euler_characteristic"]
    val = np.bincount(edges.ravel(), minlength=len(QV))
    assert np.array_equal(val, q["valence"])
    marks = np.array(q["mark_vertex"])
    assert len(marks) == 4 and np.all(val[marks] == 2) and np.sum(val != 4) == 4
    # Consistently oriented (all counter-clockwise in the plane): every directed edge once, its
    # reverse in the neighbouring quad.
    D = np.concatenate([Q[:, [k, (k + 1) % 4]] for k in range(4)])
    assert len(np.unique(D, axis=0)) == len(D)
    assert set(map(tuple, D)) == set(map(tuple, D[:, ::-1]))


def test_quads_and_pattern_pictures_are_the_clis(cli, meshes, tmp_path):
    """picture=True draws quads.png / the pattern's render.png, plane_picture=True quads_plane.png /
    pattern_plane.png, with the kinds' own functions."""
    from conftest import read_png
    m = meshes["blob"]
    code, _, err = run_cli(cli, "quads", m.path, "--group", "2222", "--resolution", "5", "--width", "240",
                           "--out", tmp_path / "q")
    assert code == 0, err
    q = orbifold.quads(m.V, m.F, group="2222", resolution=5, picture=True, plane_picture=True,
                       outputs={"image_width": 240})
    assert q["picture"].shape == (180, 240, 3)
    assert np.array_equal(q["picture"], read_png(tmp_path / "q" / "quads.png"))
    assert q["plane_picture"].shape[1] == 240
    assert np.array_equal(q["plane_picture"], read_png(tmp_path / "q" / "quads_plane.png"))
    code, _, err = run_cli(cli, "pattern", m.path, "--group", "442", "--pattern", "checker", "--scale", "3",
                           "--texture-size", "64", "--width", "240", "--out", tmp_path / "p")
    assert code == 0, err
    p = orbifold.pattern(m.V, m.F, group="442", pattern="checker", scale=3, texture_size=64, picture=True,
                         plane_picture=True, outputs={"image_width": 240})
    assert np.array_equal(p["picture"], read_png(tmp_path / "p" / "render.png"))
    assert p["plane_picture"].shape[1] == 240
    assert np.array_equal(p["plane_picture"], read_png(tmp_path / "p" / "pattern_plane.png"))
    assert np.array_equal(p["texture"], read_png(tmp_path / "p" / "texture.png"))
    plain = orbifold.quads(m.V, m.F, resolution=5)
    assert "picture" not in plain and "plane_picture" not in plain
    with pytest.raises(orbifold.ConfigError, match="^image_widht: unknown key"):
        orbifold.quads(m.V, m.F, picture=True, outputs={"image_widht": 240})


def test_quads_errors(meshes):
    m = meshes["blob"]
    with pytest.raises(orbifold.InputError, match="333 is not supported"):
        orbifold.quads(m.V, m.F, group="333")
    with pytest.raises(orbifold.InputError, match="resolution"):
        orbifold.quads(m.V, m.F, resolution=0)
    with pytest.raises(orbifold.InputError, match="not an integer point"):
        orbifold.quads(m.V, m.F, tile_shape=[[1.5, 0], [0, 1]])


@pytest.mark.parametrize("group,pattern", [("442", "squares"), ("632", "hexagons"), ("333", "triangles")])
def test_pattern_is_seamless(meshes, group, pattern):
    m = meshes["blob"]
    p = orbifold.pattern(m.V, m.F, group=group, pattern=pattern, scale=3, texture_size=64)
    r = p["embedding"]
    assert p["status"] == "ok" and r.usable
    tc, col = p["texture_coordinates"], p["colours"]
    assert tc.shape == (len(r.uv), 2) and col.shape == (len(r.uv), 3)
    # Texture coordinates are lattice coordinates of the UVs.
    assert np.allclose(tc, np.linalg.solve(p["lattice"], (r.uv - p["origin"]).T).T, atol=1e-12)
    # Every copy of a mesh vertex (the seams' two sides) has the same colour.
    order = np.argsort(r.cut_to_original, kind="stable")
    v = r.cut_to_original[order]
    same = v[1:] == v[:-1]
    assert same.sum() > 0  # there are seam copies to compare
    assert np.max(np.abs(col[order][1:][same] - col[order][:-1][same])) <= 1e-9
    assert not np.allclose(col, col[0])  # not a constant pattern
    # The cosets are isometries, identity first; the pattern is invariant under them.
    A, t = p["cosets"]
    assert np.allclose(A[0], np.eye(2)) and np.allclose(t[0], 0)
    assert np.allclose(np.einsum("kij,kil->kjl", A, A), np.eye(2), atol=1e-12)
    assert p["invariance"]["pattern_max_difference"] <= 1e-9
    assert p["texture"].shape == (64, 64, 3) and p["texture"].dtype == np.uint8


def test_pattern_errors(meshes, tmp_path):
    m = meshes["blob"]
    with pytest.raises(orbifold.InputError, match="dots"):
        orbifold.pattern(m.V, m.F, pattern="dots")
    with pytest.raises(orbifold.InputError, match="scale"):
        orbifold.pattern(m.V, m.F, scale=0)
    with pytest.raises(orbifold.InputError, match="texture_size"):
        orbifold.pattern(m.V, m.F, texture_size=4)
    with pytest.raises(orbifold.IOError, match="missing.png"):
        orbifold.pattern(m.V, m.F, pattern="image", image=tmp_path / "missing.png")

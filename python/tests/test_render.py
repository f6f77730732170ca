"""orbifold.render / project_to_pixels / draw_tile: the picture's shape, red faces showing red
exactly where they project, the tile picture equal to the CLI's tile.png, and typed errors."""
import numpy as np
import pytest

import orbifold
from conftest import read_png, run_cli


def red(img):
    """Pixels that are clearly red (the top of the distortion colour map, shaded)."""
    c = img.astype(np.int64)
    return (c[:, :, 0] - np.maximum(c[:, :, 1], c[:, :, 2])) > 60


def ring(F, v, k):
    """Faces within k rings of vertex v."""
    verts, faces = {v}, np.zeros(len(F), bool)
    for _ in range(k):
        faces = np.isin(F, list(verts)).any(axis=1)
        verts = set(F[faces].ravel())
    return faces


def test_render_shows_red_faces_where_they_project(meshes):
    m = meshes["blob"]
    view = dict(image_width=400, render_auto_view=False, render_azimuth=30, render_elevation=20)
    img = orbifold.render(m.V, m.F, face_value=np.ones(len(m.F)), **view)
    assert img.shape == (300, 400, 3) and img.dtype == np.uint8
    assert red(img).sum() == 0  # every face at value_lo: no red
    px = orbifold.project_to_pixels(m.V, m.F, m.V, **view)
    assert px.shape == (len(m.V), 3) and np.all(px[:, 2] > 0)
    front = int(np.argmin(px[:, 2]))  # the vertex nearest the eye: nothing hides it
    patch = ring(m.F, front, 2)
    value = np.where(patch, 3.0, 1.0)
    img = orbifold.render(m.V, m.F, face_value=value, **view)
    r = red(img)
    x, y = px[front, :2].astype(int)
    assert r[y, x], "the front vertex's pixel shows its red faces"
    # Every red pixel lies inside the projection of the red faces (their pixel bounding box).
    pv = px[np.unique(m.F[patch])]
    ys, xs = np.nonzero(r)
    assert xs.min() >= np.floor(pv[:, 0].min()) - 1 and xs.max() <= np.ceil(pv[:, 0].max()) + 1
    assert ys.min() >= np.floor(pv[:, 1].min()) - 1 and ys.max() <= np.ceil(pv[:, 1].max()) + 1
    assert r.sum() >= 20
    # Per-vertex values: the same picture region turns red.
    vv = np.where(np.isin(np.arange(len(m.V)), m.F[patch]), 3.0, 1.0)
    assert red(orbifold.render(m.V, m.F, vertex_value=vv, **view))[y, x]


def test_render_writes_the_png_it_returns(meshes, tmp_path):
    m = meshes["torus"]
    r = orbifold.embed(m.V, m.F, group="o")
    V, F = r.mesh
    img = orbifold.render(V, F, face_value=r.distortion, path=tmp_path / "r.png", result=r, image_width=200)
    assert img.shape == (150, 200, 3)
    assert np.array_equal(read_png(tmp_path / "r.png"), img)


def test_render_errors(meshes):
    m = meshes["blob"]
    with pytest.raises(orbifold.InputError, match=r"face_value: expected a float array of shape \(%d,\)" % len(m.F)):
        orbifold.render(m.V, m.F, face_value=np.ones(3))
    with pytest.raises(orbifold.InputError, match="not both"):
        orbifold.render(m.V, m.F, face_value=np.ones(len(m.F)), vertex_value=np.ones(len(m.V)))
    with pytest.raises(orbifold.ConfigError, match="render_up"):
        orbifold.render(m.V, m.F, render_up="w")
    with pytest.raises(orbifold.ConfigError, match="^image_widht: unknown key"):
        orbifold.render(m.V, m.F, image_widht=300)
    with pytest.raises(orbifold.InputError, match="value"):
        orbifold.render(m.V, m.F, value_lo=2, value_hi=1)
    with pytest.raises(orbifold.InputError, match="result: expected an orbifold.Result, found dict"):
        orbifold.draw_tile({})


def test_draw_tile_equals_the_clis_tile_png(cli, meshes, tmp_path):
    m = meshes["blob"]
    code, _, err = run_cli(cli, "embed", m.path, "--group", "442", "--out", tmp_path / "cli", "--no-svg",
                           "--no-render", "--width", "300")
    assert code == 0, err
    r = orbifold.embed(m.V, m.F, group="442")
    img = orbifold.draw_tile(r, image_width=300, path=tmp_path / "tile.png")
    cli_img = read_png(tmp_path / "cli" / "tile.png")
    assert img.shape == cli_img.shape and img.shape[1] == 300
    assert np.array_equal(img, read_png(tmp_path / "tile.png"))
    assert np.array_equal(img, cli_img)  # the same picture function on the same UVs


def test_draw_tile_colours_faces_where_they_lie(meshes):
    m = meshes["blob"]
    r = orbifold.embed(m.V, m.F, group="442")
    cx = r.uv[r.cut_faces].mean(axis=1)[:, 0]
    left = cx < np.median(cx)
    base = orbifold.draw_tile(r, face_value=np.ones(len(m.F)), image_width=400)
    changed = lambda v: np.any(orbifold.draw_tile(r, face_value=v, image_width=400) != base, axis=2)
    cl, cr = changed(np.where(left, 3.0, 1.0)), changed(np.where(left, 1.0, 3.0))
    xl, xr = np.nonzero(cl)[1], np.nonzero(cr)[1]
    assert len(xl) > 500 and len(xr) > 500
    assert np.percentile(xl, 90) < np.percentile(xr, 10) + 3  # left faces left, right faces right
    assert (cl & cr).sum() < 0.1 * min(cl.sum(), cr.sum())
    tiling = orbifold.draw_tile(r, tiling=True, image_width=400)
    assert tiling.shape[1] == 400 and (tiling.shape != base.shape or not np.array_equal(tiling, base))

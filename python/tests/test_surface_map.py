"""orbifold.surface_map: a surface mapped to a rotated copy of itself through the orbifold is the
rotation (the embedding depends on intrinsic geometry only), in both directions."""
import numpy as np
import pytest

import orbifold


def test_map_to_a_rotated_copy_is_the_rotation(meshes):
    m = meshes["blob"]
    c, s = np.cos(0.7), np.sin(0.7)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    VB = m.V @ R.T + np.array([0.5, -2.0, 1.0])
    cones = [0, 100, 300, 500]
    out = orbifold.surface_map(m.V, m.F, VB, m.F, cones, cones, group="2222")
    assert out["status"] == "ok", out["message"]
    diag = np.linalg.norm(m.V.max(axis=0) - m.V.min(axis=0))
    ab, ba = out["a_to_b"], out["b_to_a"]
    assert ab["positions"].shape == (len(m.V), 3) and ab["face"].dtype == np.int32
    assert np.all(ab["face"] >= 0) and np.allclose(ab["bary"].sum(axis=1), 1.0, atol=1e-12)
    assert np.max(np.linalg.norm(ab["positions"] - VB, axis=1)) <= 1e-8 * diag
    assert np.max(np.linalg.norm(ba["positions"] - m.V, axis=1)) <= 1e-8 * diag
    # The image of vertex v lies in a face of B that contains v's copy.
    assert all(v in m.F[f] for v, f in enumerate(ab["face"]) if ab["bary"][v].max() > 1 - 1e-9)
    K = out["distortion"]["conformal"]
    assert K.shape == (len(m.F),) and np.max(K) <= 1 + 1e-6  # an isometry is conformal
    assert out["summary"]["status"] == "ok"


def test_surface_map_errors(meshes):
    m = meshes["blob"]
    with pytest.raises(orbifold.InputError):
        orbifold.surface_map(m.V, m.F, m.V, m.F, [0, 100, 300, 500], [0, 100, 300], group="2222")
    with pytest.raises(orbifold.ConfigError, match="^wieghts: unknown key"):
        orbifold.surface_map(m.V, m.F, m.V, m.F, [0, 1, 2, 3], [0, 1, 2, 3], wieghts="mvc")
    with pytest.raises(orbifold.InputError, match="^VB: expected a float array"):
        orbifold.surface_map(m.V, m.F, m.V[:, :2], m.F, [0, 1, 2, 3], [0, 1, 2, 3])

"""examples/python/embed_and_plot.py runs on a mesh file and writes its figure."""
import json
import subprocess
import sys

from conftest import REPO


def test_embed_and_plot_example(meshes, tmp_path):
    out = tmp_path / "tile.png"
    p = subprocess.run([sys.executable, str(REPO / "examples" / "python" / "embed_and_plot.py"), str(meshes["blob"].path),
                        "--group", "333", "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    summary = json.loads(p.stdout[:p.stdout.rindex("}") + 1])
    assert summary["group"]["conway"] == "333" and summary["status"] == "ok"
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

#!/usr/bin/env python3
"""Embeds a mesh onto an orbifold, prints the summary and saves a figure of the tile coloured by
conformal distortion.

    PYTHONPATH=build/python python3 examples/python/embed_and_plot.py [MESH] [--group 442] [--out tile.png]

MESH: an OBJ/OFF/PLY file (e.g. ../shared/meshes/bunny.obj); without it a generated bumpy sphere.
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

import orbifold  # noqa: E402


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh", nargs="?", help="mesh file (default: a generated bumpy sphere)")
    ap.add_argument("--group", default="442", help="wallpaper group (Conway, IUC or paper type)")
    ap.add_argument("--out", default="tile.png", help="figure file (PNG, PDF or SVG by extension)")
    args = ap.parse_args(argv)

    if args.mesh:
        V, F = orbifold.read_mesh(args.mesh)
    else:
        V, F = orbifold.generate("bumpy_blob", subdivisions=4, amplitude=0.3)
    try:
        r = orbifold.embed(V, F, group=args.group)
    except orbifold.Error as e:
        print(f"embed_and_plot: {type(e).__name__}: {e}", file=sys.stderr)
        return 2
    print(json.dumps(r.summary(), indent=2))
    print(r.brief_report())

    # Faces in the tile, coloured by K = sigma_max / sigma_min (1 = conformal), clipped at the 99th
    # percentile so that a few bad faces do not wash out the picture.
    K = np.where(np.isfinite(r.distortion), r.distortion, np.nan)
    hi = max(float(np.nanpercentile(K, 99)), 1.0 + 1e-6)
    fig, ax = plt.subplots(figsize=(7, 6))
    faces = PolyCollection(r.uv[r.cut_faces], array=np.clip(K, 1.0, hi), cmap="viridis", edgecolors="none")
    faces.set_clim(1.0, hi)
    ax.add_collection(faces)
    tile = np.vstack([r.tile, r.tile[:1]])
    ax.plot(tile[:, 0], tile[:, 1], "k-", lw=1.2, label="tile")
    for v in r.marks:
        cones = r.uv[r.cut_to_original == v]
        ax.plot(cones[:, 0], cones[:, 1], "o", color="crimson", ms=5)
    ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_title(f"{r.group}: {r.status}, area-weighted mean K {r.distortion_mean:.4f}")
    fig.colorbar(faces, ax=ax, label="conformal distortion K (clipped at p99)")
    fig.savefig(args.out, dpi=150, bbox_inches="tight")
    print(f"embed_and_plot: figure written to {args.out}")
    return 0 if r.usable else 4


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

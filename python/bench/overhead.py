#!/usr/bin/env python3
"""Python overhead of orbifold.embed against the C++ solve it wraps, on a large generated mesh.

    PYTHONPATH=build/python python3 python/bench/overhead.py [--subdivisions 8] [--group 442]

subdivisions 8 = icosphere of 655362 vertices. The overhead is the wall time of orbifold.embed seen
from Python minus the library's own total (Result.timings["total"]: validation, cut, weights,
assembly, factorization, solve, shape fix, measures): checking and copying V and F into the C++
mesh, building the Result, releasing/taking the GIL. The marks are chosen beforehand
(suggest_marks, timed apart) so that both sides do the same work. Reading the result's arrays
(views) and summary() are timed too. Prints one JSON object.
"""
import argparse
import json
import time

import numpy as np

import orbifold


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--subdivisions", type=int, default=8)
    ap.add_argument("--noise", type=float, default=0.1)
    ap.add_argument("--group", default="442")
    args = ap.parse_args()

    t = time.perf_counter()
    V, F = orbifold.generate("icosphere", subdivisions=args.subdivisions, noise=args.noise)
    t_generate = time.perf_counter() - t
    t = time.perf_counter()
    marks = orbifold.suggest_marks(V, F, args.group)
    t_marks = time.perf_counter() - t

    t = time.perf_counter()
    r = orbifold.embed(V, F, group=args.group, cones=marks)
    wall = time.perf_counter() - t
    cpp = r.timings["total"]

    t = time.perf_counter()
    arrays = (r.uv, r.cut_faces, r.cut_to_original, r.distortion, r.mesh)
    checksum = float(np.sum(arrays[0]))  # touch the data
    t_views = time.perf_counter() - t
    t = time.perf_counter()
    r.summary()
    t_summary = time.perf_counter() - t

    overhead = wall - cpp
    print(json.dumps({
        "vertices": len(V), "faces": len(F), "group": args.group, "status": r.status, "solver": r.solver,
        "generate_s": round(t_generate, 4), "suggest_marks_s": round(t_marks, 4),
        "embed_wall_s": round(wall, 4), "cpp_total_s": round(cpp, 4),
        "python_overhead_s": round(overhead, 4), "overhead_ratio": round(overhead / cpp, 5),
        "views_s": round(t_views, 6), "summary_s": round(t_summary, 6), "uv_sum": checksum,
    }, indent=2))


if __name__ == "__main__":
    main()

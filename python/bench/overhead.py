#!/usr/bin/env python3
"""Python overhead of orbifold.embed against the C++ call it wraps, on a large generated mesh.

    PYTHONPATH=build/python python3 python/bench/overhead.py [--subdivisions 8] [--group 442] [--allocator-tuning]

subdivisions 8 = icosphere of 655362 vertices. Three times per run:
  embed_wall_s   orbifold.embed as seen from Python;
  cpp_call_s     the C++ orb::embed call inside it (Result.call_seconds, GIL released);
  cpp_stages_s   the stages the library times (Result.timings["total"], summary.json timings_s.total).
python_overhead_s = embed_wall_s - cpp_call_s: checking and copying V and F into the C++ mesh,
building the Result, releasing and taking the GIL. cpp_call_s - cpp_stages_s is C++ work the
stage timer does not see (copies of the mesh and the cut, freeing the solver). The marks are chosen
beforehand (suggest_marks, timed apart). --allocator-tuning re-runs the script with the glibc
tunables the orbifold executables set for themselves (apps/process/process_tuning.h); a Python
process does not get them otherwise. Prints one JSON object.
"""
import argparse
import json
import os
import sys
import time

import numpy as np

import orbifold

# The same settings as orb::tune_allocator (apps/process/src/process_tuning.cpp).
TUNABLES = "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=68719476736"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--subdivisions", type=int, default=8)
    ap.add_argument("--noise", type=float, default=0.1)
    ap.add_argument("--group", default="442")
    ap.add_argument("--allocator-tuning", action="store_true")
    args = ap.parse_args()
    if args.allocator_tuning and "glibc.malloc.hugetlb" not in os.environ.get("GLIBC_TUNABLES", ""):
        env = dict(os.environ, GLIBC_TUNABLES=TUNABLES)
        os.execve(sys.executable, [sys.executable, *sys.argv], env)

    t = time.perf_counter()
    V, F = orbifold.generate("icosphere", subdivisions=args.subdivisions, noise=args.noise)
    t_generate = time.perf_counter() - t
    t = time.perf_counter()
    marks = orbifold.suggest_marks(V, F, args.group)
    t_marks = time.perf_counter() - t

    t = time.perf_counter()
    r = orbifold.embed(V, F, group=args.group, cones=marks)
    wall = time.perf_counter() - t

    t = time.perf_counter()
    arrays = (r.uv, r.cut_faces, r.cut_to_original, r.distortion, r.mesh)
    checksum = float(np.sum(arrays[0]))  # touch the data
    t_views = time.perf_counter() - t
    t = time.perf_counter()
    r.summary()
    t_summary = time.perf_counter() - t

    overhead = wall - r.call_seconds
    print(json.dumps({
        "vertices": len(V), "faces": len(F), "group": args.group, "status": r.status, "solver": r.solver,
        "allocator_tuning": "glibc.malloc.hugetlb" in os.environ.get("GLIBC_TUNABLES", ""),
        "generate_s": round(t_generate, 4), "suggest_marks_s": round(t_marks, 4),
        "embed_wall_s": round(wall, 4), "cpp_call_s": round(r.call_seconds, 4),
        "cpp_stages_s": round(r.timings["total"], 4),
        "python_overhead_s": round(overhead, 4), "overhead_ratio": round(overhead / r.call_seconds, 6),
        "views_s": round(t_views, 6), "summary_s": round(t_summary, 6), "uv_sum": checksum,
    }, indent=2))


if __name__ == "__main__":
    main()

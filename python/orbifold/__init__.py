"""orbifold: Orbifold Tutte embeddings of triangle meshes onto the 17 wallpaper groups.

    import orbifold
    V, F = orbifold.read_mesh("mesh.obj")               # (#V, 3) float64, (#F, 3) int32
    r = orbifold.embed(V, F, group="442", weights="cotan")
    r.uv, r.cut_faces, r.cut_to_original, r.distortion  # numpy views of the C++ result
    r.summary()                                         # the dict of summary.json

Errors are orbifold.Error subclasses with the C++ messages: IOError, MeshError, InputError,
ConfigError, SolverError, InternalError.
"""
from ._orbifold import (  # noqa: F401
    ConfigError,
    Error,
    InputError,
    InternalError,
    IOError,
    MeshError,
    Result,
    Solver,
    SolverError,
    __version__,
    compare,
    draw_tile,
    embed,
    generate,
    generator_names,
    git_revision,
    group,
    groups,
    measure,
    options,
    pattern,
    project_to_pixels,
    quads,
    read_mesh,
    render,
    run_experiment,
    suggest_marks,
    surface_map,
    write_mesh,
)

__all__ = [
    "ConfigError", "Error", "InputError", "InternalError", "IOError", "MeshError", "Result", "Solver",
    "SolverError", "compare", "draw_tile", "embed", "generate", "generator_names", "git_revision", "group",
    "groups", "measure", "options", "pattern", "project_to_pixels", "quads", "read_mesh", "render",
    "run_experiment", "suggest_marks", "surface_map", "write_mesh",
]

"""Whole disassembly from Python: unbolt.disassemble(...) runs `unbolt disassemble`."""
import os

from . import _core  # noqa: F401  (the commands run in it)


def disassemble(builtin=None, *, assembly=None, sequence="batch", planner="mabrrt", seed=1, time_limit=300, jobs=1,
                slice=None, rotation=False, penetration_tolerance=None, replay=False, out=None, **options):
    """Plans the whole disassembly (`unbolt disassemble`) of a built-in (`builtin="gearbox"`, "stack-40", ...) or
    of a multi-part folder (`assembly=DIR`); returns sequence.json as a dict, each step's "path" a numpy array
    ((N, 3) in R^3, (N, 7) in SE(3)). out=None writes into a temporary folder removed afterwards. A sequence
    that does not take every part out is not an error: see result["success"] and result["status"].
    """
    from . import _folder, _read_json, _run, _states

    with _folder(out, "disassemble", options) as folder:
        _run("disassemble", builtin=builtin, assembly=assembly, sequence=sequence, planner=planner, seed=seed,
             time_limit=time_limit, jobs=jobs, slice=slice, rotation=rotation,
             penetration_tolerance=penetration_tolerance, replay=replay, out=folder, **options)
        result = _read_json(os.path.join(folder, "sequence.json"))
    width = 7 if result["state_space"] == "SE3" else 3
    for step in result["steps"]:
        step["path"] = _states(step["path"], width)
    return result

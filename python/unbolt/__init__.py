"""unbolt from Python: plan how to pull a part out of an assembly through sub-millimetre clearances.

plan(), replay(), render() and export() run the unbolt CLI's own commands in this process (the GIL is
released while they run) and read back the files they write, so they return exactly what the CLI
writes: plan() gives result.json as a dict, with "path" as a numpy array of shape (N, 3), or (N, 7)
(x, y, z, qx, qy, qz, qw) with rotation. Keyword arguments are the CLI's options with "_" for "-"
(time_limit=5 is --time-limit 5; True is a flag; None or False leaves it out), so every option of
`unbolt COMMAND --help` can be passed, also ones this file does not name.

Planner parameters: params={"delta": 2, "axis_probes": False} on plan() and bench() is `--param delta=2
--param axis_probes=0` (any OMPL parameter the planner declares; result.json's "params" records them).

bench() runs the `unbolt` executable (its runs are processes of their own): $UNBOLT_CLI, else the one
built or installed with this package.

Bad input raises unbolt.InputError (a ValueError) with the CLI's one-line error text and .where, the
file, folder or option at fault. One command runs at a time in a process: calls from several threads
wait for each other; for parallel runs use processes. Ctrl-C is seen when the running command returns
(time_limit and max_checks bound it). The commands print the CLI's summary lines through sys.stdout (so
contextlib.redirect_stdout takes them), progress to stderr; quiet=True prints neither. A summary line naming a
temporary folder (out=None) is left out: the folder is gone when the call returns.

Seeds: plan(seed=s) reproduces a run within one Python process too (OMPL's seed is set again before
each run and every random generator of a run is created after it), as it does across processes; seeds
start at 1 (OMPL does not take 0).
"""

import contextlib
import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

from . import _core
from ._core import InputError

__version__ = _core.__version__
__all__ = ["InputError", "Scene", "bench", "export", "load", "planners", "plan", "render", "replay", "scenarios"]


def __dir__():
    """The API only (not the modules this file imports)."""
    return sorted(__all__ + ["__version__"])

# Options that make a command write files of its own: they need an output folder the caller keeps.
_FILE_OPTIONS = ("render", "trace", "animate")


def scenarios():
    """The built-in scenarios, as `unbolt scenarios --json`: a list of dicts with name, clearance (the default),
    max_clearance (mm), description, rotation_required."""
    return _core.scenarios()


def planners():
    """The registered planners: a list of dicts with name, description."""
    return _core.planners()


def _text(value):
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if isinstance(value, float):
        return repr(value)  # shortest text that reads back as the same double
    if isinstance(value, (list, tuple)):
        return ",".join(_text(v) for v in value)
    return str(value)


def _param_text(value):
    if isinstance(value, bool):
        return "1" if value else "0"
    return _text(value)


def _argv(**options):
    """CLI arguments of keyword options: key_name=v is --key-name v, True a flag, None and False nothing;
    params={name: value} is --param name=value for each."""
    argv = []
    for key, value in options.items():
        if key == "params" and value:
            for name, v in value.items():
                argv += ["--param", f"{name}={_param_text(v)}"]
            continue
        if value is None or value is False or key == "params":
            continue
        flag = "--" + key.replace("_", "-")
        argv += [flag] if value is True else [flag, _text(value)]
    return argv


def _run(command, quiet=False, temporary=None, **options):
    """Runs the command; prints its summary through sys.stdout unless quiet, without the lines that name the
    `temporary` folder."""
    handle, stdout_file = tempfile.mkstemp(prefix=f"unbolt-{command}-", suffix=".out")
    os.close(handle)
    try:
        code, text = _core.run(command, _argv(**options), bool(quiet), stdout_file)
    finally:
        os.remove(stdout_file)
    if not quiet:
        lines = text.splitlines(keepends=True)
        if temporary is not None:
            lines = [line for line in lines if not (line.startswith("wrote") and temporary in line)]
        sys.stdout.write("".join(lines))
    if code not in (0, 1):
        raise RuntimeError(f"unbolt {command} exited with code {code}")
    return code


@contextlib.contextmanager
def _folder(out, command, options):
    """`out`, or a temporary folder (removed afterwards) when out is None."""
    if out is not None:
        yield os.fspath(out)
        return
    for key in _FILE_OPTIONS:
        if options.get(key):
            raise ValueError(f"{command}({key}=...) writes files: pass out=FOLDER to keep them")
    with tempfile.TemporaryDirectory(prefix=f"unbolt-{command}-") as folder:
        yield folder


def _read_json(file):
    with open(file, encoding="utf-8") as f:
        return json.load(f)


def _states(rows, width):
    """A list of states as an (N, width) float array ((0, width) when empty)."""
    return np.asarray(rows, dtype=float).reshape(-1, width)


@contextlib.contextmanager
def _path_file(path):
    """A path.csv file name for `path`: a file name as it is, a plan() result's path, or an (N, 3|7) array."""
    if path is None or isinstance(path, (str, os.PathLike)):
        yield None if path is None else os.fspath(path)
        return
    if isinstance(path, dict):
        path = path["path"]
    text = _core.path_csv(np.asarray(path, dtype=float))
    with tempfile.TemporaryDirectory(prefix="unbolt-path-") as folder:
        file = os.path.join(folder, "path.csv")
        with open(file, "w", encoding="utf-8") as f:
            f.write(text)
        yield file


def _columns(path):
    """7 or 3 when `path` (dict or array) says so, None for a file."""
    if path is None or isinstance(path, (str, os.PathLike)):
        return None
    states = np.asarray(path["path"] if isinstance(path, dict) else path, dtype=float)
    return states.shape[-1] if states.ndim == 2 else None


def plan(scenario=None, *, assembly=None, planner="mabrrt", seed=1, time_limit=30, rotation=False, clearance=None,
         penetration_tolerance=None, replay=False, max_checks=None, params=None, out=None, quiet=False, **options):
    """Plans the extraction (`unbolt plan`) and returns result.json as a dict, "path" as a numpy array.

    params: the planner's parameters by name ({"delta": 2}); an unknown name raises InputError listing the
    planner's.

    out=None writes into a temporary folder that is removed afterwards (render=True or trace=True need
    out). Not solved is not an error: see result["solved"] and result["status"].
    """
    if seed is not None and int(seed) == 0:
        # OMPL takes seed 0 as 1 in a fresh process and ignores it after the first run: not reproducible here.
        error = InputError("seed: OMPL does not take 0 (a later run would not be reproducible); pass a seed >= 1")
        error.where = "seed"
        raise error
    with _folder(out, "plan", options) as folder:
        _run("plan", quiet, None if out is not None else folder, scenario=scenario, assembly=assembly,
             planner=planner, seed=seed, time_limit=time_limit,
             rotation=rotation, clearance=clearance, penetration_tolerance=penetration_tolerance, replay=replay,
             max_checks=max_checks, params=params, out=folder, **options)
        result = _read_json(os.path.join(folder, "result.json"))
    result["path"] = _states(result["path"], 7 if result["state_space"] == "SE3" else 3)
    return result


def _cli():
    exe = os.environ.get("UNBOLT_CLI")
    if exe:
        return exe
    from ._paths import UNBOLT_CLI
    return UNBOLT_CLI


def _input_error(command, lines):
    """The InputError of the CLI's "unbolt COMMAND: error: WHERE: WHAT" line."""
    prefix = f"unbolt {command}: error: "
    text = next((line[len(prefix):] for line in reversed(lines) if line.startswith(prefix)), "".join(lines[-1:]))
    error = InputError(text.strip())
    error.where = text.split(": ", 1)[0]
    return error


def bench(scenarios=None, *, planners, runs, time_limit, out, assemblies=None, clearances=None, max_checks=None,
          params=None, jobs=None, quiet=False, **options):
    """Runs `unbolt bench` (the unbolt executable: each run is a process of its own) into `out`; returns
    {"bench": bench.json, "runs": runs.csv's rows as dicts}. Progress goes to stderr, the summary to stdout.

    scenarios, planners, clearances: lists or comma-separated text ("all" for every one); params: the
    parameters of every planner of the list ({"range": 2}), each of which must declare them.
    """
    argv = [_cli(), "bench"] + _argv(scenarios=scenarios, assemblies=assemblies, clearances=clearances,
                                      planners=planners, runs=runs, time_limit=time_limit, max_checks=max_checks,
                                      params=params, jobs=jobs, out=out, **options)
    stderr = []
    with subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) as child:
        for line in child.stderr:
            stderr.append(line)
            if not quiet:
                sys.stderr.write(line)
        summary = child.stdout.read()
        if not quiet:
            sys.stdout.write(summary)
    if child.returncode == 2:
        raise _input_error("bench", stderr)
    if child.returncode != 0:
        raise RuntimeError(f"unbolt bench exited with code {child.returncode}")
    with open(os.path.join(os.fspath(out), "runs.csv"), newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return {"bench": _read_json(os.path.join(os.fspath(out), "bench.json")), "runs": rows}


def replay(scenario=None, *, assembly=None, path, clearance=None, rotation=None, penetration_tolerance=None,
           follow_factor=None, speed_fraction=None, out=None, quiet=False, **options):
    """Drives `path` in the Bullet simulation (`unbolt replay`); returns replay.json as a dict, with
    "trajectory" (the simulated poses) and "final_pose" as numpy arrays.

    path: a path.csv or result.json file name, a plan() result, or an (N, 3) or (N, 7) array.
    rotation=None: SE(3) when the path has 7 columns, as the scene says otherwise.
    """
    if rotation is None:
        rotation = _columns(path) == 7
    with _folder(out, "replay", options) as folder, _path_file(path) as file:
        _run("replay", quiet, None if out is not None else folder, scenario=scenario, assembly=assembly, path=file,
             clearance=clearance, rotation=rotation, penetration_tolerance=penetration_tolerance,
             follow_factor=follow_factor, speed_fraction=speed_fraction, out=folder, **options)
        result = _read_json(os.path.join(folder, "replay.json"))
        trajectory = np.loadtxt(os.path.join(folder, "replay_path.csv"), delimiter=",", skiprows=1, ndmin=2)
    result["trajectory"] = trajectory
    result["final_pose"] = np.asarray(result["final_pose"], dtype=float)
    return result


def render(scenario=None, *, assembly=None, out=None, path=None, clearance=None, quiet=False, **options):
    """Renders the start and end states (`unbolt render`: frames=K, width=, height=, cutaway=True,
    path_line=True, no_caption=True ...) into
    `out`; returns the files it wrote, sorted. out=None: a new temporary folder, which is kept (the images are
    the result). path: as for replay(); a built-in scenario without a path uses its reference path."""
    out = tempfile.mkdtemp(prefix="unbolt-render-") if out is None else os.fspath(out)

    def stamps():
        if not os.path.isdir(out):
            return {}
        return {e.name: e.stat().st_mtime_ns for e in os.scandir(out) if e.is_file()}

    before = stamps()
    with _path_file(path) as file:
        _run("render", quiet, scenario=scenario, assembly=assembly, path=file, clearance=clearance, out=out, **options)
    return sorted(os.path.join(out, n) for n, t in stamps().items() if before.get(n) != t)


def export(scenario, *, out, clearance=None, quiet=False, **options):
    """Writes a built-in scenario as an Assemble-Them-All folder (`unbolt export`); returns `out`."""
    _run("export", quiet, scenario=scenario, clearance=clearance, out=out, **options)
    return os.fspath(out)


class Scene:
    """A loaded assembly and its extraction problem (load()). plan(), replay() and render() run on the
    same source with the same options."""

    def __init__(self, source, problem, core):
        self._source = source  # scenario/assembly/clearance/hacd_concavity
        self._problem = problem  # rotation/penetration_tolerance/adaptive_tolerance
        self._core = core

    def info(self):
        """dict: name, source, units, parts (name, source, moving, triangles, pieces, decomposed, size),
        triangles, pieces, L, state_space, tolerance, motion_step, start_status, start_depth."""
        return self._core.info()

    def __str__(self):
        return self._core.describe()

    def __repr__(self):
        return f"unbolt.Scene({', '.join(f'{k}={v!r}' for k, v in {**self._source, **self._problem}.items())})"

    def plan(self, **options):
        return plan(**self._source, **self._problem, **options)

    def replay(self, **options):
        return replay(**self._source, **self._problem, **options)

    def render(self, **options):
        return render(**self._source, **options)


def load(scenario=None, *, assembly=None, clearance=None, rotation=False, penetration_tolerance=None, **options):
    """Loads a built-in scenario or an assembly folder as `unbolt info` does (hacd_concavity=,
    adaptive_tolerance=True ...); returns a Scene."""
    source = {k: v for k, v in dict(scenario=scenario, assembly=assembly, clearance=clearance,
                                    hacd_concavity=options.pop("hacd_concavity", None)).items() if v is not None}
    problem = {k: v for k, v in dict(rotation=rotation, penetration_tolerance=penetration_tolerance,
                                     **options).items() if v is not None and v is not False}
    return Scene(source, problem, _core.LoadedScene(_argv(**source, **problem)))


from .sequence import disassemble  # noqa: E402  (whole disassembly: python/unbolt/sequence.py)

"""unbolt.plan from Python: solved t-bolt, the path array, GIL release, seeds within one process."""
import json
import threading
import time

import numpy as np
import pytest

import unbolt

# T-bolt at its default clearance: MAB-RRT solves it from seed 1 well within this many collision checks.
T_BOLT = dict(scenario="t-bolt", time_limit=60, max_checks=200000)


def test_plan_t_bolt_is_solved_from_the_assembled_pose(tmp_path):
    r = unbolt.plan(**T_BOLT, seed=1, out=tmp_path)
    assert r["solved"] is True, r["status"]
    assert r["state_space"] == "R3"
    path = r["path"]
    assert isinstance(path, np.ndarray) and path.dtype == float
    assert path.ndim == 2 and path.shape[1] == 3 and path.shape[0] >= 2
    assert np.array_equal(path[0], np.zeros(3))  # the assembled pose
    assert r["path_check"]["valid"] and r["path_check"]["ends_in_goal"]
    assert r["path_length"] == pytest.approx(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())
    # The dict is result.json, the array is path.csv: the same states.
    on_disk = json.loads((tmp_path / "result.json").read_text())
    assert {k for k in on_disk} == {k for k in r}
    assert np.array_equal(np.loadtxt(tmp_path / "path.csv", delimiter=",", skiprows=1, ndmin=2), path)


def test_plan_with_rotation_gives_seven_columns():
    r = unbolt.plan(**T_BOLT, rotation=True, seed=1)
    assert r["state_space"] == "SE3"
    assert r["solved"] is True, r["status"]
    assert r["path"].ndim == 2 and r["path"].shape[1] == 7 and r["path"].shape[0] >= 2
    assert np.array_equal(r["path"][0], [0, 0, 0, 0, 0, 0, 1])  # assembled: no translation, identity (x, y, z, w)
    assert np.allclose(np.linalg.norm(r["path"][:, 3:], axis=1), 1.0)


def test_unsolved_plan_is_a_result_not_an_error():
    # the published algorithm: its scale search alone takes more than 50 checks (mabrrt probes out in fewer)
    r = unbolt.plan(scenario="t-bolt", planner="mabrrt-paper", max_checks=50, time_limit=60)
    assert r["solved"] is False
    assert r["collision_checks"] >= 50
    # an approximate path, if the planner returned one, is kept for a look but never counts as solved
    assert r["path"].ndim == 2 and r["path"].shape[1] == 3
    assert (r["path"].shape[0] > 0) == (r["status"] == "Approximate solution")


def _same_run(a, b):
    for key in ("solved", "status", "iterations", "collision_checks", "tree"):
        assert a[key] == b[key], key
    assert np.array_equal(a["path"], b["path"])


@pytest.mark.parametrize("planner", [p["name"] for p in unbolt.planners()])
def test_a_seed_reproduces_the_run_within_one_process(planner):
    # Budget-limited, as tests/tools/test_determinism.cpp does across processes: here all in this process,
    # with another seed in between, so the second run of seed 7 starts from a used OMPL generator.
    budget = 5000 if planner in ("bk-rrt", "bfs") else 20000
    run = dict(scenario="t-bolt", clearance=1.0, planner=planner, time_limit=600, max_checks=budget)
    first = unbolt.plan(**run, seed=7)
    other = unbolt.plan(**run, seed=8)
    again = unbolt.plan(**run, seed=7)
    _same_run(first, again)
    # No randomness in BFS, a 2-vertex probe, or mabrrt solved by its probes along the face-normal axes.
    probes_only = planner == "mabrrt" and first["iterations"] == 0
    if planner != "bfs" and not probes_only and first["tree"]["vertices"] > 2:
        assert first["tree"]["fingerprint"] != other["tree"]["fingerprint"]


def test_an_in_process_run_is_the_cli_run(cli, tmp_path):
    # After the runs above in this process, the same seed still gives what a fresh `unbolt plan` process gives.
    args = dict(scenario="t-bolt", clearance=1.0, seed=5, time_limit=600, max_checks=20000)
    r = unbolt.plan(**args)
    done = cli("plan", *unbolt._argv(**args), "--out", tmp_path)
    assert done.returncode in (0, 1), done.stderr
    on_disk = json.loads((tmp_path / "result.json").read_text())
    _same_run(r, {**on_disk, "path": np.asarray(on_disk["path"], dtype=float).reshape(-1, 3)})


def test_the_gil_is_released_while_planning():
    ticks = 0
    stop = threading.Event()

    def tick():
        nonlocal ticks
        while not stop.is_set():
            ticks += 1
            time.sleep(0.001)

    thread = threading.Thread(target=tick)
    thread.start()
    try:
        before = ticks
        t0 = time.monotonic()
        r = unbolt.plan(scenario="cross-pin", planner="rrt-gaussian", time_limit=0.5, seed=1)
        seconds = time.monotonic() - t0
        during = ticks - before
    finally:
        stop.set()
        thread.join()
    assert r["time_s"] >= 0.4 or r["solved"]
    # With the GIL held for the whole call, the other thread could not have ticked in between.
    assert seconds > 0.2 and during >= 20, (seconds, during)


# The T-bolt at 1 mm: mabrrt's probes solve it before any iteration; without them the bandit grows a tree.
PROBED = dict(scenario="t-bolt", clearance=1, seed=7, time_limit=600, max_checks=100000)


def test_params_reach_the_planner_and_result_json_records_them():
    plain = unbolt.plan(**PROBED)
    no_probes = unbolt.plan(**PROBED, params={"axis_probes": False})
    assert plain["params"] == {}
    assert no_probes["params"] == {"axis_probes": "0"}
    assert plain["iterations"] == 0 and no_probes["iterations"] > 0
    assert plain["tree"]["fingerprint"] != no_probes["tree"]["fingerprint"]


def test_an_unknown_param_raises_input_error_listing_the_planners():
    with pytest.raises(unbolt.InputError) as e:
        unbolt.plan("t-bolt", time_limit=1, params={"no_such_thing": 1})
    assert e.value.where == "--param no_such_thing"
    assert "delta" in str(e.value) and "axis_probes" in str(e.value)
    with pytest.raises(unbolt.InputError) as e:
        unbolt.plan("t-bolt", time_limit=1, params={"window": 2.5})
    assert e.value.where == "--param window=2.5"


def test_bench_plans_every_run_with_the_params(tmp_path):
    b = unbolt.bench(["t-bolt"], planners=["mabrrt", "rrt"], runs=1, time_limit=600, max_checks=20000,
                     params={"range": 2}, out=tmp_path / "b")
    assert b["bench"]["params"] == {"range": "2"}
    assert sorted(r["planner"] for r in b["runs"]) == ["mabrrt", "rrt"]
    for planner in ("mabrrt", "rrt"):
        result = json.loads((tmp_path / "b" / "runs" / "t-bolt" / planner / "0" / "result.json").read_text())
        assert result["params"] == {"range": "2"}
    with pytest.raises(unbolt.InputError) as e:
        unbolt.bench("t-bolt", planners="mabrrt,rrt", runs=1, time_limit=600, params={"delta": 2}, out=tmp_path / "c")
    assert e.value.where == "--param delta"

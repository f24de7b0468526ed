"""unbolt.scenarios, load().info(), export, replay and render from Python."""
import numpy as np
import pytest

import unbolt


def test_scenarios_lists_the_built_ins_as_the_cli_does(cli):
    listed = unbolt.scenarios()
    names = [s["name"] for s in listed]
    assert {"t-bolt", "cross-pin", "socket"} <= set(names)
    assert {s["name"] for s in listed if s["rotation_required"]} == {"bayonet", "nut-bolt", "key-lock", "l-bracket"}
    printed = cli("scenarios")
    assert printed.returncode == 0
    assert names == [line.split()[0] for line in printed.stdout.splitlines() if line.strip()]
    for s in listed:
        assert set(s) == {"name", "clearance", "max_clearance", "description", "rotation_required"}
        assert 0 < s["clearance"] <= s["max_clearance"] and s["description"]


def test_planners_lists_the_registry(cli):
    names = [p["name"] for p in unbolt.planners()]
    assert names[0] == "mabrrt" and "bfs" in names
    assert names == [line.split()[0] for line in cli("scenarios", "--planners").stdout.splitlines() if line.strip()]


def test_load_info_describes_the_scene():
    scene = unbolt.load(scenario="t-bolt")
    info = scene.info()
    assert info["name"] == "t-bolt" and info["source"] == "t-bolt"
    assert len(info["parts"]) >= 2 and info["parts"][0]["moving"] and not info["parts"][1]["moving"]
    assert info["triangles"] == sum(p["triangles"] for p in info["parts"]) > 0
    assert info["pieces"] == sum(p["pieces"] for p in info["parts"]) >= 2
    assert info["L"] > 0 and 0 < info["motion_step"] < info["L"]
    assert info["start_status"] == "valid" and info["state_space"] == "R3"
    assert "start        valid" in str(scene)  # the text `unbolt info` prints
    # Options reach the problem: the scenario's tolerance is clearance / 10; an explicit one wins.
    assert unbolt.load(scenario="t-bolt", clearance=0.5).info()["tolerance"] == pytest.approx(0.05)
    assert unbolt.load(scenario="t-bolt", penetration_tolerance=0.002).info()["tolerance"] == 0.002
    assert unbolt.load(scenario="t-bolt", rotation=True).info()["state_space"] == "SE3"


def test_an_exported_assembly_loads_and_plans_like_the_scenario(tmp_path):
    folder = unbolt.export("t-bolt", clearance=1.0, out=tmp_path / "asm")
    builtin = unbolt.load(scenario="t-bolt", clearance=1.0).info()
    scene = unbolt.load(assembly=folder)
    info = scene.info()
    assert len(info["parts"]) == len(builtin["parts"])
    assert info["pieces"] == builtin["pieces"]
    assert info["L"] == pytest.approx(builtin["L"])
    r = scene.plan(seed=1, time_limit=60, max_checks=200000)
    assert r["scenario"] == str(folder)
    assert r["solved"] and np.array_equal(r["path"][0], np.zeros(3))


def test_replay_and_render_take_a_plan_result(tmp_path):
    scene = unbolt.load(scenario="t-bolt")
    r = scene.plan(seed=1, time_limit=60, max_checks=200000)
    assert r["solved"]
    rep = scene.replay(path=r)
    assert rep["physical"] is True and rep["separated"] is True
    assert rep["trajectory"].ndim == 2 and rep["trajectory"].shape[1] == 3 and rep["trajectory"].shape[0] > 1
    assert np.allclose(rep["trajectory"][-1], rep["final_pose"])
    # The same verdict from the array as from the file the CLI wrote.
    unbolt.plan(scenario="t-bolt", seed=1, time_limit=60, max_checks=200000, out=tmp_path / "plan")
    from_file = unbolt.replay(scenario="t-bolt", path=tmp_path / "plan" / "path.csv")
    assert from_file["physical"] == rep["physical"] and from_file["steps"] == rep["steps"]
    files = scene.render(path=r["path"], out=tmp_path / "img", width=64, height=48)
    assert [f.rsplit("/", 1)[1] for f in files] == ["end.png", "start.png"]
    for f in files:
        with open(f, "rb") as png:
            assert png.read(8) == b"\x89PNG\r\n\x1a\n"
    # A second render into the same folder reports only what it wrote again.
    assert unbolt.render(scenario="t-bolt", out=tmp_path / "img", width=64, height=48) == files

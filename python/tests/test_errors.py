"""Bad input from Python raises unbolt.InputError (a ValueError) with the CLI's message."""
import numpy as np
import pytest

import unbolt


def cli_error(completed, command):
    """The message of the CLI's one error line "unbolt COMMAND: error: MESSAGE"."""
    assert completed.returncode == 2, completed.stderr
    prefix = f"unbolt {command}: error: "
    lines = [line for line in completed.stderr.splitlines() if line.startswith(prefix)]
    assert len(lines) == 1, completed.stderr
    return lines[0][len(prefix):]


def test_a_bad_assembly_folder_raises_the_cli_message(tmp_path, cli):
    folder = tmp_path / "broken"
    folder.mkdir()
    (folder / "0.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")  # a face naming a vertex that does not exist
    (folder / "1.obj").write_text("this is not a mesh\n")
    with pytest.raises(unbolt.InputError) as e:
        unbolt.plan(assembly=folder, time_limit=1)
    assert isinstance(e.value, ValueError)
    assert str(e.value) == cli_error(cli("plan", "--assembly", folder, "--out", tmp_path / "out"), "plan")
    assert str(folder) in e.value.where
    with pytest.raises(unbolt.InputError) as loaded:
        unbolt.load(assembly=folder)
    assert str(loaded.value) == str(e.value)


def test_a_missing_folder_and_an_unknown_planner_are_input_errors(tmp_path, cli):
    with pytest.raises(unbolt.InputError) as e:
        unbolt.load(assembly=tmp_path / "nowhere")
    assert str(e.value) == cli_error(cli("info", "--assembly", tmp_path / "nowhere"), "info")
    with pytest.raises(unbolt.InputError, match="no-such-planner") as e:
        unbolt.plan(scenario="t-bolt", planner="no-such-planner")
    assert str(e.value) == cli_error(
        cli("plan", "--scenario", "t-bolt", "--planner", "no-such-planner", "--out", tmp_path / "o"), "plan")


def test_scene_and_option_mistakes_name_the_option():
    with pytest.raises(unbolt.InputError, match="no scene given"):
        unbolt.plan(time_limit=1)
    with pytest.raises(unbolt.InputError, match="give one of them, not more"):
        unbolt.load(scenario="t-bolt", assembly="x")
    with pytest.raises(unbolt.InputError) as e:
        unbolt.load(scenario="t-bolt", clearance=1e6)
    assert "clearance" in str(e.value)
    with pytest.raises(unbolt.InputError) as e:
        unbolt.plan(scenario="t-bolt", time_limit=-1)
    assert e.value.where == "--time-limit"
    with pytest.raises(unbolt.InputError, match="--no-such-option"):
        unbolt.plan(scenario="t-bolt", no_such_option=3)


def test_seed_zero_is_refused():
    # OMPL would take it as seed 1 in a fresh process and ignore it in a used one (not reproducible).
    with pytest.raises(unbolt.InputError, match="seed >= 1") as e:
        unbolt.plan(scenario="t-bolt", seed=0)
    assert e.value.where == "seed"


def test_paths_of_the_wrong_shape_are_refused():
    with pytest.raises(unbolt.InputError, match=r"\(N, 3\) or \(N, 7\)"):
        unbolt.replay(scenario="t-bolt", path=np.zeros((4, 5)))
    with pytest.raises(unbolt.InputError, match="7 columns"):  # SE(3) rows for an R^3 problem
        unbolt.replay(scenario="t-bolt", path=np.zeros((2, 7)), rotation=False)


def test_files_that_would_be_deleted_need_out():
    with pytest.raises(ValueError, match="out="):
        unbolt.plan(scenario="t-bolt", render=True)

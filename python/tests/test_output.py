"""What a Python user sees: quiet=True, summaries through sys.stdout without temporary folders, render(out=None),
scenarios() as `scenarios --json`, __version__ and dir(unbolt)."""
import contextlib
import io
import json
import os

import unbolt

T_BOLT = dict(scenario="t-bolt", time_limit=60, max_checks=200000, seed=1)


def test_quiet_prints_nothing(capfd):
    capfd.readouterr()
    r = unbolt.plan(**T_BOLT, quiet=True)
    assert r["solved"] is True
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    unbolt.plan(**T_BOLT)
    out, err = capfd.readouterr()  # the same call without quiet does print: the check above can fail
    assert "result       SOLVED" in out and "planning t-bolt" in err


def test_summary_goes_through_sys_stdout_without_the_temporary_folder(tmp_path):
    captured = io.StringIO()
    with contextlib.redirect_stdout(captured):
        unbolt.plan(**T_BOLT)
    text = captured.getvalue()
    assert "result       SOLVED" in text
    assert "wrote" not in text  # its folder is removed when plan() returns
    kept = io.StringIO()
    with contextlib.redirect_stdout(kept):
        unbolt.plan(**T_BOLT, out=tmp_path)
    assert f"wrote        {tmp_path}/result.json" in kept.getvalue()


def test_render_without_out_writes_into_a_kept_temporary_folder():
    files = unbolt.render(scenario="t-bolt", width=64, height=48, quiet=True)
    assert sorted(os.path.basename(f) for f in files) == ["end.png", "start.png"]
    assert all(os.path.getsize(f) > 0 for f in files)
    assert len({os.path.dirname(f) for f in files}) == 1


def test_scenarios_have_the_keys_of_scenarios_json(cli):
    listed = json.loads(cli("scenarios", "--json").stdout)
    assert unbolt.scenarios() == listed


def test_version_and_a_clean_namespace(cli):
    assert cli("--version").stdout.strip() == f"unbolt {unbolt.__version__}"
    names = dir(unbolt)
    assert "__version__" in names and "plan" in names and "bench" in names
    for module in ("np", "os", "json", "csv", "sys", "subprocess", "tempfile", "contextlib", "_core"):
        assert module not in names

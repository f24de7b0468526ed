"""`cmake --install --component python` lays out an importable package (UNBOLT_INSTALL_PYTHON's rules)."""
import os
import pathlib
import subprocess
import sys


def test_the_installed_package_imports_and_plans(tmp_path):
    build = os.environ["UNBOLT_BUILD_DIR"]
    subprocess.run(["cmake", "--install", build, "--component", "python", "--prefix", tmp_path],
                   check=True, capture_output=True, text=True)
    found = list(pathlib.Path(tmp_path).glob("lib/python3*/dist-packages/unbolt/__init__.py"))
    assert len(found) == 1, list(pathlib.Path(tmp_path).rglob("*"))
    site = found[0].parent.parent
    code = ("import unbolt, sys; r = unbolt.plan(scenario='t-bolt', max_checks=200000, time_limit=60); "
            "print(unbolt.__file__); sys.exit(0 if r['solved'] else 1)")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    run = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path, capture_output=True, text=True,
                         timeout=120)  # cwd: not the build folder, whose unbolt/ "-c" would find first
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip().splitlines()[-1] == str(site / "unbolt" / "__init__.py")

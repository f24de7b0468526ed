"""tools/quickstart.sh: root installs directly, a user through sudo, neither stops with a message; then it
checks the Python of the plots. Run with stub commands on PATH (id, bash, sudo, cmake), so nothing installs."""
import os
import pathlib
import subprocess

import pytest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "tools" / "quickstart.sh"


def stub(folder, name, body):
    f = folder / name
    f.write_text("#!/bin/sh\n" + body + "\n")
    f.chmod(0o755)


@pytest.fixture
def run(tmp_path):
    """run(uid, sudo=bool, install_ok=bool, python=...) -> (CompletedProcess, calls: list of 'cmd args')."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    log = tmp_path / "calls.log"
    os.symlink("/usr/bin/dirname", bin_dir / "dirname")

    def go(uid, sudo=False, install_ok=False, python=None):
        log.write_text("")
        stub(bin_dir, "id", f'case "$1" in -u) echo {uid};; *) echo tester;; esac')
        # `bash tools/install-deps.sh` inside the script finds this stub; the script itself runs on /bin/bash.
        stub(bin_dir, "bash", f'echo "bash $*" >> {log}; exit {0 if install_ok else 3}')
        stub(bin_dir, "cmake", f'echo "cmake $*" >> {log}; exit 4')
        if sudo:
            stub(bin_dir, "sudo", f'echo "sudo $*" >> {log}; exit 3')
        elif (bin_dir / "sudo").exists():
            (bin_dir / "sudo").unlink()
        env = {"PATH": str(bin_dir), "HOME": str(tmp_path)}
        if python:
            env["UNBOLT_QUICKSTART_PYTHON"] = python
        done = subprocess.run(["/bin/bash", str(SCRIPT)], env=env, capture_output=True, text=True, timeout=30)
        return done, log.read_text().splitlines()

    return go


def test_root_installs_without_sudo(run):
    done, calls = run(0, sudo=True)
    assert done.returncode == 3, done.stderr
    assert calls == ["bash tools/install-deps.sh"]


def test_a_user_installs_through_sudo(run):
    done, calls = run(1000, sudo=True)
    assert done.returncode == 3, done.stderr
    assert calls == ["sudo bash tools/install-deps.sh"]


def test_a_user_without_sudo_is_told_what_to_do(run):
    done, calls = run(1000, sudo=False)
    assert done.returncode == 2
    assert calls == []
    assert "needs root" in done.stderr and "without sudo" in done.stderr and "as root" in done.stderr


def test_a_python_without_matplotlib_stops_before_the_build(run, tmp_path):
    stub(tmp_path, "python3", "exit 1")  # an interpreter that imports nothing
    done, calls = run(0, install_ok=True, python=str(tmp_path / "python3"))
    assert done.returncode == 2
    assert calls == ["bash tools/install-deps.sh"]  # no cmake
    assert "cannot import matplotlib and numpy" in done.stderr


def test_debians_python_passes_and_the_build_starts(run):
    done, calls = run(0, install_ok=True)
    assert done.returncode == 4, done.stderr  # the stub cmake's code: the script got to the build
    assert calls[0] == "bash tools/install-deps.sh" and calls[1].startswith("cmake -S . -B build")
    assert "/usr/bin/python3 (Python 3." in done.stdout

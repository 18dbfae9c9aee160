"""The example script runs and writes what it says."""

import os
import pathlib
import subprocess
import sys

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "quickstart.py"


def test_quickstart_runs(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run(
        [sys.executable, str(EXAMPLE), "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=300, env=env,
    )
    assert done.returncode == 0, done.stderr
    assert "T = 412.473838 s" in done.stdout
    assert "r = 4.5 m: pitch 0.45033" in done.stdout
    assert (tmp_path / "formation_at_T.png").stat().st_size > 10_000
    rows = (tmp_path / "question1.csv").read_text().splitlines()
    assert len(rows) == 302
    assert rows[1].startswith("0.000000,8.800000,0.000000,")


def test_quickstart_says_what_to_install_without_matplotlib(tmp_path):
    # A package named matplotlib that fails to import stands in for a missing one.
    hidden = tmp_path / "hide"
    (hidden / "matplotlib").mkdir(parents=True)
    (hidden / "matplotlib" / "__init__.py").write_text(
        "raise ImportError('No module named matplotlib')\n", encoding="utf-8"
    )
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(hidden), os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run(
        [sys.executable, str(EXAMPLE), "--out", str(tmp_path / "out")],
        capture_output=True, text=True, timeout=300, env=env,
    )
    assert done.returncode == 1
    assert "matplotlib" in done.stderr
    assert 'pip install "./crates/dragon-py[examples]"' in done.stderr
    assert "Traceback" not in done.stderr

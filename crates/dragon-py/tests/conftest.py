"""Shared fixtures: the `dragon` binary to compare documents with, and a TOML writer."""

import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]


def _find_dragon():
    explicit = os.environ.get("DRAGON_BIN")
    if explicit:
        return pathlib.Path(explicit)
    built = [REPO / "target" / profile / "dragon" for profile in ("release", "debug")]
    built = [p for p in built if p.exists()]
    # The most recently built one: an older binary may predate the sources.
    return max(built, key=lambda p: p.stat().st_mtime) if built else None


@pytest.fixture(scope="session")
def dragon_bin():
    """Path of the `dragon` binary (DRAGON_BIN, else the newer of target/release and target/debug)."""
    path = _find_dragon()
    if path is None or not path.exists():
        if os.environ.get("CI"):
            pytest.fail("the dragon binary is needed: build it or set DRAGON_BIN")
        pytest.skip("no dragon binary: build it (cargo build --release -p dragon-cli) or set DRAGON_BIN")
    return path


def toml_text(config):
    """The TOML file of a config dict of tables of scalars (enough for these tests)."""
    lines = []
    for table, keys in (config or {}).items():
        lines.append(f"[{table}]")
        for key, value in keys.items():
            if isinstance(value, bool):
                value = "true" if value else "false"
            elif isinstance(value, str):
                value = json.dumps(value)
            elif isinstance(value, float) and value != value:
                value = "nan"
            lines.append(f"{key} = {value}")
    return "\n".join(lines) + "\n"


@pytest.fixture
def run_cli(dragon_bin, tmp_path):
    """Run `dragon SUBCOMMAND --json` on a config dict: (exit code, parsed stdout or None, stderr)."""

    def run(subcommand, config=None, *flags):
        """`config` is a dict of tables of scalars, or TOML text."""
        config_path = tmp_path / "config.toml"
        text = config if isinstance(config, str) else toml_text(config)
        config_path.write_text(text, encoding="utf-8")
        done = subprocess.run(
            [str(dragon_bin), subcommand, "--json", "--config", str(config_path),
             "--out", str(tmp_path / "out"), *flags],
            capture_output=True, text=True, timeout=600,
        )
        document = json.loads(done.stdout) if done.returncode == 0 else None
        return done.returncode, document, done.stderr.strip()

    return run

"""perform, route_table and formation(motion="route") on the contest route and on a route
given as TOML, against `dragon perform --json` and its CSV table."""

import csv
import pathlib
import re

import numpy as np
import pytest

import bench_dragon as bd

# A route of interface.md's kinds: in along a spiral, the S-turn, out, then a line and an arc.
ROUTE_TOML = """
[route]
head_speed_m_s = 1.0
clock_segment = 2
step_s = 2.0

[[route.segment]]
kind = "spiral_in"
pitch_m = 1.7
from_r_m = 17.0
to_r_m = 4.5
turn = "right"

[[route.segment]]
kind = "s_turn"
ratio = 2.0

[[route.segment]]
kind = "spiral_out"
to_r_m = 12.0

[[route.segment]]
kind = "line"
length_m = 10.0

[[route.segment]]
kind = "arc"
radius_m = 6.0
angle_deg = 90.0
turn = "left"
"""


@pytest.fixture(scope="module")
def route_config():
    return bd.parse_config(ROUTE_TOML)


def test_a_route_reads_from_toml_into_a_dict(route_config):
    segments = route_config["route"]["segment"]
    assert [s["kind"] for s in segments] == ["spiral_in", "s_turn", "spiral_out", "line", "arc"]


def test_perform_on_the_contest_route_equals_the_cli(run_cli):
    code, expected, stderr = run_cli("perform")
    assert code == 0, stderr
    expected.pop("files", None)
    document = bd.perform()
    assert document == expected
    # One entry per described segment; the S-turn carries its two arcs as parts.
    kinds = [s["kind"] for s in document["segments"]]
    assert kinds == ["spiral_in", "s_turn", "spiral_out"]
    turn = document["segments"][1]
    assert [a["kind"] for a in turn["parts"]] == ["arc", "arc"]
    assert round(turn["length_m"], 6) == 13.621245
    assert round(document["head_speed_limit_m_s"], 6) == 1.246266


def test_perform_on_a_toml_route_equals_the_cli(run_cli, route_config):
    code, expected, stderr = run_cli("perform", ROUTE_TOML)
    assert code == 0, stderr
    expected.pop("files", None)
    document = bd.perform(route_config)
    assert document == expected
    assert len(document["segments"]) == 5  # one per [[route.segment]]
    assert set(document) >= {"length_m", "segments", "time_s", "first_contact", "contacts",
                             "chain_jump", "max_ratio", "max_ratio_time_s", "max_ratio_handle",
                             "head_speed_limit_m_s", "footprint"}


def test_route_table_is_the_cli_table(dragon_bin, tmp_path, route_config):
    import subprocess

    path = tmp_path / "route.toml"
    path.write_text(ROUTE_TOML, encoding="utf-8")
    done = subprocess.run(
        [str(dragon_bin), "perform", "--csv", "--config", str(path), "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=600,
    )
    assert done.returncode == 0, done.stderr
    times_s, positions, speeds = bd.route_table(route_config)
    start, end = bd.perform(route_config)["time_s"]
    assert times_s[0] == start and times_s[-1] <= end
    np.testing.assert_allclose(np.diff(times_s), 2.0)
    assert positions.shape == (times_s.size, 224, 2) and speeds.shape == (times_s.size, 224)
    with open(tmp_path / "perform_positions.csv", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    assert len(rows[0]) - 1 == times_s.size
    x_head = np.array([float(v) for v in rows[1][1:]])
    y_tail = np.array([float(v) for v in rows[-1][1:]])
    np.testing.assert_allclose(x_head, positions[:, 0, 0], atol=5e-7)
    np.testing.assert_allclose(y_tail, positions[:, -1, 1], atol=5e-7)


def test_route_formation_follows_the_route(route_config):
    times_s, positions, speeds = bd.route_table(route_config)
    k = times_s.size // 2
    f = bd.formation(float(times_s[k]), route_config, motion="route")
    np.testing.assert_array_equal(f["positions_m"], positions[k])
    np.testing.assert_array_equal(f["speeds_m_s"], speeds[k])


def test_a_bad_segment_names_it(run_cli, route_config):
    import copy

    config = copy.deepcopy(route_config)
    config["route"]["segment"][3]["length_m"] = 0.0
    with pytest.raises(ValueError) as caught:
        bd.perform(config)
    assert str(caught.value).startswith("route.segment[4].length_m"), str(caught.value)
    code, _, stderr = run_cli("perform", ROUTE_TOML.replace("length_m = 10.0", "length_m = 0.0"))
    assert code == 2
    # The command line reads a file, so it adds where in it: "(FILE line N)".
    prefix = "dragon: " + str(caught.value)
    assert stderr.startswith(prefix), stderr
    assert re.fullmatch(r"( \(.+ line \d+\))?\s*", stderr[len(prefix):]), stderr


ROUTES = sorted((pathlib.Path(__file__).resolve().parents[3] / "routes").glob("*.toml"))


@pytest.mark.parametrize("path", ROUTES, ids=[p.stem for p in ROUTES])
def test_the_shipped_routes_perform_as_on_the_cli(dragon_bin, tmp_path, path):
    import json
    import subprocess

    done = subprocess.run(
        [str(dragon_bin), "perform", "--json", "--config", str(path), "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=600,
    )
    assert done.returncode == 0, done.stderr
    expected = json.loads(done.stdout)
    expected.pop("files", None)
    assert bd.perform(bd.load_config(path)) == expected

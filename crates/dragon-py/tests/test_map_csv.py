"""`dragon map` writes plain data: map.csv opens with its header, so Python's csv module and
pandas read it as it is, and map.json beside it describes the same rows."""

import csv
import json
import math
import os
import subprocess

import pytest


def _pandas():
    try:
        import pandas
    except ImportError:
        if os.environ.get("CI"):
            pytest.fail("pandas is needed for the map CSV test (pip install pandas)")
        pytest.skip("pandas is not installed")
    return pandas


@pytest.fixture(scope="module")
def map_dir(dragon_bin, tmp_path_factory):
    """A 2 x 3 map of the maximum head speed, with a point that has no answer (its reason
    carries commas, so it is quoted in the CSV)."""
    out = tmp_path_factory.mktemp("map")
    subprocess.run(
        [str(dragon_bin), "map", "--x", "turn.ratio=1.5:2.5:0.5", "--y",
         "turn.radius_m=4.5:5:0.5", "--z", "max-speed.head_speed_m_s", "--out", str(out)],
        check=True, capture_output=True, timeout=600,
    )
    return out


HEADER = ["turn.ratio", "turn.radius_m", "max-speed.head_speed_m_s", "status", "reason"]


def test_csv_module_reads_the_header_on_the_first_line(map_dir):
    with open(map_dir / "map.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    assert rows[0] == HEADER
    body = rows[1:]
    assert len(body) == 6
    assert all(len(r) == len(HEADER) for r in body)
    no_answer = [r for r in body if r[3] == "no-answer"]
    assert no_answer, "ratio 2.5 has no answer"
    assert all(r[2] == "" and "," in r[4] for r in no_answer)
    assert all(float(r[2]) > 0 for r in body if r[3] == "ok")


def test_pandas_reads_map_csv_without_options(map_dir):
    pandas = _pandas()
    frame = pandas.read_csv(map_dir / "map.csv")
    assert list(frame.columns) == HEADER
    assert len(frame) == 6
    assert frame["max-speed.head_speed_m_s"].dtype.kind == "f"
    ok = frame[frame["status"] == "ok"]
    assert (ok["max-speed.head_speed_m_s"] > 0).all()
    missing = frame[frame["status"] != "ok"]["max-speed.head_speed_m_s"]
    assert all(math.isnan(v) for v in missing)
    contest = frame[(frame["turn.ratio"] == 2.0) & (frame["turn.radius_m"] == 4.5)]
    assert len(contest) == 1 and contest["status"].iloc[0] == "ok"


def test_map_json_describes_the_rows(map_dir):
    pandas = _pandas()
    frame = pandas.read_csv(map_dir / "map.csv")
    side = json.loads((map_dir / "map.json").read_text(encoding="utf-8"))
    assert side["csv"] == "map.csv"
    assert side["columns"] == HEADER
    assert side["map"] == {"answer": "max-speed.head_speed_m_s", "x": "turn.ratio=1.5:2.5:0.5",
                           "y": "turn.radius_m=4.5:5:0.5", "points": 6}
    assert side["rows"] == len(frame)
    counts = frame["status"].value_counts().to_dict()
    assert {k: v for k, v in side["counts"].items() if v} == counts
    assert side["configuration"]["turn"]["ratio"] == 2.0
    run = side["run"]
    assert run["command"][1] == "map" and run["version"]
    assert run["computed"] == 6 and run["cpu_time_s"] > 0

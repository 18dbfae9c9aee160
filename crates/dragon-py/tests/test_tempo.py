"""tempo: the document of ``dragon tempo --json`` (files removed), plus its profile as numpy
arrays."""

import pathlib
import tomllib

import numpy as np

import bench_dragon as bd

# A short figure keeps the plan quick: 12 benches on a line, a half circle and a line back.
FIGURE_TOML = (pathlib.Path(__file__).resolve().parents[3] / "routes" / "u-turn.toml").read_text(
    encoding="utf-8"
)
FIGURE = tomllib.loads(FIGURE_TOML)


def test_tempo_equals_the_cli_json(run_cli):
    code, expected, stderr = run_cli("tempo", FIGURE_TOML)
    assert code == 0, stderr
    expected.pop("files", None)
    got = bd.tempo(FIGURE)
    arrays = got.pop("arrays")
    assert got == expected
    n = len(expected["profile"])
    for key in ("station_m", "time_s", "head_speed_m_s"):
        assert arrays[key].dtype == np.float64 and arrays[key].shape == (n,)
    # Stations graded towards the stop at rest lie closer than the clock resolves.
    assert np.all(np.diff(arrays["time_s"]) >= 0)
    assert arrays["time_s"][-1] == expected["time_s"]


def test_tempo_saving_and_envelope():
    d = bd.tempo(FIGURE)
    assert d["envelope_time_s"] <= d["time_s"]
    assert abs(d["saving"] - (1.0 - d["time_s"] / d["constant"]["time_s"])) < 1e-12
    assert d["profile"][0]["binding"]["limit"] == "rest"
    # Without the stops at rest and with no real acceleration limit, the plan rides the
    # envelope, which is never slower than one constant speed.
    flying = {**FIGURE, "tempo": {"max_handle_accel_m_s2": 1e6, "from_rest": False}}
    f = bd.tempo(flying)
    assert f["time_s"] <= f["constant"]["time_s"] * (1 + 1e-9)
    assert abs(f["time_s"] - f["envelope_time_s"]) < 1e-3 * f["time_s"]


def test_tempo_with_sections_equals_the_cli_json(run_cli):
    toml = FIGURE_TOML.replace("[tempo]\n", "[tempo]\nsections = 2\n")
    code, expected, stderr = run_cli("tempo", toml)
    assert code == 0, stderr
    expected.pop("files", None)
    got = bd.tempo(FIGURE, sections=2)
    got.pop("arrays")
    assert got == expected
    assert 1 <= len(got["sections"]) <= 2
    assert got["exact_time_s"] <= got["time_s"]
    for s in got["sections"]:
        assert abs(s["beats_per_minute"] - 60 * s["head_speed_m_s"] / 0.7) < 1e-9
    assert bd.tempo(FIGURE)["sections"] is None


def test_bad_sections_raise_value_error_naming_the_key():
    import pytest

    for bad, key in ((0, "tempo.sections"), (13, "tempo.sections"), ("many", "sections")):
        with pytest.raises(ValueError, match=key):
            bd.tempo(FIGURE, sections=bad)
    with pytest.raises(ValueError, match="tempo.stride_m"):
        bd.tempo({**FIGURE, "tempo": {"stride_m": float("nan")}}, sections=2)

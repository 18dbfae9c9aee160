"""collide, min_pitch, turn, max_speed: the published answers, and the very documents of the
CLI's --json (files removed) for the same configuration."""

import pytest

import bench_dragon as bd

CASES = [
    ("collide", bd.collide, None),
    ("collide", bd.collide, {"coil": {"pitch_m": 0.6}}),
    ("min-pitch", bd.min_pitch, None),
    ("min-pitch", bd.min_pitch, {"turn": {"radius_m": 5.0}}),
    ("turn", bd.turn, None),
    ("turn", bd.turn, {"turn": {"ratio": 3.0, "from_s": -10.0, "to_s": 10.0}}),
    ("max-speed", bd.max_speed, None),
    ("max-speed", bd.max_speed, {"turn": {"max_handle_speed_m_s": 1.5}}),
]


@pytest.mark.parametrize("subcommand,function,config", CASES)
def test_documents_equal_the_cli_json(run_cli, subcommand, function, config):
    code, expected, stderr = run_cli(subcommand, config)
    assert code == 0, stderr
    expected.pop("files", None)
    assert function(config) == expected


def test_collide_has_the_published_answer():
    d = bd.collide()
    assert d["terminates"] is True
    assert round(d["time_s"], 6) == 412.473838
    assert d["benches"] == [1, 9]
    assert round(d["head"]["x_m"], 6) == 1.209931
    assert round(d["head"]["y_m"], 6) == 1.942784
    assert set(d["head"]) >= {"x_m", "y_m", "theta_rad", "r_m"}


def test_collide_at_t_matches_the_published_state():
    f = bd.formation(bd.collide()["time_s"])
    assert [round(v, 6) for v in f["positions_m"][0]] == [1.209931, 1.942784]
    assert [round(v, 6) for v in f["positions_m"][1]] == [-1.643792, 1.753399]
    assert round(f["speeds_m_s"][1], 6) == 0.991551


def test_min_pitch_lies_in_the_published_range():
    d = bd.min_pitch()
    assert 0.450336 <= d["pitch_m"] <= 0.450340
    assert len(d["benches"]) == 2 and d["benches"][0] < d["benches"][1]
    assert d["head_r_m"] >= 4.5


def test_turn_has_the_published_geometry():
    d = bd.turn()
    assert round(d["length_m"], 6) == 13.621245
    assert [round(r, 6) for r in d["radii_m"]] == [3.005418, 1.502709]
    assert set(d["entry"]) >= {"x_m", "y_m"}
    assert isinstance(d["angle_rad"], float)


def test_max_speed_has_the_published_answer():
    d = bd.max_speed()
    assert round(d["head_speed_m_s"], 6) == 1.246266
    assert 0 <= d["handle"] <= 223
    assert d["max_ratio"] == pytest.approx(2.0 / d["head_speed_m_s"])


@pytest.mark.parametrize(
    "function,config,key",
    [
        (bd.collide, {"coil": {"pitch_m": 0.0}}, "coil.pitch_m"),
        (bd.min_pitch, {"turn": {"radius_m": -1.0}}, "turn.radius_m"),
        (bd.turn, {"turn": {"ratio": -1.0}}, "turn.ratio"),
        (bd.max_speed, {"turn": {"max_handle_speed_m_s": 0.0}}, "turn.max_handle_speed_m_s"),
    ],
)
def test_bad_input_raises_value_error_with_the_cli_message(run_cli, function, config, key):
    subcommand = {bd.collide: "collide", bd.min_pitch: "min-pitch", bd.turn: "turn",
                  bd.max_speed: "max-speed"}[function]
    with pytest.raises(ValueError) as caught:
        function(config)
    assert str(caught.value).startswith(key + ":")
    code, _, stderr = run_cli(subcommand, config)
    assert code == 2
    assert stderr == "dragon: " + str(caught.value)


def test_min_pitch_scan_is_the_cli_scan(run_cli):
    code, expected, stderr = run_cli("min-pitch", None, "--scan", "0.40:0.50:0.05")
    assert code == 0, stderr
    expected.pop("files", None)
    d = bd.min_pitch(scan={"from_m": 0.40, "to_m": 0.50, "step_m": 0.05})
    assert d == expected
    assert [p["feasible"] for p in d["points"]] == [False, False, True]
    assert d["intervals_m"] == [[0.5, 0.5]]


def test_min_pitch_scan_names_a_bad_range():
    with pytest.raises(ValueError) as caught:
        bd.min_pitch(scan={"from_m": 0.5, "to_m": 0.4, "step_m": 0.01})
    assert str(caught.value).startswith("scan: needs 0 < FROM ≤ TO and STEP > 0"), str(caught.value)
    with pytest.raises(ValueError) as caught:
        bd.min_pitch(scan={"from_m": 0.4})
    assert str(caught.value).startswith("scan:"), str(caught.value)

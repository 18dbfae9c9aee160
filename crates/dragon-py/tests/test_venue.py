"""``[venue]`` from Python: ``perform`` and ``tempo`` carry ``venue``, the same document as
``dragon perform --json`` and ``dragon tempo --json`` (the answers layer's one check), only when
the configuration has a ``[venue]``; a bad venue raises ValueError naming its key."""

import copy
import pathlib

import pytest

import bench_dragon as bd

HALL_PATH = pathlib.Path(__file__).resolve().parents[3] / "routes" / "hall.toml"
HALL_TOML = HALL_PATH.read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def hall():
    return bd.load_config(HALL_PATH)


def test_perform_carries_the_cli_venue(run_cli, hall):
    code, expected, stderr = run_cli("perform", HALL_TOML)
    assert code == 0, stderr
    got = bd.perform(hall)
    assert got["venue"] == expected["venue"]
    venue = got["venue"]
    assert venue["fits"] is True
    assert venue["worst"]["against"] == "obstacle[2]"
    assert venue["worst"]["bench"] == 4
    assert abs(venue["margin_m"] - 0.242025) < 1e-6
    assert [g["against"] for g in venue["gaps"]] == [
        "wall:west", "wall:east", "wall:south", "wall:north", "obstacle[1]", "obstacle[2]",
    ]


def test_tempo_carries_the_cli_venue_and_perform_s(run_cli, hall):
    code, expected, stderr = run_cli("tempo", HALL_TOML, "--no-table")
    assert code == 0, stderr
    got = bd.tempo(hall)
    assert got["venue"] == expected["venue"]
    assert got["venue"] == bd.perform(hall)["venue"]


def test_a_dragon_that_leaves_the_hall_does_not_fit(hall):
    lined_up = copy.deepcopy(hall)
    del lined_up["route"]["start_at"]
    del lined_up["route"]["end_at"]
    venue = bd.perform(lined_up)["venue"]
    assert venue["fits"] is False
    assert venue["margin_m"] < -50.0
    assert venue["worst"]["against"] == "wall:west"
    assert any(t["against"] == "wall:west" for t in venue["touches"])


def test_without_a_venue_there_is_none(hall):
    bare = {k: v for k, v in hall.items() if k != "venue"}
    assert "venue" not in bd.perform(bare)
    assert "venue" not in bd.tempo(bare)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda v: v.update(width_m=2.0), "venue.width_m: the hall is smaller than a bench"),
        (
            lambda v: v["obstacles"][0].update(x_m=30.0),
            "venue.obstacles[1]: lies outside the 24 m × 18 m hall",
        ),
        (lambda v: v["entrance"].update(y_m=5.0), "venue.entrance: must lie on a wall"),
        (lambda v: v.update(clearance_m=-1.0), "venue.clearance_m: must be a finite length"),
    ],
)
def test_a_bad_venue_names_its_key(hall, change, message):
    bad = copy.deepcopy(hall)
    change(bad["venue"])
    for ask in (bd.perform, bd.tempo):
        with pytest.raises(ValueError) as caught:
            ask(bad)
        assert str(caught.value).startswith(message), str(caught.value)
        assert "\n" not in str(caught.value)

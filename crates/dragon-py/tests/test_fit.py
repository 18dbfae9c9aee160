"""fit: the document of `dragon fit --json` (files removed) for the same configuration and
flags, on the hall of routes/hall.toml; bad arguments raise ValueError naming the key."""

import pathlib

import pytest

import bench_dragon as bd


HALL = pathlib.Path(__file__).resolve().parents[3] / "routes" / "hall.toml"


def test_fit_of_the_route_in_force_equals_the_cli_json(run_cli):
    text = HALL.read_text(encoding="utf-8")
    code, expected, stderr = run_cli("fit", text)
    assert code == 0, stderr
    expected.pop("files", None)
    d = bd.fit(bd.load_config(HALL))
    assert d == expected
    assert d["fits"] is True and d["benches"] == 40 and d["margin_m"] >= 0


def test_fit_of_a_figure_with_lanes_and_benches_equals_the_cli_json(run_cli):
    text = HALL.read_text(encoding="utf-8")
    code, expected, stderr = run_cli(
        "fit", text, "--figure", "serpentine", "--lanes", "4", "--benches", "30"
    )
    assert code == 0, stderr
    expected.pop("files", None)
    d = bd.fit(bd.load_config(HALL), figure="serpentine", lanes=4, benches=30)
    assert d == expected
    assert d["figure"] == "serpentine of 4 lanes" and d["benches"] == 30


def test_bad_arguments_name_their_key():
    hall = bd.load_config(HALL)
    for kwargs, key in [
        ({"figure": "square"}, "figure"),
        ({"figure": "serpentine", "lanes": 0}, "lanes"),
        ({"figure": "circle", "benches": "all"}, "benches"),
        ({"figure": "circle", "benches": 1}, "dragon.benches"),
    ]:
        with pytest.raises(ValueError, match=f"^{key}: "):
            bd.fit(hall, **kwargs)
    with pytest.raises(ValueError, match="^venue: "):
        bd.fit({"dragon": {"benches": 20}}, figure="circle")
    no_route = {k: v for k, v in hall.items() if k != "route"}
    with pytest.raises(ValueError, match="^figure: "):
        bd.fit(no_route)


def test_the_door_refusals_name_their_key_without_dashes():
    hall = bd.load_config(HALL)
    with_door = dict(hall)
    with_door["venue"] = dict(hall["venue"], entrance={"x_m": 12.0, "y_m": 0.0, "width_m": 2.5})
    no_door = dict(hall)
    no_door["venue"] = {k: v for k, v in hall["venue"].items() if k != "entrance"}
    with pytest.raises(ValueError, match="^rotate: "):
        bd.fit(with_door, figure="circle", entrance=True, rotate=True)
    with pytest.raises(ValueError, match="^entrance: "):
        bd.fit(with_door, entrance=True)
    with pytest.raises(ValueError, match="^venue.entrance: "):
        bd.fit(no_door, figure="circle", entrance=True)

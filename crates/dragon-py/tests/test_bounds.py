"""Input that once crashed the interpreter, read without bound or was silently accepted: each is
now a ValueError (or TypeError) naming what is wrong, within a time limit."""

import os
import signal
import sys

import numpy as np
import pytest

import bench_dragon as bd


@pytest.fixture(autouse=True)
def time_limit():
    """Every test here gets 30 s; a hang fails it instead of stalling the suite."""

    def expired(signum, frame):
        raise TimeoutError("ran past 30 s")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(30)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


def test_a_device_is_not_read_without_bound():
    with pytest.raises(ValueError) as caught:
        bd.load_config("/dev/zero")
    assert "/dev/zero" in str(caught.value)
    assert "a device, not a regular file" in str(caught.value)


def test_a_pipe_without_a_writer_is_refused_not_waited_on(tmp_path):
    fifo = tmp_path / "config.toml"
    os.mkfifo(fifo)
    with pytest.raises(ValueError) as caught:
        bd.load_config(str(fifo))
    assert "a pipe, not a regular file" in str(caught.value)


def test_a_dict_that_contains_itself_is_refused_not_a_crash():
    config = {"coil": {}}
    config["coil"]["self"] = config
    with pytest.raises(ValueError) as caught:
        bd.coil_table(config)
    assert "nested more than" in str(caught.value)


def test_a_dict_nested_a_hundred_thousand_deep_is_refused():
    deep = {}
    inner = deep
    for _ in range(100_000):
        inner["a"] = {}
        inner = inner["a"]
    limit = sys.getrecursionlimit()
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"coil": deep})
    assert "nested more than" in str(caught.value)
    assert sys.getrecursionlimit() == limit


def test_a_table_must_be_a_table():
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"coil": []})
    assert str(caught.value).startswith("coil: must be a table"), str(caught.value)


def test_a_boolean_is_not_a_moment():
    with pytest.raises(TypeError) as caught:
        bd.formation(True)
    assert str(caught.value).startswith("t_s:"), str(caught.value)


def test_the_key_is_named_once():
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"coil": {"pitch_m": "wide"}})
    message = str(caught.value)
    assert message.startswith("coil.pitch_m: "), message
    assert message.count("coil.pitch_m") == 1, message


def test_a_numpy_array_is_called_a_list_not_an_integer():
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"coil": {"pitch_m": np.array([0.56])}})
    message = str(caught.value)
    assert message.startswith("coil.pitch_m: must be a number"), message
    assert "integer" not in message and "whole number" not in message, message


def test_numpy_scalars_are_still_numbers():
    table = bd.coil_table({"coil": {"pitch_m": np.float64(0.56), "duration_s": np.int64(2)}})
    assert table is not None


def test_an_arc_far_smaller_than_a_bench_is_refused():
    route = {
        "segment": [
            {"kind": "line", "length_m": 10.0},
            {"kind": "arc", "radius_m": 1e-12, "angle_deg": 180.0},
            {"kind": "line", "length_m": 10.0},
        ]
    }
    with pytest.raises(ValueError) as caught:
        bd.perform({"route": route})
    assert str(caught.value).startswith("route.segment[2].radius_m:"), str(caught.value)


def test_a_huge_int_for_a_number_key_is_judged_as_that_number():
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"coil": {"pitch_m": 10**30}})
    message = str(caught.value)
    assert message.startswith("coil.pitch_m: "), message
    assert "whole number" not in message, message


def test_a_huge_int_for_a_count_key_is_refused_as_a_count():
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"dragon": {"benches": 10**30}})
    message = str(caught.value)
    assert message.startswith("dragon.benches: "), message
    assert "9.2e18" not in message, message


def test_an_int_beyond_any_float_is_refused():
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"coil": {"pitch_m": 10**400}})
    message = str(caught.value)
    assert message == "coil.pitch_m: is too large for any number, got 1e400", message


def test_tables_are_bounded_as_the_cli_bounds_them(run_cli):
    # A turn table whose workbook would need more than 1 GiB: refused at once, as `dragon turn`
    # refuses it, before any handle is placed.
    config = {"turn": {"from_s": -500.0, "to_s": 500.0, "step_s": 0.1}}
    with pytest.raises(ValueError) as caught:
        bd.turn_table(config)
    assert str(caught.value).startswith("turn.step_s:"), str(caught.value)
    code, _, stderr = run_cli("turn", config)
    assert code == 2
    assert stderr.splitlines()[-1] == f"dragon: {caught.value}"
    # The route table: the limit of `dragon perform --table`, not one of its own.
    route = {"route": {"step_s": 0.001, "segment": [{"kind": "line", "length_m": 200.0}]}}
    with pytest.raises(ValueError) as caught:
        bd.route_table(route)
    assert str(caught.value).startswith("route.step_s:"), str(caught.value)

"""Bad input raises ValueError with the CLI's one-line message; a panic becomes RuntimeError."""

import pytest

import bench_dragon as bd

# (config, function, the key the message starts with)
BAD = [
    ({"coil": {"pitch_m": -1.0}}, bd.coil_table, "coil.pitch_m"),
    ({"coil": {"step_s": 0.0}}, bd.coil_table, "coil.step_s"),
    ({"coil": {"duration_s": 1e4}}, bd.coil_table, "coil.duration_s"),
    ({"dragon": {"benches": 1}}, bd.coil_table, "dragon.benches"),
    ({"dragon": {"hole_offset_m": 2.0}}, bd.coil_table, "dragon.hole_offset_m"),
    ({"turn": {"ratio": 0.0}}, bd.turn_table, "turn.ratio"),
    ({"turn": {"from_s": 10.0, "to_s": 0.0}}, bd.turn_table, "turn.to_s"),
]


@pytest.mark.parametrize("config,function,key", BAD)
def test_bad_values_raise_value_error_naming_the_key(config, function, key):
    with pytest.raises(ValueError) as caught:
        function(config)
    assert str(caught.value).startswith(key + ":"), str(caught.value)
    assert "\n" not in str(caught.value)


@pytest.mark.parametrize("config,function,key", BAD)
def test_messages_are_the_cli_messages(run_cli, config, function, key):
    subcommand = "coil" if function is bd.coil_table else "turn"
    code, _, stderr = run_cli(subcommand, config)
    assert code == 2
    with pytest.raises(ValueError) as caught:
        function(config)
    assert stderr == "dragon: " + str(caught.value)


@pytest.mark.parametrize(
    "config,word",
    [
        ({"coil": {"pitch": 0.5}}, "pitch"),
        ({"coils": {}}, "coils"),
        ({"coil": {"pitch_m": "wide"}}, "pitch_m"),
    ],
)
def test_unknown_keys_and_wrong_types_raise_value_error(config, word):
    with pytest.raises(ValueError, match=word):
        bd.coil_table(config)


@pytest.mark.parametrize("config", [[1, 2], "coil", 3.0, {"coil": 5}])
def test_a_config_that_is_not_a_dict_of_tables_raises_value_error(config):
    with pytest.raises(ValueError, match="config|coil"):
        bd.coil_table(config)


def test_none_is_the_contest():
    a = bd.coil_table(None)
    b = bd.coil_table({})
    assert (a[1] == b[1]).all()


def test_bad_formation_arguments_raise_value_error():
    with pytest.raises(ValueError, match="motion"):
        bd.formation(0.0, motion="walk")
    with pytest.raises(ValueError, match="t_s"):
        bd.formation(float("nan"))
    with pytest.raises(ValueError, match="t_s"):
        bd.formation(1e6)


def test_a_panic_raises_runtime_error_and_the_interpreter_goes_on():
    with pytest.raises(RuntimeError, match="internal error"):
        bd._native._panic_inside_guard()
    # Still alive, and still computing.
    assert bd.coil_table()[1].shape == (301, 224, 2)


def test_load_config_reads_a_file_into_a_config_dict(tmp_path, run_cli):
    path = tmp_path / "dragon.toml"
    path.write_text("[coil]\npitch_m = 0.6\n\n[dragon]\nbenches = 50\n", encoding="utf-8")
    config = bd.load_config(path)
    assert config == {"coil": {"pitch_m": 0.6}, "dragon": {"benches": 50}}
    assert bd.load_config(str(path)) == config
    assert bd.parse_config(path.read_text(encoding="utf-8")) == config
    assert bd.coil_table(config)[1].shape == (301, 51, 2)


def test_load_config_raises_the_cli_message(tmp_path, dragon_bin):
    import subprocess

    for text in ("[coil]\npitch_m = -1\n", "[coil]\npitch = 1\n", "[coil\n"):
        path = tmp_path / "bad.toml"
        path.write_text(text, encoding="utf-8")
        with pytest.raises(ValueError) as caught:
            bd.load_config(path)
        done = subprocess.run([str(dragon_bin), "coil", "--config", str(path), "--out",
                               str(tmp_path / "out")], capture_output=True, text=True)
        assert done.returncode == 2
        assert done.stderr.strip() == "dragon: " + str(caught.value)
    with pytest.raises(OSError):
        bd.load_config(tmp_path / "missing.toml")


def test_numpy_scalars_are_values():
    import numpy as np

    config = {"dragon": {"benches": np.int64(20)}, "coil": {"pitch_m": np.float32(0.625)}}
    _, positions, _ = bd.coil_table(config)
    assert positions.shape == (301, 21, 2)
    assert positions[0, 0, 0] == pytest.approx(16 * 0.625)


@pytest.mark.parametrize(
    "value,reason",
    [(None, "None"), (float("nan"), "finite"), (object(), "not a configuration value")],
)
def test_values_that_toml_cannot_hold_name_their_key(value, reason):
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"coil": {"pitch_m": value}})
    assert str(caught.value).startswith("coil.pitch_m:")
    assert reason in str(caught.value)


# A value of the wrong type: the dotted key once, what it takes in words, the value as Python
# wrote it; no line of the TOML the dict becomes, no Rust type.
WRONG_TYPES = [
    ({"coil": {"pitch_m": "0.55"}}, "coil.pitch_m: must be a number, got '0.55'"),
    ({"coil": 0.5}, "coil: must be a table, got 0.5"),
    ({"dragon": {"benches": 50.0}}, "dragon.benches: must be a whole number, got 50.0"),
    ({"turn": {"radius_m": [4.5]}}, "turn.radius_m: must be a number, got [4.5]"),
    ({"dragon": {"width_m": True}}, "dragon.width_m: must be a number, got True"),
    (
        {"route": {"segment": [{"kind": "line", "length_m": 1.0}, {"kind": "line", "length_m": "long"}]}},
        "route.segment[2].length_m: must be a number, got 'long'",
    ),
]


@pytest.mark.parametrize("config,message", WRONG_TYPES)
def test_a_wrong_type_names_the_key_once_in_words(config, message):
    function = bd.route_table if "route" in config else bd.coil_table
    with pytest.raises(ValueError) as caught:
        function(config)
    assert str(caught.value) == message
    for leak in ("config line", "f64", "i64", "struct", "invalid type"):
        assert leak not in str(caught.value)


def test_an_unknown_key_is_named_once_with_the_key_meant_or_the_keys_of_its_table():
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"coil": {"pitch": 0.5}})
    message = str(caught.value)
    assert message == "coil.pitch: unknown key of [coil]; did you mean `pitch_m`?", message
    with pytest.raises(ValueError) as caught:
        bd.coil_table({"coil": {"colour": 1}})
    message = str(caught.value)
    assert message.startswith("coil.colour: unknown key of [coil], which takes `pitch_m`"), message
    assert "config line" not in message
    assert message.count("coil.colour") == 1


def test_a_config_that_is_not_a_dict_quotes_it():
    with pytest.raises(ValueError) as caught:
        bd.coil_table([1, 2])
    assert str(caught.value).startswith("config: must be a dict of tables")
    assert str(caught.value).endswith("got [1, 2]")


@pytest.mark.parametrize("t_s", ["10", b"10", None, [1.0]])
def test_formation_names_its_time_argument(t_s):
    with pytest.raises(TypeError) as caught:
        bd.formation(t_s)
    assert str(caught.value) == f"t_s: must be a number of seconds, got {t_s!r}"

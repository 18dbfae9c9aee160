"""coil_table and turn_table: the published values, shapes and dtypes, and the CLI's numbers."""

import numpy as np
import pytest

import bench_dragon as bd

# problem.md, question 1: (handle, time, x, y, speed).
Q1 = [
    (0, 0, 8.800000, 0.000000, 1.0),
    (0, 60, 5.799209, -5.771092, 1.0),
    (0, 120, -4.084887, -6.304479, 1.0),
    (0, 180, -2.963609, 6.094780, 1.0),
    (0, 240, 2.594494, -5.356743, 1.0),
    (0, 300, 4.420274, 2.320429, 1.0),
    (1, 0, 8.363824, 2.826544, 0.999971),
    (1, 60, 7.456758, -3.440399, 0.999961),
    (1, 120, -1.445473, -7.405883, 0.999945),
    (1, 180, -5.237118, 4.359627, 0.999917),
    (1, 240, 4.821221, -3.561949, 0.999859),
    (1, 300, 2.459489, 4.402476, 0.999709),
    (51, 0, -9.518732, 1.341137, 0.999742),
    (51, 300, -6.301346, 0.465829, 0.998065),
    (223, 0, -5.305444, -10.676584, 0.999311),
    (223, 300, 1.785033, 9.301164, 0.996478),
]


def rounded(value):
    """Round to the 6 decimals of the result files (and fold -0.000000 into 0.000000)."""
    return round(float(value), 6) + 0.0


@pytest.fixture(scope="module")
def coil():
    return bd.coil_table()


@pytest.fixture(scope="module")
def turn():
    return bd.turn_table()


def test_coil_table_shapes_and_dtypes(coil):
    times_s, positions, speeds = coil
    assert times_s.shape == (301,)
    assert positions.shape == (301, 224, 2)
    assert speeds.shape == (301, 224)
    for a in coil:
        assert isinstance(a, np.ndarray)
        assert a.dtype == np.float64
        assert a.flags["C_CONTIGUOUS"]
    np.testing.assert_array_equal(times_s, np.arange(301.0))


@pytest.mark.parametrize("handle,time_s,x_m,y_m,speed_m_s", Q1)
def test_coil_table_matches_the_published_values(coil, handle, time_s, x_m, y_m, speed_m_s):
    times_s, positions, speeds = coil
    row = int(np.flatnonzero(times_s == time_s)[0])
    assert rounded(positions[row, handle, 0]) == x_m
    assert rounded(positions[row, handle, 1]) == y_m
    assert rounded(speeds[row, handle]) == speed_m_s


def test_turn_table_matches_the_published_values(turn):
    times_s, positions, speeds = turn
    assert times_s.shape == (201,)
    assert positions.shape == (201, 224, 2)
    assert speeds.shape == (201, 224)
    assert times_s[0] == -100.0 and times_s[-1] == 100.0
    start = int(np.flatnonzero(times_s == 0.0)[0])
    assert [rounded(v) for v in positions[start, 0]] == [-2.711856, -3.591078]
    assert [rounded(v) for v in positions[0, 0]] == [7.778034, 3.717164]
    assert [rounded(v) for v in positions[0, 1]] == [6.209273, 6.108521]
    assert rounded(speeds[0, 1]) == 0.999904


def test_chords_equal_the_handle_spacings(coil):
    _, positions, _ = coil
    chords = np.linalg.norm(np.diff(positions, axis=1), axis=2)
    spacings = np.full(223, 1.65)
    spacings[0] = 2.86
    np.testing.assert_allclose(chords, np.broadcast_to(spacings, chords.shape), atol=1e-9)


def test_config_changes_the_table():
    times_s, positions, speeds = bd.coil_table(
        {"dragon": {"benches": 10}, "coil": {"duration_s": 5, "step_s": 0.5, "pitch_m": 0.6}}
    )
    assert times_s.shape == (11,)
    assert positions.shape == (11, 11, 2)
    assert speeds.shape == (11, 11)
    # The head starts at theta = 32 pi on the 0.6 m spiral: r = 16 * 0.6.
    assert positions[0, 0, 0] == pytest.approx(9.6)


def _summary_equals_table(document, table):
    times_s, positions, speeds = table
    checked = 0
    for row in document["summary"]:
        h = row["handle"]
        for state in row["states"]:
            t = int(np.flatnonzero(times_s == state["time_s"])[0])
            assert positions[t, h, 0] == state["x_m"]
            assert positions[t, h, 1] == state["y_m"]
            assert speeds[t, h] == state["speed_m_s"]
            checked += 1
    assert checked > 10


def test_coil_table_equals_the_cli_summary(run_cli, coil):
    code, document, stderr = run_cli("coil")
    assert code == 0, stderr
    assert document["handles"] == coil[1].shape[1]
    _summary_equals_table(document, coil)


def test_turn_table_equals_the_cli_summary(run_cli, turn):
    code, document, stderr = run_cli("turn")
    assert code == 0, stderr
    _summary_equals_table(document, turn)

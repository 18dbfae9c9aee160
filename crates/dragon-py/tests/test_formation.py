"""formation(): one moment, its arrays, and an independent shapely check of the collision
answer (question 2): at T the first pair touches, 1 ms before it no two non-neighbouring
benches overlap."""

import threading
import time

import numpy as np
import pytest
from shapely import STRtree
from shapely.geometry import Polygon

import bench_dragon as bd

T_PUBLISHED_S = 412.473838
HALF_WIDTH_M = 0.15
OVERHANG_M = 0.275


def termination_time_s():
    """T from the engine's collide() when the package has it, else the published value."""
    collide = getattr(bd, "collide", None)
    return collide()["time_s"] if collide else T_PUBLISHED_S


def outlines_from_handles(positions):
    """Bench outlines rebuilt from the handle positions alone, with the contest board sizes:
    0.275 m beyond each handle along the bench, 0.15 m to each side."""
    front, rear = positions[:-1], positions[1:]
    axis = front - rear
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    normal = np.stack([-axis[:, 1], axis[:, 0]], axis=1)
    a = axis * OVERHANG_M
    n = normal * HALF_WIDTH_M
    corners = np.stack([front + a + n, rear - a + n, rear - a - n, front + a - n], axis=1)
    return [Polygon(c) for c in corners], corners


def overlapping_pairs(polygons, min_area_m2=0.0):
    """Non-neighbouring pairs (1-based) whose outlines overlap with area above min_area_m2."""
    tree = STRtree(polygons)
    found = []
    left, right = tree.query(polygons, predicate="intersects")
    for i, j in zip(left, right):
        if j >= i + 2 and polygons[i].intersection(polygons[j]).area > min_area_m2:
            found.append((i + 1, j + 1))
    return found


def test_formation_arrays():
    f = bd.formation(60.0)
    assert f["time_s"] == 60.0
    assert f["positions_m"].shape == (224, 2)
    assert f["velocities_m_s"].shape == (224, 2)
    assert f["speeds_m_s"].shape == (224,)
    assert f["outlines_m"].shape == (223, 4, 2)
    for key in ("positions_m", "velocities_m_s", "speeds_m_s", "outlines_m"):
        assert f[key].dtype == np.float64
    np.testing.assert_allclose(np.linalg.norm(f["velocities_m_s"], axis=1), f["speeds_m_s"])
    assert [round(v, 6) for v in f["positions_m"][1]] == [7.456758, -3.440399]
    assert f["closest"]["separation_m"] > 0


def test_formation_equals_the_table_row():
    times_s, positions, speeds = bd.coil_table()
    f = bd.formation(120.0)
    np.testing.assert_array_equal(f["positions_m"], positions[120])
    np.testing.assert_array_equal(f["speeds_m_s"], speeds[120])


def test_route_formation_equals_the_turn_table_row():
    times_s, positions, speeds = bd.turn_table()
    f = bd.formation(-100.0, motion="route")
    np.testing.assert_array_equal(f["positions_m"], positions[0])
    np.testing.assert_array_equal(f["speeds_m_s"], speeds[0])


def test_outlines_match_the_independent_rebuild():
    f = bd.formation(200.0)
    _, corners = outlines_from_handles(f["positions_m"])
    np.testing.assert_allclose(f["outlines_m"], corners, atol=1e-12)


def test_question_2_at_t_the_pair_touches():
    t_s = termination_time_s()
    f = bd.formation(t_s)
    polygons, _ = outlines_from_handles(f["positions_m"])
    # The published answer: the head (bench 1) and body section 8 (bench 9).
    assert f["closest"]["benches"] == (1, 9)
    head, other = polygons[0], polygons[8]
    tolerance_m = 1e-8 if t_s != T_PUBLISHED_S else 2e-6
    assert head.distance(other) <= tolerance_m
    assert head.intersection(other).area <= tolerance_m * 0.3
    # No other pair is any closer.
    assert overlapping_pairs(polygons, min_area_m2=tolerance_m * 0.3) == []


def test_question_2_one_millisecond_before_t_nothing_overlaps():
    f = bd.formation(termination_time_s() - 1e-3)
    polygons, _ = outlines_from_handles(f["positions_m"])
    assert overlapping_pairs(polygons) == []
    assert polygons[0].distance(polygons[8]) > 0


def test_the_gil_is_released_during_a_computation():
    """A Python thread keeps counting while the engine computes a long table.

    Holding the GIL, the engine would let the counter run for at most a switch interval or
    two (5 ms each) of the call; released, the counter runs for most of it.
    """
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1

    worker = threading.Thread(target=count)
    worker.start()
    try:
        before = counter[0]
        time.sleep(0.05)
        rate_per_s = (counter[0] - before) / 0.05
        config = {"coil": {"duration_s": 400, "step_s": 0.05}}
        before = counter[0]
        started = time.perf_counter()
        bd.coil_table(config)
        elapsed_s = time.perf_counter() - started
        during = counter[0] - before
    finally:
        stop.set()
        worker.join()
    assert elapsed_s > 0.05, "the call was too short to tell"
    assert during > 0.3 * rate_per_s * elapsed_s, (during, rate_per_s, elapsed_s)

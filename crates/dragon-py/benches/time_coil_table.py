"""Time bench_dragon.coil_table() from Python: the whole call, numpy arrays included.

    python crates/dragon-py/benches/time_coil_table.py [--repeat N]

numpy is imported and one call made before timing, so the figures are for the call alone, not
for importing numpy (about 0.1-0.2 s, once per process). Prints the minimum, median and mean of
N calls in milliseconds.
"""

import argparse
import statistics
import time

import numpy as np

import bench_dragon as bd


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=100, help="timed calls (default 100)")
    args = parser.parse_args()

    started = time.perf_counter()
    times_s, positions, speeds = bd.coil_table()
    first_ms = 1e3 * (time.perf_counter() - started)
    assert positions.shape == (301, 224, 2) and isinstance(positions, np.ndarray)

    samples_ms = []
    for _ in range(args.repeat):
        started = time.perf_counter()
        bd.coil_table()
        samples_ms.append(1e3 * (time.perf_counter() - started))
    print(
        f"coil_table(): 301 x 224 handles, {args.repeat} calls: "
        f"min {min(samples_ms):.2f} ms, median {statistics.median(samples_ms):.2f} ms, "
        f"mean {statistics.fmean(samples_ms):.2f} ms (first call {first_ms:.2f} ms)"
    )


if __name__ == "__main__":
    main()

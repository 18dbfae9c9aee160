"""bench_dragon in a numpy notebook workflow, as a script.

    pip install "./crates/dragon-py[examples]"    # bench_dragon and matplotlib
    python crates/dragon-py/examples/quickstart.py [--out DIR]

1. The question-1 table as numpy arrays: a summary of six handles every 60 s, the slowest
   handle, and the whole table saved as CSV with numpy alone (no pandas).
2. The formation at the termination time T of question 2, drawn with matplotlib into
   DIR/formation_at_T.png, the touching pair in red.
3. The minimum pitch (question 3) for a few radii of the turnaround circle.
"""

import argparse
import pathlib

import numpy as np

import bench_dragon as bd


def question_1(out):
    times_s, positions, speeds = bd.coil_table()
    print(f"question 1: {positions.shape[1]} handles at {times_s.size} times")
    names = {0: "head", 1: "body 1", 51: "body 51", 101: "body 101", 201: "body 201", 223: "tail rear"}
    columns = np.flatnonzero(times_s % 60 == 0)
    # Rounded to the 6 decimals of the result files; + 0.0 turns -0.0 into 0.0.
    shown = np.round(positions[columns], 6) + 0.0
    print(f"{'handle':<10}" + "".join(f"{f'{t:.0f} s':>34}" for t in times_s[columns]))
    for handle, name in names.items():
        cells = "".join(
            f"  ({x:10.6f},{y:10.6f}) {v:.6f}"
            for (x, y), v in zip(shown[:, handle], speeds[columns, handle])
        )
        print(f"{name:<10}{cells}")
    t, h = np.unravel_index(np.argmin(speeds), speeds.shape)
    print(f"slowest handle: {h} at {times_s[t]:.0f} s, {speeds[t, h]:.6f} m/s")

    # The whole table in one CSV: one row per time, x and y of every handle, then the speeds.
    flat = np.column_stack([times_s, positions.reshape(times_s.size, -1), speeds])
    flat = np.round(flat, 6) + 0.0  # the result files' 6 decimals, and no -0.000000
    header = ",".join(
        ["time_s"]
        + [f"{axis}{k}_m" for k in range(positions.shape[1]) for axis in "xy"]
        + [f"speed{k}_m_s" for k in range(positions.shape[1])]
    )
    path = out / "question1.csv"
    np.savetxt(path, flat, delimiter=",", fmt="%.6f", header=header, comments="")
    print(f"wrote {path}")


def question_2(out):
    try:
        import matplotlib
    except ImportError:
        raise SystemExit(
            "quickstart.py: question 2 draws with matplotlib, which is not installed; install it "
            "with the example's extra, pip install \"./crates/dragon-py[examples]\" (from the "
            "repository's root), or with pip install matplotlib"
        ) from None

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    answer = bd.collide()
    t_s = answer["time_s"]
    a, b = answer["benches"]
    f = bd.formation(t_s)
    print(f"question 2: T = {t_s:.6f} s, benches {a} and {b} touch "
          f"(closest pair {f['closest']['benches']}, {f['closest']['separation_m']:.1e} m)")

    fig, ax = plt.subplots(figsize=(7, 7))
    theta = np.linspace(0, 32 * np.pi, 4000)
    r = 0.55 * theta / (2 * np.pi)
    ax.plot(r * np.cos(theta), r * np.sin(theta), color="0.85", lw=0.6, zorder=0)
    for bench, corners in enumerate(f["outlines_m"], start=1):
        touching = bench in (a, b)
        ax.add_patch(Polygon(corners, closed=True, lw=0.6,
                             facecolor="tab:red" if touching else "tab:orange",
                             edgecolor="black", alpha=0.9 if touching else 0.5))
    x, y = f["positions_m"].T
    ax.plot(x, y, ".", ms=2, color="black")
    ax.set_aspect("equal")
    ax.set_xlim(-9.5, 9.5)
    ax.set_ylim(-9.5, 9.5)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"The dragon at T = {t_s:.6f} s: benches {a} and {b} touch")
    path = out / "formation_at_T.png"
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {path}")


def question_3():
    print("question 3: minimum pitch for the turnaround circle")
    for radius_m in (4.0, 4.5, 5.0):
        answer = bd.min_pitch({"turn": {"radius_m": radius_m}})
        print(f"  r = {radius_m:.1f} m: pitch {answer['pitch_m']:.8f} m "
              f"(benches {answer['benches'][0]} and {answer['benches'][1]}, "
              f"head at r = {answer['head_r_m']:.6f} m)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."),
                        help="directory for question1.csv and formation_at_T.png")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    question_1(args.out)
    question_2(args.out)
    question_3()


if __name__ == "__main__":
    main()

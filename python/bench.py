"""Benchmarks of the Python package against its peers and against the Rust library (not a
test: tests check behaviour, this measures). Run it alone on the machine:

    pip install .
    python -m venv peer && peer/bin/pip install "shapely<2" "numpy<2" alphashape
    cargo build --release -p outliner --features parallel --example library_timing  # as the package
    python python/bench.py --alphashape-python peer/bin/python     # everything
    python python/bench.py --only overhead                          # (3) alone
    python python/bench.py --quick --alphashape-python peer/bin/python

Three comparisons, each on the same points in the same run, medians of interleaved runs:
1. ``outliner.concave_hull`` against ``shapely.concave_hull`` at 10⁶ uniform points, λ = 0.1;
2. ``outliner.alpha_shape(optimal=True)`` against the ``alphashape`` package's optimised
   shape (``alphashape.alphashape(points)``, which searches its alpha by bisection) at 10⁵;
   a run longer than ``--limit`` seconds is stopped and reported as a lower bound;
3. the Python call (input checks, the core, index arrays, Shapely geometry) against the
   Rust library call on the same points (``examples/library_timing.rs``, one call per
   process, timed inside it, so process start and reading the points are not counted), for
   ``concave_hull`` and ``alpha_shape(optimal=True)`` at 10⁶. Rounds alternate which of the
   two goes first (ABBA) after a warm-up round of each; the overhead is the median of the
   rounds' ratios, each ratio taken between two runs next to each other in time, so a
   change of load on the shared machine moves both (the ratio of the fastest runs, the
   ones least disturbed, is printed beside it).
"""

from __future__ import annotations

import argparse
import functools
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import shapely

import outliner

ROOT = Path(__file__).resolve().parents[1]


def timed(function, *args, **kwargs):
    start = time.perf_counter()
    result = function(*args, **kwargs)
    return (time.perf_counter() - start) * 1e3, result


def library_ms(binary: Path, points: Path, operation: str, parameter: float) -> float:
    """One Rust library call on the points stored at `points`, timed inside the binary."""
    out = subprocess.run(
        [str(binary), str(points), operation, str(parameter), "1"],
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(out.stdout)["ms"][0]


ALPHASHAPE = """
import json, sys, time
import numpy as np
import alphashape
points = np.fromfile(sys.argv[1], dtype="<f8").reshape(-1, 2)
start = time.perf_counter()
shape = alphashape.alphashape(points)  # no alpha: its optimisation by bisection
print(json.dumps({"ms": (time.perf_counter() - start) * 1e3, "area": shape.area}))
"""


def alphashape_ms(python: str, points: np.ndarray, limit: float) -> tuple[float, float | None]:
    """The alphashape package's optimised shape, run by `python` (an interpreter where
    alphashape works: its optimiser iterates a MultiPoint, which needs Shapely < 2) and
    stopped at `limit` s: (milliseconds, area), or (limit in ms, None) when stopped."""
    with tempfile.NamedTemporaryFile(suffix=".f64") as file:
        points.astype("<f8").tofile(file.name)
        try:
            out = subprocess.run(
                [python, "-c", ALPHASHAPE, file.name], capture_output=True, text=True, timeout=limit, check=True
            )
        except subprocess.TimeoutExpired:
            return limit * 1e3, None
    result = json.loads(out.stdout)
    return result["ms"], result["area"]


def median(values):
    return statistics.median(values)


def overhead(library: Path, rounds: int, n: int, rng: np.random.Generator) -> list[tuple]:
    """(3): per operation (name, n, Python ms, Rust ms, per-round ratios), round by round."""
    points = rng.random((n, 2))
    calls = [
        ("concave_hull, λ = 0.1", lambda: outliner.concave_hull(points, ratio=0.1), "chi", 0.1),
        ("alpha_shape(optimal=True)", lambda: outliner.alpha_shape(points, optimal=True), "alpha-optimal", 0),
    ]
    rows = []
    with tempfile.NamedTemporaryFile(suffix=".f64") as stored:
        points.astype("<f8").tofile(stored.name)
        for name, python_call, operation, parameter in calls:
            rust_call = functools.partial(library_ms, library, Path(stored.name), operation, parameter)
            python_call(), rust_call()  # warm-up, not counted
            python, rust = [], []
            for k in range(rounds):
                if k % 4 in (0, 3):  # ABBA: Python first in rounds 0 and 3, Rust first in 1 and 2
                    python.append(timed(python_call)[0])
                    rust.append(rust_call())
                else:
                    rust.append(rust_call())
                    python.append(timed(python_call)[0])
            rows.append((name, n, python, rust, [p / r for p, r in zip(python, rust)]))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="10⁵ / 10⁴ points, fewer repeats")
    parser.add_argument("--only", choices=["peers", "overhead"], help="run (1, 2) or (3) alone")
    parser.add_argument("--repeats", type=int, default=5, help="runs of outliner in (1, 2)")
    parser.add_argument("--rounds", type=int, default=8, help="interleaved rounds in (3)")
    parser.add_argument("--limit", type=float, default=600.0, help="seconds allowed to alphashape")
    parser.add_argument(
        "--alphashape-python",
        default=sys.executable,
        help="the interpreter that runs alphashape (one with Shapely < 2: alphashape 1.3 fails with Shapely 2)",
    )
    parser.add_argument(
        "--library",
        type=Path,
        default=ROOT / "target" / "release" / "examples" / "library_timing",
        help="the library_timing example binary",
    )
    args = parser.parse_args()
    hull_n, alpha_n = (100_000, 10_000) if args.quick else (1_000_000, 100_000)
    repeats = 3 if args.quick else args.repeats
    rng = np.random.default_rng(2026)
    if args.only != "overhead":
        peers(args, hull_n, alpha_n, repeats, rng)
    if args.only == "peers":
        return
    if not args.library.exists():
        sys.exit(f"{args.library} missing: cargo build --release -p outliner --features parallel --example library_timing")
    print(f"\nPython call against the Rust library call ({args.rounds} interleaved rounds, medians):")
    for name, n, python, rust, ratios in overhead(args.library, args.rounds, hull_n, rng):
        p, r, ratio = median(python), median(rust), median(ratios)
        fastest = min(python) / min(rust) - 1
        print(
            f"{name:28} {n:>9} Python {p:9.1f} ms  Rust {r:9.1f} ms  overhead {100 * (ratio - 1):+5.1f} %"
            f"  (round ratios {min(ratios):.3f}–{max(ratios):.3f}; fastest runs {100 * fastest:+5.1f} %)"
        )


def peers(args: argparse.Namespace, hull_n: int, alpha_n: int, repeats: int, rng: np.random.Generator) -> None:
    """(1) and (2): outliner against Shapely and alphashape."""
    rows = []
    points = rng.random((hull_n, 2))
    multipoint = shapely.MultiPoint(points)
    ours, theirs = [], []
    for k in range(repeats):
        ms, hull = timed(outliner.concave_hull, points, ratio=0.1)
        ours.append(ms)
        if k < 2:  # Shapely takes seconds at 10⁶: two runs
            ms, reference = timed(shapely.concave_hull, multipoint, ratio=0.1)
            theirs.append(ms)
    same = shapely.normalize(hull).equals_exact(shapely.normalize(reference), 0)
    rows.append(("concave_hull, λ = 0.1", hull_n, median(ours), "shapely.concave_hull", median(theirs), f"same polygon: {same}"))

    points = rng.random((alpha_n, 2))
    ours_alpha = []
    for _ in range(repeats):
        ms, shape = timed(outliner.alpha_shape, points, optimal=True)
        ours_alpha.append(ms)
    peer_ms, peer_area = alphashape_ms(args.alphashape_python, points, args.limit)
    note = f"areas {shape.area:.4f} / {peer_area:.4f}" if peer_area is not None else f"stopped after {args.limit:.0f} s: a lower bound"
    rows.append(("alpha_shape(optimal=True)", alpha_n, median(ours_alpha), "alphashape.alphashape", peer_ms, note))

    print(f"{'operation':28} {'points':>9} {'outliner':>11} {'peer':>24} {'peer time':>12} {'speed-up':>9}  note")
    for name, n, mine, peer, other, note in rows:
        print(f"{name:28} {n:>9} {mine:>9.1f}ms {peer:>24} {other:>10.1f}ms {other / mine:>8.1f}×  {note}")


if __name__ == "__main__":
    main()

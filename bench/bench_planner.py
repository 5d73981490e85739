"""Time and score of each solver over segments x candidates, and the optimality gap where the
optimum is known (exact proved it) or against the best known (best of all solvers). Prints JSON.

    .venv/bin/python bench/bench_planner.py [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys

from dance_planner import solvers
from dance_planner.auto import auto
from dance_planner.exact import exact
from dance_planner.objective import Objective
from dance_planner.synthetic import random_problem

SEGMENTS = (8, 16, 32, 64, 128)
CANDIDATES = (10, 40, 160, 640)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="two small sizes only")
    parser.add_argument("--seconds", type=float, default=10.0, help="time budget of exact per instance")
    args = parser.parse_args()
    sizes = [(8, 10), (16, 40)] if args.quick else [(n, k) for n in SEGMENTS for k in CANDIDATES]
    rows = []
    for n, k in sizes:
        objective = Objective.of(random_problem(n, k, seed=n * 1000 + k))
        results = {"exact": exact(objective, seconds=args.seconds), "auto": auto(objective),
                   "genetic": solvers.genetic(objective, seconds=min(args.seconds, 5.0))}
        best = max(r.value for r in results.values())
        proven = results["exact"].proven_optimal
        for name, r in results.items():
            rows.append({"segments": n, "candidates": k, "solver": name, "seconds": round(r.seconds, 3),
                         "score": round(r.value, 6), "proven_optimal": r.proven_optimal,
                         "gap_to_best": round((best - r.value) / abs(best), 6),
                         "gap_is_to": "optimum" if proven else "best known",
                         "gap_to_bound": round(r.gap, 6)})
            print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    print(json.dumps({"benchmark": "planner", "rows": rows,
                      "targets": {"exact_16x40_seconds": 1.0, "auto_64x640_seconds": 2.0, "auto_64x640_gap": 0.01},
                      "machine": {"cpus": os.cpu_count(), "platform": platform.platform()}}))


if __name__ == "__main__":
    main()

"""The cost of calling covnav from Python over calling it from C++: Predictor.predict for 20
agents and Planner.plan among 10 pedestrians, timed in one run on both sides
(tests/python/cpp_reference.cpp makes the same calls in C++ and times the call alone). Prints the
medians and their difference (docs/results.md, "Python bindings (issue 29)").

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py --build build
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import time

import covnav

T0_S = 100.0
PLAN = dict(iterations=300, seed=1)
BOUNDS = [[-1.0, -1.0], [16.0, 16.0]]
START = [T0_S, 0.5, 7.5, 0.0, 0.8]
GOAL = [14.5, 7.5]


def median_ms(call, repeats):
    times = []
    for _ in range(repeats):
        begin = time.perf_counter()
        call()
        times.append((time.perf_counter() - begin) * 1e3)
    return statistics.median(times)


def run_reference(reference, *args):
    """The C++ side's stdout and its median_ms."""
    out = subprocess.run([reference, *map(str, args)], check=True, capture_output=True, text=True)
    return out.stdout, float(out.stdout.split("median_ms ")[-1])


def without_timings(plan_json):
    d = json.loads(plan_json)
    d.pop("timings")
    return d


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build", help="the build folder")
    parser.add_argument("--predictor", default="recommended")
    parser.add_argument("--repeats", type=int, default=200, help="predict calls per side")
    parser.add_argument("--plan-repeats", type=int, default=30, help="plan calls per side")
    args = parser.parse_args()
    reference = pathlib.Path(args.build, "tests", "covnav_python_reference")

    predictor = covnav.Predictor(args.predictor)
    rows = covnav.synthetic_walkers(agents=20, t0_s=T0_S)
    predictor.predict(rows, t0=T0_S)  # warm-up
    py = median_ms(lambda: predictor.predict(rows, t0=T0_S), args.repeats)
    _, cpp = run_reference(reference, "predict", "synthetic:20", T0_S, args.predictor, args.repeats)
    print(f"predict, 20 agents ({args.predictor}): Python {py:.3f} ms, C++ {cpp:.3f} ms, "
          f"overhead {py - cpp:+.3f} ms ({(py - cpp) / cpp:+.1%})")

    predictions = covnav.Predictor(args.predictor).predict(
        covnav.synthetic_walkers(agents=10, t0_s=T0_S), t0=T0_S)
    world = covnav.PlanningWorld(BOUNDS)
    planner = covnav.Planner(**PLAN)

    def plan():
        covnav.restart_random_seed(PLAN["seed"])
        return planner.plan(START, GOAL, predictions, world)

    first = plan()  # warm-up (the planner's cost-to-go field for this goal)
    py = median_ms(plan, args.plan_repeats)
    out, cpp = run_reference(reference, "plan", "synthetic:10", T0_S, args.predictor,
                             PLAN["iterations"], PLAN["seed"], *BOUNDS[0], *BOUNDS[1], *START,
                             *GOAL, args.plan_repeats)
    same = without_timings(first.to_json()) == without_timings(out[: out.index("\nagents ")])
    print(f"plan, 10 pedestrians ({PLAN['iterations']} iterations): Python {py:.3f} ms, "
          f"C++ {cpp:.3f} ms, overhead {py - cpp:+.3f} ms ({(py - cpp) / cpp:+.1%}); "
          f"the same plan on both sides: {same}")


if __name__ == "__main__":
    main()

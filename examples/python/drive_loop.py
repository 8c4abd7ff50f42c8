"""Drives covnav's navigation loop through a synthetic crowd from Python: a simulated tracker
feeds the loop every 0.4 s, the robot executes the velocity commands at 10 Hz, and the drive
ends at the goal or at its time limit. Prints success and the promised risk, plots the drive to a
PNG (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/drive_loop.py --out drive.png
"""

import argparse
import math

import numpy as np

import covnav
from example_common import plt

PERIOD_S, CONTROL_S = 0.4, 0.1
CONTACT_M = 0.6  # robot radius + pedestrian radius


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agents", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--predictor", default="recommended")
    parser.add_argument("--iterations", type=int, default=300, help="planner iteration budget")
    parser.add_argument("--out", default="drive_loop.png")
    args = parser.parse_args()

    crowd = covnav.synthetic_recording(agents=args.agents, seed=args.seed, frames=60)  # 24 s
    world = covnav.PlanningWorld([[-1.0, -1.0], [16.0, 16.0]])
    loop = covnav.NavigationLoop(world, covnav.Predictor(args.predictor), delta=0.05,
                                 iterations=args.iterations)
    goal, tolerance = np.array([14.5, 7.5]), 0.3
    t, x, y, theta, v = 3.2, 0.5, 7.5, 0.0, 0.0  # after 2.8 s of tracks
    path, closest, reached = [(x, y)], math.inf, False
    while t < crowd[:, 1].max() - PERIOD_S and not reached:
        tracks = crowd[crowd[:, 1] <= t + 1e-9]  # what the tracker has seen so far
        plan = loop.cycle(tracks, [t, x, y, theta, v], goal, goal_tolerance=tolerance).plan
        for _ in range(round(PERIOD_S / CONTROL_S)):
            v, omega = loop.command_at(plan, t)
            x, y = x + v * math.cos(theta) * CONTROL_S, y + v * math.sin(theta) * CONTROL_S
            theta, t = theta + omega * CONTROL_S, t + CONTROL_S
            path.append((x, y))
        now = crowd[np.abs(crowd[:, 1] - t) < 1e-6]  # the crowd at this cycle's end
        if len(now):
            closest = min(closest, float(np.min(np.hypot(now[:, 2] - x, now[:, 3] - y))))
        reached = math.hypot(goal[0] - x, goal[1] - y) <= tolerance + 0.05
    loop.settle(t)
    success = reached and closest > CONTACT_M
    print(f"success: {success} (goal {'reached' if reached else 'not reached'} at t = {t:.1f} s, "
          f"closest pedestrian {closest:.2f} m)")
    print(f"promised risk: {loop.promised:.4f} (sum of the executed plans' bounds)")

    fig, ax = plt.subplots(figsize=(6, 6))
    for agent in np.unique(crowd[:, 0]):
        r = crowd[(crowd[:, 0] == agent) & (crowd[:, 1] <= t)]
        ax.plot(r[:, 2], r[:, 3], "-", color="0.6", lw=0.8)
    path = np.array(path)
    ax.plot(path[:, 0], path[:, 1], "-", color="tab:blue", lw=2, label="robot")
    ax.add_patch(plt.Circle(goal, tolerance, color="tab:green", alpha=0.5))
    ax.set_aspect("equal")
    ax.legend(loc="upper left")
    ax.set_title(f"success {success}, promised risk {loop.promised:.3f}")
    fig.savefig(args.out, dpi=120, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()

"""Plans once through the crowd of an ETH/UCY file and plots the plan, the predictions and the
per-step risk to a PNG (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_crowd.py --out plan.png
"""

import covnav
from example_common import draw_prediction, draw_tracks, plt, scene_parser, tracks_file


def main():
    parser = scene_parser(__doc__, "plan_crowd.png", "plan start time in s")
    parser.add_argument("--iterations", type=int, default=300, help="planner iteration budget")
    args = parser.parse_args()

    rows = covnav.read_tracks(tracks_file(args))
    predictions = covnav.Predictor("recommended").predict(rows, t0=args.t0)
    world = covnav.PlanningWorld([[-8.0, -4.0], [15.0, 14.0]],
                                 [{"circle": {"center": [3.0, 8.5], "radius": 0.6}}])
    start = [args.t0, 2.0, 2.0, 0.8, 0.5]  # t_s, x, y, heading, speed
    goal = [8.0, 9.0]
    planner = covnav.Planner(delta=0.05, iterations=args.iterations, seed=1)
    result = planner.plan(start, goal, predictions, world)

    fig, (ax, risk) = plt.subplots(2, 1, figsize=(7, 8), height_ratios=[3, 1])
    draw_tracks(ax, rows, args.t0)
    for p in predictions.values():
        draw_prediction(ax, p, "tab:orange")
    ax.add_patch(plt.Circle((3.0, 8.5), 0.6, color="0.3"))
    before = result.trajectory_before_refinement
    ax.plot(before[:, 1], before[:, 2], "--", color="tab:blue", lw=1, label="search")
    ax.plot(result.trajectory[:, 1], result.trajectory[:, 2], "-", color="tab:blue", lw=2,
            label="refined plan")
    ax.plot(*start[1:3], "s", color="tab:blue")
    ax.add_patch(plt.Circle(goal, 0.3, color="tab:green", alpha=0.5))
    ax.set_aspect("equal")
    ax.set_xlim(-2, 12)
    ax.set_ylim(0, 12)
    ax.legend(loc="upper left")
    ax.set_title(f"{result.status}: risk bound {result.risk_joint:.4f} <= delta {result.delta}")
    risk.step(result.trajectory[:-1, 0] - args.t0, result.risk_per_step, where="post")
    risk.set_xlabel("time from start (s)")
    risk.set_ylabel("risk per step")
    fig.savefig(args.out, dpi=120, bbox_inches="tight")
    print(f"{result.status}: {result.message}")
    print(f"wrote {args.out} (risk bound {result.risk_joint:.4g}, "
          f"{result.timings['total_ms']:.1f} ms)")


if __name__ == "__main__":
    main()

"""Predicts every pedestrian of an ETH/UCY file at one time and plots the predicted means with
their 1-sigma ellipses to a PNG (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/predict_eth.py --out predict.png
"""

import covnav
from example_common import draw_prediction, draw_tracks, plt, scene_parser, tracks_file


def main():
    parser = scene_parser(__doc__, "predict_eth.png", "prediction time in s")
    parser.add_argument("--predictor", default="recommended")
    args = parser.parse_args()

    rows = covnav.read_tracks(tracks_file(args))
    predictions = covnav.Predictor(args.predictor).predict(rows, t0=args.t0)
    fig, ax = plt.subplots(figsize=(7, 6))
    draw_tracks(ax, rows, args.t0)
    colors = plt.get_cmap("tab10")
    for i, p in enumerate(predictions.values()):
        draw_prediction(ax, p, colors(i % 10))
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{args.predictor}: {len(predictions)} pedestrians at t0 = {args.t0:g} s, "
                 "4.8 s ahead, 1-sigma")
    fig.savefig(args.out, dpi=120, bbox_inches="tight")
    print(f"wrote {args.out} ({len(predictions)} predictions)")


if __name__ == "__main__":
    main()

"""What the examples share: their command line, matplotlib without a display, and drawing
tracks, predicted means and sigma-ellipses."""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the examples draw with it)
import numpy as np  # noqa: E402
from matplotlib.patches import Ellipse  # noqa: E402

import covnav  # noqa: E402


def scene_parser(doc, out, t0_help):
    """An argument parser with --tracks (default: biwi_eth's test file), --t0 and --out."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--tracks", help="a `frame id x y` file (default: biwi_eth's test file)")
    parser.add_argument("--t0", type=float, default=400.0, help=t0_help)
    parser.add_argument("--out", default=out, help="the PNG to write")
    return parser


def tracks_file(args):
    """--tracks, or biwi_eth's test file in the ETH/UCY data folder."""
    return args.tracks or str(pathlib.Path(covnav.data_root() or ".", "eth/test/biwi_eth.txt"))


def draw_prediction(ax, prediction, color, sigma=1.0):
    """The mean path of each component and its sigma-ellipse at every step (alpha ~ weight)."""
    for k in range(prediction.weights.shape[0]):
        steps = prediction.weights[k] > 0
        means = prediction.means[k][steps]
        ax.plot(means[:, 0], means[:, 1], "-", color=color, lw=1)
        for w, mu, cov in zip(prediction.weights[k][steps], means,
                              prediction.covariances[k][steps]):
            values, vectors = np.linalg.eigh(cov)
            angle = np.degrees(np.arctan2(vectors[1, 1], vectors[0, 1]))
            width, height = 2 * sigma * np.sqrt(values[::-1])
            ax.add_patch(Ellipse(mu, width, height, angle=angle, fill=False, color=color,
                                 alpha=max(0.15, float(w)), lw=0.6))


def draw_tracks(ax, rows, t0_s, color="0.4", history_s=2.8):
    """Each agent's observed samples in (t0 - history_s, t0] as a line ending in a dot."""
    recent = rows[(rows[:, 1] <= t0_s + 1e-9) & (rows[:, 1] > t0_s - history_s - 1e-9)]
    for agent in np.unique(recent[:, 0]):
        r = recent[recent[:, 0] == agent]
        ax.plot(r[:, 2], r[:, 3], "-", color=color, lw=1)
        ax.plot(r[-1, 2], r[-1, 3], "o", color=color, ms=3)

#!/usr/bin/env python3
"""Five-split averages of per-split `covnav evaluate --json` files (one file per split, for runs
too long for one `--split all` command): the point figure of each predictor and agent class is
the mean of its five split figures, as in evaluate's own `average` row; the 95 % intervals of
that row need the bootstrap replicates and are not recomputed here.

Usage: scripts/split_average.py eth.json hotel.json univ.json zara1.json zara2.json
"""
import json
import sys

KEYS = ["ade", "fde", "ppei1", "ppei3", "hdr1", "hdr3", "median_mahalanobis", "nll",
        "coverage_error", "sharpness"]


def main(paths):
    rows = {}
    splits = []
    for p in paths:
        d = json.load(open(p))
        for r in d["rows"]:
            if r["split"] not in splits:
                splits.append(r["split"])
            rows.setdefault((r["predictor"], r["agents"]), {})[r["split"]] = r
    print("| predictor | agents | splits | " + " | ".join(KEYS) + " |")
    print("|---|---|---:|" + "---:|" * len(KEYS))
    for (pred, agents), by_split in rows.items():
        if len(by_split) != len(splits):
            continue
        vals = []
        for k in KEYS:
            xs = [by_split[s][k] for s in splits]
            vals.append(sum(xs) / len(xs))
        print(f"| {pred} | {agents} | {len(splits)} | " + " | ".join(f"{v:.3f}" for v in vals) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])

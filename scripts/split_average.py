#!/usr/bin/env python3
"""Five-split averages of per-split `covnav evaluate --json` files (one or more files per split,
for runs too long for one `--split all` command): the point figure of each predictor and agent
class is the mean of its five split figures, as in evaluate's own `average` row, and with
`--risk` the risk-calibration bins of the "all" rows pooled over the splits (hits over expected
hits, as evaluate's `pooled` rows); the 95 % intervals need the bootstrap replicates and are not
recomputed here.

Usage: scripts/split_average.py [--risk] eth.json hotel.json univ_a.json univ_b.json ...
"""
import json
import sys

KEYS = ["ade", "fde", "ppei1", "ppei3", "hdr1", "hdr3", "median_mahalanobis", "nll",
        "coverage_error", "sharpness"]


def pooled_risk(rows, splits):
    print("\n| predictor | P bin | probes | expected hits | hits | observed/predicted |")
    print("|---|---|---:|---:|---:|---:|")
    for (pred, agents), by_split in rows.items():
        if agents != "all" or len(by_split) != len(splits):
            continue
        bins = {}
        for s in splits:
            for b in by_split[s].get("risk_calibration") or []:
                k = (b["p_lo"], b["p_hi"])
                t = bins.setdefault(k, [0, 0.0, 0])
                t[0] += b["probes"]
                t[1] += b["expected_hits"]
                t[2] += b["hits"]
        for (lo, hi), (n, e, h) in sorted(bins.items()):
            ratio = h / e if e > 0 else float("nan")
            print(f"| {pred} | [{lo:g}, {hi:g}) | {n} | {e:.1f} | {h} | {ratio:.3g} |")


def main(paths):
    risk = "--risk" in paths
    paths = [p for p in paths if p != "--risk"]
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
    if risk:
        pooled_risk(rows, splits)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])

#!/usr/bin/env python3
"""Temporal correlation of standardized prediction errors, from `covnav evaluate --dump DIR`.

For every scored window and step k the standardized error is e_k = L_k^-1 (truth_k - mu_k), with
L_k the Cholesky factor of the step's covariance (the highest-weight component of a mixture).
Under the planner's shared-draw model (planner::TemporalModel::kSharedDraw) e_k is the same
vector at every step; under independent steps it is uncorrelated between steps. Prints, per
file, the correlation of e_k with e_{k+lag} (x and y components pooled, all windows and k) and
the mean of |e_{k+lag} - e_k|^2 / 2 (0 when the draw persists, 1 when independent).

Usage: scripts/error_correlation.py DIR/*.jsonl  (standard library only)
"""
import json
import math
import sys

LAGS = (1, 2, 3, 6, 11)


def standardized(step, truth):
    k = max(range(len(step["weights"])), key=lambda i: step["weights"][i])
    mx, my = step["means"][k]
    (sxx, sxy), (_, syy) = step["covariances"][k]
    l00 = math.sqrt(sxx)
    l10 = sxy / l00
    l11 = math.sqrt(max(syy - l10 * l10, 1e-300))
    dx, dy = truth[0] - mx, truth[1] - my
    ex = dx / l00
    ey = (dy - l10 * ex) / l11
    return ex, ey


def main(paths):
    print("| file | windows | " + " | ".join(f"corr lag {l}" for l in LAGS) + " | " +
          " | ".join(f"half sq. change lag {l}" for l in LAGS) + " |")
    print("|---|---:|" + "---:|" * (2 * len(LAGS)))
    for path in paths:
        sums = {l: [0.0, 0.0, 0.0, 0.0, 0.0, 0] for l in LAGS}  # sx, sy, sxx, syy, sxy, n
        change = {l: [0.0, 0] for l in LAGS}
        windows = 0
        with open(path) as f:
            for line in f:
                rec = json.loads(line)
                truth = {round(t["t_s"], 3): t["p"] for t in rec.get("truth", [])}
                errs = []
                for st in rec["steps"]:
                    p = truth.get(round(st["t_s"], 3))
                    errs.append(standardized(st, p) if p is not None else None)
                windows += 1
                for lag in LAGS:
                    for k in range(len(errs) - lag):
                        a, b = errs[k], errs[k + lag]
                        if a is None or b is None:
                            continue
                        s = sums[lag]
                        for u, v in ((a[0], b[0]), (a[1], b[1])):
                            s[0] += u
                            s[1] += v
                            s[2] += u * u
                            s[3] += v * v
                            s[4] += u * v
                            s[5] += 1
                        change[lag][0] += ((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2) / 4.0
                        change[lag][1] += 1
        corr = []
        for lag in LAGS:
            sx, sy, sxx, syy, sxy, n = sums[lag]
            if n < 2:
                corr.append("-")
                continue
            cov = sxy / n - (sx / n) * (sy / n)
            vx = sxx / n - (sx / n) ** 2
            vy = syy / n - (sy / n) ** 2
            corr.append(f"{cov / math.sqrt(vx * vy):.3f}")
        half = [f"{c[0] / c[1]:.3f}" if c[1] else "-" for c in (change[l] for l in LAGS)]
        print(f"| {path.split('/')[-1]} | {windows} | " + " | ".join(corr) + " | " +
              " | ".join(half) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])

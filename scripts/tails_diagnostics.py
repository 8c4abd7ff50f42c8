#!/usr/bin/env python3
"""Why the calibrated tails miss their targets (issue 11): diagnostics from `covnav evaluate --dump`.

Usage: scripts/tails_diagnostics.py DUMP_DIR [--base covnet] [--cv cv] [--splits eth,hotel,...]
Reads DUMP_DIR/<base>_<split>.jsonl and DUMP_DIR/<cv>_<split>.jsonl (one line per scored target,
docs/predictors.md) and prints, per split and pooled:

1. The sigma floor (every sigma >= 5 cm): the fraction of truths within r_a = 0.05 m *
   sqrt(-2 ln(1 - a)) of the predicted mean. A Gaussian whose sigmas are all >= 5 cm contains
   that disc in its a-ellipse, and so does every proportional scale mixture of such Gaussians
   about that mean (its HDR level of a truth at base Mahalanobis distance d is
   sum_j w_j (1 - exp(-d^2 / (2 s_j))) <= 1 - exp(-r^2 / (2 * 0.05^2))), so no such predictor
   can cover less than that fraction at level a: a lower bound of its coverage curve, and of
   its deviation from the diagonal. Split by moving / standing agents (observed net speed
   below 0.05 m/s, estimated here from the cv mean's speed, which is the observed velocity).
2. The shape: per step, the error of the truth from the base mean in the frame of the
   constant-velocity direction (along / across track), each divided by the predicted standard
   deviation in that direction: mean (bias) and median |z| along and across (equal under a
   correct shape, 0.674 for a correct scale), and the median squared Mahalanobis distance of the
   truth from the base mean and from the cv mean under the base covariance (if truths lie closer
   to the cv point than the base mean implies, a scale mixture about the base mean cannot fix
   disc-hit probabilities of probes placed around the cv point).
"""
import argparse
import json
import math
import os

FLOOR_M = 0.05
STANDING_MPS = 0.05
LEVELS = [0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70,
          0.75, 0.80, 0.85, 0.90, 0.95, 0.99]
HDR1 = 1.0 - math.exp(-0.5)


def load(path):
    out = {}
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            out[(r["scene"], r.get("window_first_frame"), r["agent_id"])] = r
    return out


def moments(step):
    """Mean and covariance of a mixture step (moment matched)."""
    w = step["weights"]
    mx = sum(wi * m[0] for wi, m in zip(w, step["means"]))
    my = sum(wi * m[1] for wi, m in zip(w, step["means"]))
    cxx = cxy = cyy = 0.0
    for wi, m, c in zip(w, step["means"], step["covariances"]):
        dx, dy = m[0] - mx, m[1] - my
        cxx += wi * (c[0][0] + dx * dx)
        cxy += wi * (c[0][1] + dx * dy)
        cyy += wi * (c[1][1] + dy * dy)
    return (mx, my), (cxx, cxy, cyy)


def maha2(e, c):
    cxx, cxy, cyy = c
    det = cxx * cyy - cxy * cxy
    return (cyy * e[0] * e[0] - 2 * cxy * e[0] * e[1] + cxx * e[1] * e[1]) / det


def median(v):
    v = sorted(v)
    n = len(v)
    if n == 0:
        return float("nan")
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def analyse(base, cv):
    """Per-truth records: (class, step, r_m, z_along, z_across, d2_base, d2_cv)."""
    recs = []
    for key, b in base.items():
        c = cv.get(key)
        if c is None:
            continue
        truth = [t["p"] for t in b["truth"]]
        steps_b, steps_c = b["steps"], c["steps"]
        n = min(len(truth), len(steps_b), len(steps_c))
        if n < 2:
            continue
        m0, _ = moments(steps_c[0])
        m1, _ = moments(steps_c[1])
        vx, vy = (m1[0] - m0[0]) / b["dt_s"], (m1[1] - m0[1]) / b["dt_s"]
        speed = math.hypot(vx, vy)
        cls = "standing" if speed < STANDING_MPS else "moving"
        ux, uy = (vx / speed, vy / speed) if speed > 1e-9 else (1.0, 0.0)
        for k in range(n):
            mb, cb = moments(steps_b[k])
            mc, _ = moments(steps_c[k])
            e = (truth[k][0] - mb[0], truth[k][1] - mb[1])
            ec = (truth[k][0] - mc[0], truth[k][1] - mc[1])
            sa = math.sqrt(ux * ux * cb[0] + 2 * ux * uy * cb[1] + uy * uy * cb[2])
            sc = math.sqrt(uy * uy * cb[0] - 2 * ux * uy * cb[1] + ux * ux * cb[2])
            za = (e[0] * ux + e[1] * uy) / sa
            zc = (-e[0] * uy + e[1] * ux) / sc
            recs.append((cls, k, math.hypot(*e), za, zc, maha2(e, cb), maha2(ec, cb)))
    return recs


def floor_rows(name, recs):
    out = []
    for cls in ("all", "moving", "standing"):
        rs = [r for r in recs if cls == "all" or r[0] == cls]
        if not rs:
            continue
        n = len(rs)
        bound = [sum(1 for r in rs if r[2] < FLOOR_M * math.sqrt(-2 * math.log(1 - a))) / n
                 for a in LEVELS]
        b1 = sum(1 for r in rs if r[2] < FLOOR_M * math.sqrt(-2 * math.log(1 - HDR1))) / n
        dev = max(b - a for b, a in zip(bound, LEVELS))
        at = LEVELS[max(range(len(LEVELS)), key=lambda i: bound[i] - LEVELS[i])]
        within1 = sum(1 for r in rs if r[2] < 0.01) / n
        # Per step: the HDR1 floor bound; the best mean HDR1 over the 12 steps a predictor can
        # reach when every step is otherwise exactly calibrated: mean_k max(39.35 %, bound_k).
        per_step = []
        for k in range(12):
            sk = [r for r in rs if r[1] == k]
            if sk:
                per_step.append(sum(1 for r in sk if r[2] < FLOOR_M) / len(sk))
        best = sum(max(HDR1, b) for b in per_step) / max(1, len(per_step))
        steps_txt = " ".join(f"{100 * b:.0f}" for b in per_step)
        out.append(f"| {name} | {cls} | {n} | {100 * within1:.1f} | {100 * bound[0]:.1f} | "
                   f"{100 * b1:.1f} | {steps_txt} | {100 * best:.1f} | "
                   f"{100 * max(0.0, dev):.1f} (at {100 * at:.0f} %) |")
    return out


def shape_rows(name, recs):
    out = []
    rs = [r for r in recs if r[0] == "moving"]
    for k in (0, 2, 5, 11):
        s = [r for r in rs if r[1] == k]
        if not s:
            continue
        za = [r[3] for r in s]
        zc = [r[4] for r in s]
        out.append(
            f"| {name} | {0.4 * (k + 1):.1f} | {len(s)} | {sum(za) / len(za):+.2f} | "
            f"{median([abs(z) for z in za]):.2f} | {median([abs(z) for z in zc]):.2f} | "
            f"{median([r[5] for r in s]):.2f} | {median([r[6] for r in s]):.2f} |")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dump")
    ap.add_argument("--base", default="covnet")
    ap.add_argument("--cv", default="cv")
    ap.add_argument("--splits", default="eth,hotel,univ,zara1,zara2")
    a = ap.parse_args()
    per = {}
    for s in a.splits.split(","):
        pb = os.path.join(a.dump, f"{a.base}_{s}.jsonl")
        pc = os.path.join(a.dump, f"{a.cv}_{s}.jsonl")
        if os.path.exists(pb) and os.path.exists(pc):
            per[s] = analyse(load(pb), load(pc))
    pooled = [r for v in per.values() for r in v]
    print(f"Sigma floor ({a.base} mean; every truth step): % of truths within 1 cm of the mean; "
          "the coverage no sigma >= 5 cm Gaussian or proportional scale mixture about the mean can "
          "go below at level 5 % and at HDR_1 (39.35 %), pooled and per step 1..12 (0.4 .. 4.8 s); "
          "the best mean HDR_1 over the steps with every step otherwise calibrated "
          "(mean of max(39.35, bound)); the least deviation of the coverage curve 5..99 % above "
          "the diagonal that the bound implies.\n")
    print("| split | agents | truth steps | within 1 cm % | floor bound at 5 % | floor bound at HDR1 "
          "| HDR1 bound per step % | best mean HDR1 % | implied curve deviation, points |")
    print("|---|---|---:|---:|---:|---:|---|---:|---|")
    for s, recs in per.items():
        print("\n".join(floor_rows(s, recs)))
    print("\n".join(floor_rows("pooled", pooled)))
    print(f"\nShape (moving agents, {a.base} covariance, cv direction): mean z along track, median "
          "|z| along and across (0.674 each for a correct Gaussian), median squared Mahalanobis "
          f"distance of the truth from the {a.base} mean and from the cv mean (1.39 for a correct "
          "Gaussian).\n")
    print("| split | lead s | truths | mean z along | median abs z along | median abs z across | "
          f"median d2 from {a.base} mean | median d2 from cv mean |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for s, recs in per.items():
        print("\n".join(shape_rows(s, recs)))
    print("\n".join(shape_rows("pooled", pooled)))


if __name__ == "__main__":
    main()

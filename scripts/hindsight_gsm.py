#!/usr/bin/env python3
"""What the scale-mixture family could reach on a test scene, and why it does not (issue 28).

Reads `covnav evaluate --predictor P --split S --dump DIR` files (DIR/<P>_<S>.jsonl) and prints,
per file, one of three diagnoses. None of them chooses anything: they explain a miss measured
by `covnav evaluate`, and read the future of the scene they are run on.

- default (a base with one Gaussian per step, e.g. covnet): the per-step scale mixture (the gsm's
  scales 1/16 .. 64, no floor, no motion classes) fitted by maximum likelihood **on the scored
  scene itself**, i.e. in hindsight: its HDR_3 and its sharpness against the base's (sqrt(det)
  of the moment covariance, as `covnav evaluate` reports it: sum_j w_j s_j times the base's);
  and the one scale per step that puts 98.89 % of the truths inside the 3-sigma ellipse, with its
  sharpness. If even the hindsight fit is wider than the base, no member of the family can be
  both calibrated and as sharp.
- --thirds: HDR_1 and HDR_3 over each third of the windows in time (t0), for any predictor
  (mixtures: each truth's HDR level estimated from 300 draws of the mixture, seed 1). Shows
  whether a miss is spread over the scene or a burst.
- --online-sim GSM_MODEL.json: a simulation of the online scale mixture on the moving class
  (no floor; the model's moving weights as the prior, uniform share 1 %, EM to convergence at
  each prediction over the last 300 revealed truths of the step) for prior strengths 3 and 30 and
  forgettings 0.98 and 0.995, revealing a window's outcomes when its 12-step horizon has passed
  (the no-leak rule of evaluate and the loop) or each step as soon as its own time has passed:
  HDR_3 of the base under each.

Usage: scripts/hindsight_gsm.py [--thirds | --online-sim GSM.json] DUMP.jsonl [...]
(standard library only)
"""
import argparse
import json
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scale_conditioning import mahalanobis_sq  # noqa: E402

SCALES = [1 / 16, 1 / 4, 1, 4, 16, 64]
HDR3 = 0.9889
HDR1 = 0.3935


def d2_of(step, truth):
    """The truth's squared Mahalanobis distance under the step's first Gaussian, and sqrt(det)."""
    c = step["covariances"][0]
    det = c[0][0] * c[1][1] - c[0][1] * c[1][0]
    return mahalanobis_sq(step["means"][0], c, truth), math.sqrt(det)


def windows(path):
    """A dump's windows in time order; exits naming the file when it is unreadable or empty."""
    out = []
    try:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                if line.strip():
                    r = json.loads(line)
                    out.append((r["t0_s"], r["steps"], [t["p"] for t in r["truth"]]))
    except OSError as e:
        sys.exit(f"hindsight_gsm: {path}: {e.strerror}")
    except (ValueError, KeyError, TypeError) as e:
        sys.exit(f"hindsight_gsm: {path}:{n}: not a `covnav evaluate --dump` line ({e})")
    if not out:
        sys.exit(f"hindsight_gsm: {path}: no windows")
    out.sort(key=lambda w: w[0])
    return out


def fit(d2s, iterations=300, prior=None, weights=None):
    """EM for the weights of the fixed scales: maximum likelihood, or with prior (Dirichlet
    pseudo-counts) the posterior mode, starting from the prior's weights; weights: one per d2
    (forgetting), 1 each by default."""
    j_count = len(SCALES)
    a = prior or [0.0] * j_count
    lam = sum(a)
    w = [x / lam for x in a] if lam > 0 else [1 / j_count] * j_count
    lik = [[math.exp(-d / (2 * s)) / s for s in SCALES] for d in d2s]
    v = weights or [1.0] * len(d2s)
    for _ in range(iterations):
        r = list(a)
        for l, vi in zip(lik, v):
            z = sum(wj * lj for wj, lj in zip(w, l)) or 1e-300
            for j in range(j_count):
                r[j] += vi * w[j] * l[j] / z
        t = sum(r) or 1.0
        w = [x / t for x in r]
    return w


def survival(w, d):
    return sum(wj * math.exp(-d / (2 * s)) for wj, s in zip(w, SCALES))


def hindsight(path):
    per_step = {}
    for _, steps, truths in windows(path):
        for k, (s, y) in enumerate(zip(steps, truths)):
            per_step.setdefault(k, []).append(d2_of(s, y))
    n = hits = 0
    sharp = sharp_base = sharp_uniform = 0.0
    for k, v in per_step.items():
        d2s = sorted(d for d, _ in v)
        w = fit([d for d, _ in v])
        mean_scale = sum(wj * s for wj, s in zip(w, SCALES))
        uniform = max(d2s[min(int(HDR3 * len(d2s)), len(d2s) - 1)] / 9.0, 1e-9)
        for d, sd in v:
            n += 1
            hits += survival(w, d) >= 1 - HDR3
            sharp += mean_scale * sd
            sharp_base += sd
            sharp_uniform += uniform * sd
    print(f"{path}: {n} samples; the scale mixture fitted on this scene itself: HDR_3 "
          f"{100 * hits / n:.1f} %, sharpness {sharp / sharp_base:.2f} x the base; one scale per "
          f"step covering 98.89 %: {sharp_uniform / sharp_base:.2f} x")


def mixture_level(step, y, rng, draws=300):
    """The HDR level of y under the step's mixture: the mass with a higher density."""
    comps = list(zip(step["weights"], step["means"], step["covariances"]))

    def dens(p):
        out = 0.0
        for w, m, c in comps:
            a, b, d = c[0][0], c[0][1], c[1][1]
            det = a * d - b * b
            dx, dy = p[0] - m[0], p[1] - m[1]
            out += w * math.exp(-(d * dx * dx - 2 * b * dx * dy + a * dy * dy) / (2 * det)) / (
                2 * math.pi * math.sqrt(det))
        return out

    def draw():
        u, acc = rng.random(), 0.0
        for w, m, c in comps:
            acc += w
            if u <= acc:
                break
        l11 = math.sqrt(c[0][0])
        l21 = c[0][1] / l11
        l22 = math.sqrt(max(c[1][1] - l21 * l21, 1e-18))
        z1, z2 = rng.gauss(0, 1), rng.gauss(0, 1)
        return (m[0] + l11 * z1, m[1] + l21 * z1 + l22 * z2)

    level = dens(y)
    return sum(dens(draw()) > level for _ in range(draws)) / draws


def thirds(path):
    rng = random.Random(1)
    rows = []
    for t0, steps, truths in windows(path):
        for s, y in zip(steps, truths):
            rows.append((t0, mixture_level(s, y, rng)))
    h = len(rows) // 3
    for i in range(3):
        part = rows[i * h:(i + 1) * h] if i < 2 else rows[2 * h:]
        print(f"{path}: third {i + 1} (t0 {part[0][0]:.0f} to {part[-1][0]:.0f} s, {len(part)} "
              f"samples): HDR_1 {100 * sum(l <= HDR1 for _, l in part) / len(part):.1f} %, HDR_3 "
              f"{100 * sum(l <= HDR3 for _, l in part) / len(part):.1f} %")


def online_sim(path, model):
    prior_w = json.load(open(model))["weights"]["moving"]
    wins = [(t0, [d2_of(s, y)[0] for s, y in zip(steps, truths)])
            for t0, steps, truths in windows(path)]
    horizon = 12

    def run(lam, rho, per_step):
        n = hits = 0
        for i, (t0, d2) in enumerate(wins):
            for k in range(horizon):
                a = [lam * (0.99 * prior_w[k][j] + 0.01 / len(SCALES)) for j in range(len(SCALES))]
                ready = [e[k] for t1, e in wins[:i]
                         if (t1 + 0.4 * (k + 1) if per_step else t1 + 0.4 * horizon) <= t0]
                ready = ready[-300:]
                # forgetting: the i-th newest truth weighs rho^i
                wts = [rho ** (len(ready) - 1 - q) for q in range(len(ready))]
                w = fit(ready, 15, prior=a, weights=wts)
                n += 1
                hits += survival(w, d2[k]) >= 1 - HDR3
        return 100 * hits / n

    for lam in (3, 30):
        for rho in (0.98, 0.995):
            print(f"{path}: prior strength {lam}, forgetting {rho}: HDR_3 {run(lam, rho, False):.1f} % "
                  f"revealing at the horizon, {run(lam, rho, True):.1f} % revealing each step at "
                  f"its time", flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--thirds", action="store_true")
    ap.add_argument("--online-sim", metavar="GSM_MODEL")
    ap.add_argument("dumps", nargs="+")
    a = ap.parse_args()
    for path in a.dumps:
        if a.thirds:
            thirds(path)
        elif a.online_sim:
            online_sim(path, a.online_sim)
        else:
            hindsight(path)


if __name__ == "__main__":
    main()

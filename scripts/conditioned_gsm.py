#!/usr/bin/env python3
"""Does a scale mixture conditioned on what a robot observes transfer across scenes? (issue 28)

Reads `covnav evaluate --predictor BASE --split S --part selection --dump DIR` files (one
Gaussian per step, e.g. covnet) and the ETH/UCY files they were cut from. For every file (a
split's predictions on the selection halves of its val scenes) and every benchmark scene X of
it (crowds_zara03 and uni_examples are never held out), it fits per-step scale-mixture weights
(the gsm's scales 1/16 .. 64, maximum likelihood by EM on the squared Mahalanobis distance d2 of
the truth, no floor) on the other scenes and scores X, for three ways of choosing the weights:
- none: one weight set per step and motion class (moving / standing: the gsm's classes);
- cverr: moving agents further cut by the tertile of their constant-velocity one-step error
  over the last three observed positions (|p_t - 2 p_(t-1) + p_(t-2)|, m; from the history);
- recent: moving agents cut by the tertile of the base's own step-1 error one step earlier
  (the d2 of the window t0 - dt's first step at the position observed at t0; no future).
Tertile cuts are taken on the training scenes; a class with fewer than 200 points at a step
uses the step's pooled weights. Per fold it prints the held-out NLL of d2's radial law (the
same constant left out for every row, so differences are comparable) and HDR_3 (share with
survival >= 1.11 %); then the means over all folds and the mean |HDR_3 - 98.89|.

Usage: scripts/conditioned_gsm.py --data ../shared/data/eth_ucy DUMP.jsonl [DUMP.jsonl ...]
(standard library only; about 1 to 2 minutes per split file)
"""
import argparse
import bisect
import json
import math
import os
import statistics
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scale_conditioning as sc  # noqa: E402
from hindsight_gsm import SCALES, fit as fit_weights, survival  # noqa: E402

HDR3_TAIL = 1 - 0.9889
MIN_CLASS_POINTS = 200


def samples_of(path, data, tracks):
    try:
        with open(path) as f:
            rows = [json.loads(line) for line in f if line.strip()]
    except OSError as e:
        sys.exit(f"conditioned_gsm: {path}: {e.strerror}")
    except ValueError as e:
        sys.exit(f"conditioned_gsm: {path}: not JSON Lines ({e})")
    if not rows:
        sys.exit(f"conditioned_gsm: {path}: no windows")
    by_key = {(r["scene"], r["agent_id"], round(r["t0_s"], 3)): r for r in rows}
    out = []
    for r in rows:
        stem = r["scene"]
        if stem not in tracks:
            tracks[stem] = sc.load_tracks(sc.find_file(data, stem))
        frames = tracks[stem]
        fs = sorted(frames)
        step = min(b - a for a, b in zip(fs, fs[1:]) if b > a)
        t0f = r["window_first_frame"] + 7 * step
        me = frames.get(t0f, {}).get(r["agent_id"])
        p1 = frames.get(t0f - step, {}).get(r["agent_id"])
        p2 = frames.get(t0f - 2 * step, {}).get(r["agent_id"])
        if me is None or p1 is None or p2 is None:
            continue
        first = frames.get(r["window_first_frame"], {}).get(r["agent_id"])
        net = math.hypot(me[0] - first[0], me[1] - first[1]) if first else 0.0
        standing = net / (7 * r["dt_s"]) < 0.05  # the gsm's class: net speed over the history
        cverr = math.hypot(me[0] - 2 * p1[0] + p2[0], me[1] - 2 * p1[1] + p2[1])
        earlier = by_key.get((stem, r["agent_id"], round(r["t0_s"] - r["dt_s"], 3)))
        recent = None
        if earlier is not None:
            s0 = earlier["steps"][0]
            recent = sc.mahalanobis_sq(s0["means"][0], s0["covariances"][0], me)
        d2 = [sc.mahalanobis_sq(s["means"][0], s["covariances"][0], t["p"])
              for s, t in zip(r["steps"], r["truth"])]
        out.append({"scene": sc.benchmark_scene(stem), "standing": standing, "cverr": cverr,
                    "recent": recent, "d2": d2})
    return out


def fit(d2s):
    return fit_weights(d2s, 80)


def nll(w, d):
    return -math.log(max(sum(wj * math.exp(-d / (2 * s)) / s for wj, s in zip(w, SCALES)),
                         1e-300))


def class_of(s, feature, cuts):
    if s["standing"]:
        return "standing"
    if feature is None:
        return "moving"
    v = s[feature]
    return "moving, no feature" if v is None else "moving %d" % bisect.bisect_right(cuts, v)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("dumps", nargs="+")
    a = ap.parse_args()
    tracks = {}
    features = (None, "cverr", "recent")
    folds = defaultdict(list)  # feature -> [(split, scene, n, nll, hdr3)]
    print("| split | held out | samples | " +
          " | ".join(f"{f or 'none'}: NLL, HDR_3 %" for f in features) + " |")
    print("|---|---|---:|" + "---|" * len(features))
    for path in a.dumps:
        name = os.path.basename(path)
        if "_" not in name:
            sys.exit(f"conditioned_gsm: {path}: expected a dump named <predictor>_<split>.jsonl")
        split = name.rsplit("_", 1)[1].split(".")[0]
        smp = samples_of(path, a.data, tracks)
        scenes = sorted(set(s["scene"] for s in smp) - {"zara3", "uni_examples"})
        for x in scenes:
            train = [s for s in smp if s["scene"] != x]
            test = [s for s in smp if s["scene"] == x]
            cells = []
            for feature in features:
                cuts = None
                if feature:
                    v = sorted(s[feature] for s in train
                               if s[feature] is not None and not s["standing"])
                    cuts = [v[len(v) // 3], v[2 * len(v) // 3]]
                groups = defaultdict(list)
                for s in train:
                    c = class_of(s, feature, cuts)
                    for k, d in enumerate(s["d2"]):
                        groups[(c, k)].append(d)
                pooled = {}
                weights = {}
                total = hits = n = 0
                for s in test:
                    c = class_of(s, feature, cuts)
                    for k, d in enumerate(s["d2"]):
                        if (c, k) not in weights:
                            if len(groups[(c, k)]) >= MIN_CLASS_POINTS:
                                weights[(c, k)] = fit(groups[(c, k)])
                            else:
                                if k not in pooled:
                                    pooled[k] = fit([t["d2"][k] for t in train])
                                weights[(c, k)] = pooled[k]
                        w = weights[(c, k)]
                        total += nll(w, d)
                        hits += survival(w, d) >= HDR3_TAIL
                        n += 1
                folds[feature].append((split, x, n, total / n, 100 * hits / n))
                cells.append(f"{total / n:.4f}, {100 * hits / n:.2f}")
            print(f"| {split} | {x} | {len(test) * 12} | " + " | ".join(cells) + " |", flush=True)
    print()
    for feature in features:
        f = folds[feature]
        print(f"{feature or 'none'}: {len(f)} folds, mean NLL {statistics.fmean(v[3] for v in f):.4f}, "
              f"mean HDR_3 {statistics.fmean(v[4] for v in f):.2f} %, mean |HDR_3 - 98.89| "
              f"{statistics.fmean(abs(v[4] - 98.89) for v in f):.2f}")


if __name__ == "__main__":
    main()

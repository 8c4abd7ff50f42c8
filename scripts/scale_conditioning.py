#!/usr/bin/env python3
"""Does the error scale depend on what a robot can observe? (issue 28, "conditioning").

Reads `covnav evaluate --predictor BASE --split S --part selection --dump DIR` files (one
Gaussian per step, e.g. covnet) and the ETH/UCY files they were cut from, and for every scored
agent and step k computes the squared Mahalanobis distance d2 of the truth. Each sample gets
three features a robot observes at t0 (no future):
- density: the other agents within 2 m of the agent at t0 (from the tracks file);
- speed: the agent's last displacement / dt (m/s);
- recent error: the standardized error of the same agent's prediction made one step earlier
  (window t0 - dt), at its step 1, which is the agent's position at t0 (observed, no leak).
Per feature the samples are cut into tertiles (pooled over files); per tertile and scene the
script prints the scale the data ask for: the mean d2 / 2 (1 for a calibrated Gaussian; the
covariance multiplier of a one-scale fit) and the share beyond the 98.89 % ellipse (d2 > 9;
1.11 % when calibrated), steps 1-3 and all steps.

The question it answers: does univ's heavier tail (the shift) follow from a feature, so that a
scale conditioned on it transfers across scenes? If so, within a tertile the scenes agree.

Usage: scripts/scale_conditioning.py --data ../shared/data/eth_ucy DUMP.jsonl [DUMP.jsonl ...]
(standard library only)
"""
import argparse
import bisect
import json
import math
import os
import statistics
import sys
from collections import defaultdict



def benchmark_scene(stem):
    for prefix, scene in (("biwi_eth", "eth"), ("biwi_hotel", "hotel"), ("students001", "univ"),
                          ("students003", "univ"), ("crowds_zara01", "zara1"),
                          ("crowds_zara02", "zara2"), ("crowds_zara03", "zara3"),
                          ("uni_examples", "uni_examples")):
        if stem.startswith(prefix):
            return scene
    return stem


def load_tracks(path):
    """frame -> {id: (x, y)}"""
    frames = defaultdict(dict)
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) < 4:
                continue
            frames[int(float(parts[0]))][int(float(parts[1]))] = (float(parts[2]), float(parts[3]))
    return frames


def find_file(data, stem):
    for split in sorted(os.listdir(data)):
        for part in ("val", "train", "test"):
            p = os.path.join(data, split, part, stem + ".txt")
            if os.path.exists(p):
                return p
    raise SystemExit(f"no file {stem}.txt under {data}")


def mahalanobis_sq(mean, cov, p):
    dx, dy = p[0] - mean[0], p[1] - mean[1]
    (a, b), (_, c) = cov
    det = a * c - b * b
    return (c * dx * dx - 2 * b * dx * dy + a * dy * dy) / det


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--radius", type=float, default=2.0)
    ap.add_argument("dumps", nargs="+")
    a = ap.parse_args()
    tracks = {}
    samples = []  # (scene, step, d2, density, speed, recent)
    for path in a.dumps:
        rows = [json.loads(line) for line in open(path) if line.strip()]
        # frame step between annotated frames per file (10 in ETH/UCY; 6 in some)
        by_key = {}
        for r in rows:
            by_key[(r["scene"], r["agent_id"], round(r["t0_s"], 3))] = r
        for r in rows:
            stem = r["scene"]
            if stem not in tracks:
                tracks[stem] = load_tracks(find_file(a.data, stem))
            frames = tracks[stem]
            fs = sorted(frames)
            step = min(b - a_ for a_, b in zip(fs, fs[1:]) if b > a_)
            t0_frame = r["window_first_frame"] + 7 * step
            now = frames.get(t0_frame, {})
            me = now.get(r["agent_id"])
            prev = frames.get(t0_frame - step, {}).get(r["agent_id"])
            if me is None or prev is None:
                continue
            density = sum(1 for i, q in now.items() if i != r["agent_id"] and
                          math.hypot(q[0] - me[0], q[1] - me[1]) <= a.radius)
            speed = math.hypot(me[0] - prev[0], me[1] - prev[1]) / r["dt_s"]
            earlier = by_key.get((stem, r["agent_id"], round(r["t0_s"] - r["dt_s"], 3)))
            recent = None
            if earlier is not None:
                s0 = earlier["steps"][0]
                recent = mahalanobis_sq(s0["means"][0], s0["covariances"][0], me)
            for k, (s, t) in enumerate(zip(r["steps"], r["truth"])):
                d2 = mahalanobis_sq(s["means"][0], s["covariances"][0], t["p"])
                samples.append((benchmark_scene(stem), k, d2, density, speed, recent))
    print(f"{len(samples)} samples (agent x step), {len(set(s[0] for s in samples))} scenes")
    scenes = sorted(set(s[0] for s in samples))
    for fi, fname in ((3, "density (others within %.1f m)" % a.radius), (4, "speed (m/s)"),
                      (5, "recent error d2 (step 1 of the prediction one step earlier)")):
        vals = sorted(s[fi] for s in samples if s[fi] is not None)
        cuts = [vals[len(vals) // 3], vals[2 * len(vals) // 3]]
        print(f"\n### {fname}: tertile cuts {cuts[0]:.3g}, {cuts[1]:.3g}\n")
        for steps_name, keep in (("steps 1-3", lambda k: k < 3), ("all steps", lambda k: True)):
            print(f"{steps_name}: mean d2/2 and share beyond the 98.89 % ellipse (%), per "
                  "tertile and scene (samples)\n")
            print("| tertile | " + " | ".join(scenes) + " | pooled |")
            print("|---|" + "---|" * (len(scenes) + 1))
            for t in range(3):
                cells = []
                for sc in scenes + ["pooled"]:
                    d = [s[2] for s in samples if s[fi] is not None and keep(s[1]) and
                         (sc == "pooled" or s[0] == sc) and
                         bisect.bisect_right(cuts, s[fi]) == t]
                    if len(d) < 50:
                        cells.append("-")
                        continue
                    cells.append(f"{statistics.fmean(d) / 2:.2f}, "
                                 f"{100 * sum(x > 9 for x in d) / len(d):.1f} ({len(d)})")
                print(f"| {t + 1} | " + " | ".join(cells) + " |")
            print()


if __name__ == "__main__":
    main()

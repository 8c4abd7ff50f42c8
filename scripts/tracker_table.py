#!/usr/bin/env python3
"""The closed loop through a tracker (docs/results.md, "Through a tracker"): from the folders of
`GROUP=tracker scripts/closed_loop_runs.sh`, one table row per tracker point and predictor (pooled over the five
ETH/UCY crossing sets) and a plot of success, collisions and the promise against what happened.
Each point is compared with the perfect tracker on the same episodes (those of the point's
folder). The figures are `covnav report`'s
(its results.json), so they mean what docs/closed_loop.md says.
Usage: scripts/tracker_table.py [COVNAV] > table.md   (writes docs/figures/closed_loop_tracker.svg)
Standard library only."""
import glob
import gzip
import json
import os
import subprocess
import sys
import tempfile

ROOT = "results/closed_loop/tracker"
ORDER = ["perfect", "noise0.05", "noise0.1", "noise0.2", "noise0.1_inflate0.1",
         "noise0.2_inflate0.2", "dropout0.1", "dropout0.3", "latency100", "latency300", "range6",
         "range10", "ghosts1"]


def lines(folder):
    """The folder's episode lines: each shard's plain file (a run's) or else its .gz (committed)."""
    plain = sorted(glob.glob(folder + "/episodes_*.jsonl"))
    packed = [f for f in sorted(glob.glob(folder + "/episodes_*.jsonl.gz")) if f[:-3] not in plain]
    for f in plain + packed:
        op = gzip.open if f.endswith(".gz") else open
        with op(f, "rt") as h:
            for line in h:
                if line.strip():
                    yield line


def pooled_row(covnav, episode_lines):
    """covnav report over these episode lines: the pooled row (all five scenes)."""
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(d + "/in")
        with open(d + "/in/episodes_0of1.jsonl", "w") as f:
            f.writelines(episode_lines)
        subprocess.run([covnav, "report", d + "/in", "--out", d + "/out"], check=True,
                       stdout=subprocess.DEVNULL)
        rows = json.load(open(d + "/out/results.json"))["results"]
    pooled = [r for r in rows if r["scenario"] == "eth_ucy_pooled"]
    assert len(pooled) == 1, [r["scenario"] for r in rows]
    return pooled[0]


def main():
    covnav = sys.argv[1] if len(sys.argv) > 1 else "build/bin/covnav"
    table = []
    for predictor in ["recommended", "cv"]:
        perfect = list(lines(f"{ROOT}/perfect_{predictor}"))
        for label in ORDER:
            folder = f"{ROOT}/{label}_{predictor}"
            if not os.path.isdir(folder):
                continue
            got = list(lines(folder))
            keys = {(json.loads(l)["scenario"], json.loads(l)["episode"]) for l in got}
            base = [l for l in perfect if (json.loads(l)["scenario"], json.loads(l)["episode"]) in keys]
            if len(base) != len(got) or not got:
                continue  # unfinished, or a point without its perfect twin
            r, b = pooled_row(covnav, got), pooled_row(covnav, base)
            table.append((predictor, label, r, b))
    print("| predictor | tracker | episodes | success % (perfect) | collisions (perfect) | "
          "avoidable / unseen | union bound % mean (perfect) | within delta: bound sum | "
          "seen-in-time collisions | per unit promised (95 % CI) | perfect: bound sum / "
          "collisions | collisions <= 2 s after an over-delta cycle (perfect) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for predictor, label, r, b in table:
        p, q = r["promise_within_delta"], b["promise_within_delta"]
        print(f"| {predictor} | {label} | {r['episodes']} | {100 * r['success_rate']:.0f} "
              f"({100 * b['success_rate']:.0f}) | {r['collisions']} ({b['collisions']}) | "
              f"{r['collisions_avoidable']} / {r['collisions_unobserved']} | "
              f"{100 * r['mean_promised_risk']:.1f} ({100 * b['mean_promised_risk']:.1f}) | "
              f"{p['bound_sum']:.3f} | {p['collisions']} | {p['ratio']:.2f} "
              f"({p['ratio_ci95'][0]:.2f}-{p['ratio_ci95'][1]:.2f}) | {q['bound_sum']:.3f} / "
              f"{q['collisions']} | {r['collisions_after_infeasible']} "
              f"({b['collisions_after_infeasible']}) |")
    plot(table, "docs/figures/closed_loop_tracker.svg")


def plot(table, out):
    """Three panels over the tracker points: success, collisions (bars: through the tracker; ticks:
    the perfect tracker on the same episodes) and the within-delta promise (seen-in-time
    collisions per unit promised, with its interval; the dashed line at 1)."""
    w, h, left, top, panel_h, gap = 900, 900, 150, 40, 180, 100
    colours = {"recommended": "#1f77b4", "cv": "#d62728"}
    labels = [l for l in ORDER if any(t[1] == l for t in table)]
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
             'font-family="sans-serif" font-size="11">', f'<rect width="{w}" height="{h}" fill="white"/>']
    col_w = (w - left - 20) / max(1, len(labels))

    def panel(y0, title, value, interval, ymax, fmt, ref=None):
        parts.append(f'<text x="{left}" y="{y0 - 8}" font-size="13">{title}</text>')
        if ref is not None:
            yr = y0 + panel_h - panel_h * ref / ymax
            parts.append(f'<line x1="{left}" y1="{yr:.1f}" x2="{w - 20}" y2="{yr:.1f}" '
                         'stroke="#888" stroke-dasharray="4 3"/>')
        parts.append(f'<line x1="{left}" y1="{y0 + panel_h}" x2="{w - 20}" y2="{y0 + panel_h}" stroke="black"/>')
        parts.append(f'<line x1="{left}" y1="{y0}" x2="{left}" y2="{y0 + panel_h}" stroke="black"/>')
        for t in range(5):
            y = y0 + panel_h - panel_h * t / 4
            parts.append(f'<text x="{left - 6}" y="{y + 4}" text-anchor="end">{fmt(ymax * t / 4)}</text>')
        for i, label in enumerate(labels):
            x = left + col_w * (i + 0.5)
            ly = y0 + panel_h + 14
            parts.append(f'<text x="{x}" y="{ly}" text-anchor="end" '
                         f'transform="rotate(-30 {x:.1f} {ly})">{label}</text>')
            for j, predictor in enumerate(["recommended", "cv"]):
                for t in table:
                    if t[0] != predictor or t[1] != label:
                        continue
                    v, vb = value(t[2]), value(t[3])
                    bx = x + (j - 1) * col_w * 0.35
                    bh = panel_h * min(v, ymax) / ymax
                    parts.append(f'<rect x="{bx:.1f}" y="{y0 + panel_h - bh:.1f}" width="{col_w * 0.3:.1f}" '
                                 f'height="{bh:.1f}" fill="{colours[predictor]}" fill-opacity="0.7"/>')
                    lo, hi = interval(t[2])
                    cx = bx + col_w * 0.15
                    ylo = y0 + panel_h - panel_h * min(lo, ymax) / ymax
                    yhi = y0 + panel_h - panel_h * min(hi, ymax) / ymax
                    parts.append(f'<line x1="{cx:.1f}" y1="{ylo:.1f}" x2="{cx:.1f}" y2="{yhi:.1f}" '
                                 'stroke="#444" stroke-width="1"/>')
                    yb = y0 + panel_h - panel_h * min(vb, ymax) / ymax
                    parts.append(f'<line x1="{bx:.1f}" y1="{yb:.1f}" x2="{bx + col_w * 0.3:.1f}" '
                                 f'y2="{yb:.1f}" stroke="black" stroke-width="2"/>')

    def per_unit(r):
        p = r["promise_within_delta"]
        return p["collisions"] / p["bound_sum"] if p["bound_sum"] > 0 else 0.0

    panel(top, "success % (bars: through the tracker, 95 % interval; black tick: perfect tracker, "
          "same episodes)", lambda r: 100 * r["success_rate"],
          lambda r: [100 * x for x in r["ci95"]["success_rate"]], 100, lambda v: f"{v:.0f}")
    panel(top + panel_h + gap, "collisions per 100 episodes (bars: through the tracker, 95 % interval; black tick: "
          "perfect tracker, same episodes)", lambda r: 100 * r["collision_rate"],
          lambda r: [100 * x for x in r["ci95"]["collision_rate"]], 40, lambda v: f"{v:.0f}")
    panel(top + 2 * (panel_h + gap), "seen-in-time collisions within delta per unit promised, 95 % "
          "interval (at most 1: the promise kept)", per_unit,
          lambda r: r["promise_within_delta"]["ratio_ci95"], 20, lambda v: f"{v:.0f}", ref=1.0)
    y = top + 3 * panel_h + 2 * gap + 95
    for j, predictor in enumerate(["recommended", "cv"]):
        parts.append(f'<rect x="{left + 200 * j}" y="{y - 10}" width="12" height="12" fill="{colours[predictor]}"/>')
        parts.append(f'<text x="{left + 200 * j + 18}" y="{y}">{predictor}</text>')
    parts.append("</svg>")
    with open(out, "w") as f:
        f.write("\n".join(parts) + "\n")


if __name__ == "__main__":
    main()

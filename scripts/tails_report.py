#!/usr/bin/env python3
"""Markdown tables of issue 11 (calibrated tails) from `covnav evaluate --json` files.

Usage: scripts/tails_report.py EVAL.json [--reference covnet] [--recommended NAME]
Prints: the HDR table against the targets, moving / standing agents, the coverage curve of the
five-split average, the pooled and per-split reliability of disc-hit probabilities, and the
target check of the recommended predictor. Reads only the JSON (no build needed).
"""
import argparse
import json
import math

IDEAL1, IDEAL3 = 39.346934028736658, 98.889100346175773
SPLITS = ["eth", "hotel", "univ", "zara1", "zara2", "average"]
RISK_LO, RISK_HI = 0.001, 0.1


def rows_of(j, agents="all"):
    return [r for r in j["rows"] if r.get("agents", "all") == agents]


def find(rows, pred, split):
    for r in rows:
        if r["predictor"] == pred and r["split"] == split:
            return r
    return None


def curve_dev(r, hi=99.0):
    c = r["coverage_curve"]
    return max(abs(o - n) for n, o in zip(c["nominal"], c["coverage"]) if n <= hi + 1e-9)


def fmt_ci(v, ci):
    return f"{v:.1f} [{ci[0]:.1f}, {ci[1]:.1f}]"


def hdr_table(j, preds, ref, agents="all"):
    rows = rows_of(j, agents)
    out = ["| predictor | split | K | samples (peds) | HDR1 % [95% CI] | HDR3 % [95% CI] | "
           "curve max dev 5..99 % | cov. err % | NLL | NLL - ref | sharpness m^2 | / ref | ADE / FDE m |",
           "|---|---|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---|"]
    for split in SPLITS:
        r0 = find(rows, ref, split)
        for p in preds:
            r = find(rows, p, split)
            if r is None:
                continue
            dn = r["nll"] - r0["nll"] if r0 else float("nan")
            sr = r["sharpness"] / r0["sharpness"] if r0 else float("nan")
            out.append(
                f"| {p} | {split} | {r.get('components', 1)} | {r['samples']} ({r['pedestrians']}) | "
                f"{fmt_ci(r['hdr1'], r['ci95']['hdr1'])} | {fmt_ci(r['hdr3'], r['ci95']['hdr3'])} | "
                f"{curve_dev(r):.1f} | {r['coverage_error']:.1f} | {r['nll']:.3f} | {dn:+.3f} | "
                f"{r['sharpness']:.4f} | {sr:.2f} | {r['ade']:.3f} / {r['fde']:.3f} |")
    return "\n".join(out)


def curve_table(j, preds, split="average"):
    rows = rows_of(j)
    r = find(rows, preds[0], split)
    if r is None:  # a single split: its own curve
        split = rows[0]["split"]
        r = find(rows, preds[0], split)
    levels = r["coverage_curve"]["nominal"]
    out = ["| predictor | " + " | ".join(f"{l:g}" for l in levels) + " |",
           "|---|" + "---:|" * len(levels)]
    for p in preds:
        r = find(rows, p, split)
        if r is None:
            continue
        out.append(f"| {p} | " + " | ".join(f"{c:.1f}" for c in r["coverage_curve"]["coverage"]) + " |")
    return "\n".join(out)


def risk_bins(r):
    return [b for b in r.get("risk_calibration", []) if b["probes"] and b["p_lo"] >= RISK_LO - 1e-12
            and b["p_hi"] <= RISK_HI + 1e-12]


def risk_table(j, preds):
    rows = rows_of(j)
    out = ["| predictor | P bin | probes (peds) | expected hits | hits | observed/predicted [95% CI] | in [0.8, 1.25] |",
           "|---|---|---:|---:|---:|---|---|"]
    for p in preds:
        r = find(rows, p, "average")
        if r is None or "risk_calibration" not in r:
            continue
        for b in risk_bins(r):
            ok = 0.8 <= b["ratio"] <= 1.25
            ci = b["ci95"]["ratio"]
            out.append(f"| {p} | [{b['p_lo']:g}, {b['p_hi']:g}) | {b['probes']} ({b['pedestrians']}) | "
                       f"{b['expected_hits']:.1f} | {b['hits']} | {b['ratio']:.3g} [{ci[0]:.3g}, {ci[1]:.3g}] | "
                       f"{'yes' if ok else 'no'} |")
    return "\n".join(out)


def split_risk_check(j, p):
    """Per split: bins with >= 30 expected hits whose interval covers 1."""
    rows = rows_of(j)
    res = []
    for split in SPLITS[:-1]:
        r = find(rows, p, split)
        if r is None or "risk_calibration" not in r:
            continue
        bins = [b for b in risk_bins(r) if b["expected_hits"] >= 30]
        cov = [b for b in bins if b["ci95"]["ratio"][0] <= 1.0 <= b["ci95"]["ratio"][1]]
        bad = [f"[{b['p_lo']:g},{b['p_hi']:g}) {b['ratio']:.2f}" for b in bins if b not in cov]
        res.append(f"{split}: {len(cov)}/{len(bins)}" + (f" (misses {', '.join(bad)})" if bad else ""))
    return "; ".join(res)


def target_check(j, p, ref):
    rows, mov = rows_of(j), rows_of(j, "moving")
    lines = []
    for split in SPLITS:
        r, m, r0 = find(rows, p, split), find(mov, p, split), find(rows, ref, split)
        if r is None:
            continue
        def ok1(x):
            lo, hi = x["ci95"]["hdr1"]
            return abs(x["hdr1"] - IDEAL1) <= 3 or lo <= IDEAL1 <= hi
        def ok3(x):
            lo, hi = x["ci95"]["hdr3"]
            return abs(x["hdr3"] - IDEAL3) <= 1 or lo <= IDEAL3 <= hi
        lines.append(f"| {split} | {'yes' if ok1(r) else 'no'} ({r['hdr1']:.1f}) | {'yes' if ok3(r) else 'no'} ({r['hdr3']:.1f}) | "
                     f"{'yes' if m and ok1(m) else 'no'} ({m['hdr1']:.1f}) | {'yes' if m and ok3(m) else 'no'} ({m['hdr3']:.1f}) | "
                     f"{'yes' if curve_dev(r) <= 3 else 'no'} ({curve_dev(r):.1f}) | "
                     f"{'yes' if r0 and r['nll'] < r0['nll'] else 'no'} ({r['nll']:.3f} vs {r0['nll']:.3f}) |")
    head = ["| split | HDR1 within 3 (or CI) | HDR3 within 1 (or CI) | moving HDR1 | moving HDR3 | curve within 3 pts, 5..99 % | NLL below " + ref + " |",
            "|---|---|---|---|---|---|---|"]
    return "\n".join(head + lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("json")
    ap.add_argument("--reference", default="covnet")
    ap.add_argument("--recommended", default="")
    a = ap.parse_args()
    j = json.load(open(a.json))
    preds = []
    for r in j["rows"]:
        if r["predictor"] not in preds:
            preds.append(r["predictor"])
    print(f"## HDR, NLL and sharpness (all agents; reference {a.reference})\n")
    print(hdr_table(j, preds, a.reference))
    for agents in ("moving", "standing"):
        print(f"\n## {agents} agents\n")
        print(hdr_table(j, preds, a.reference, agents))
    print("\n## HDR coverage curve, five-split average or the one split (observed % at each nominal level %)\n")
    print(curve_table(j, preds))
    if any("risk_calibration" in r for r in j["rows"]):
        print("\n## Disc-hit reliability, pooled over the five splits (P in [0.001, 0.1])\n")
        print(risk_table(j, preds))
        print("\nPer split, bins with >= 30 expected hits whose 95 % interval covers 1:\n")
        for p in preds:
            print(f"- {p}: {split_risk_check(j, p)}")
    if a.recommended:
        print(f"\n## Targets: {a.recommended}\n")
        print(target_check(j, a.recommended, a.reference))


if __name__ == "__main__":
    main()

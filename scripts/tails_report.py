#!/usr/bin/env python3
"""Markdown tables of issue 11 (calibrated tails) from `covnav evaluate --json` files.

Usage: scripts/tails_report.py EVAL.json [--reference covnet] [--recommended NAME]
Prints: the HDR table against the targets, moving / standing agents, the coverage curve of the
five-split average, the pooled and per-split reliability of disc-hit probabilities, and the
target check of the recommended predictor; where the JSON has them (issue 28), the HDR, NLL and
the reliability tables again per horizon group (steps 1-3, 4-6, 7-12). Reads only the JSON (no
build needed).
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


def risk_of(r, group=None):
    """The row's reliability bins: all steps, or one horizon group's (None when absent)."""
    if group is None:
        return r.get("risk_calibration")
    return r.get("by_horizon", {}).get(group, {}).get("risk_calibration")


def risk_bins(r, group=None):
    return [b for b in (risk_of(r, group) or []) if b["probes"] and b["p_lo"] >= RISK_LO - 1e-12
            and b["p_hi"] <= RISK_HI + 1e-12]


def pooled_split(j):
    """The pooled row's split: "average" with --split all, else the one split."""
    rows = rows_of(j)
    return "average" if any(r["split"] == "average" for r in rows) else rows[0]["split"]


def risk_table(j, preds, group=None):
    rows = rows_of(j)
    out = ["| predictor | P bin | probes (peds) | expected hits | hits | observed/predicted [95% CI] | in [0.8, 1.25] |",
           "|---|---|---:|---:|---:|---|---|"]
    for p in preds:
        r = find(rows, p, pooled_split(j))
        if r is None or risk_of(r, group) is None:
            continue
        for b in risk_bins(r, group):
            ok = 0.8 <= b["ratio"] <= 1.25
            ci = b["ci95"]["ratio"]
            out.append(f"| {p} | [{b['p_lo']:g}, {b['p_hi']:g}) | {b['probes']} ({b['pedestrians']}) | "
                       f"{b['expected_hits']:.1f} | {b['hits']} | {b['ratio']:.3g} [{ci[0]:.3g}, {ci[1]:.3g}] | "
                       f"{'yes' if ok else 'no'} |")
    return "\n".join(out)


def pooled_ok(j, p, group=None):
    """Pooled bins in [0.001, 0.1] whose ratio lies in [0.8, 1.25] and all such bins, as
    (k, n); None when the row or its reliability is absent."""
    r = find(rows_of(j), p, pooled_split(j))
    if r is None or risk_of(r, group) is None:
        return None
    bins = risk_bins(r, group)
    ok = [b for b in bins if b["ratio"] is not None and 0.8 <= b["ratio"] <= 1.25]
    return len(ok), len(bins)


def pooled_count(j, p, group=None):
    """pooled_ok as "k of n"."""
    k = pooled_ok(j, p, group)
    return "-" if k is None else f"{k[0]} of {k[1]}"


def split_cover(j, p, group=None):
    """Per split: bins with >= 30 expected hits whose interval covers 1. Returns (covered,
    total, one "split: k/n (misses ...)" text per split)."""
    rows = rows_of(j)
    res, covered, total = [], 0, 0
    for split in SPLITS[:-1]:
        r = find(rows, p, split)
        if r is None or risk_of(r, group) is None:
            continue
        bins = [b for b in risk_bins(r, group) if b["expected_hits"] >= 30]
        cov = [b for b in bins if b["ci95"]["ratio"][0] <= 1.0 <= b["ci95"]["ratio"][1]]
        bad = [f"[{b['p_lo']:g},{b['p_hi']:g}) {b['ratio']:.2f}" for b in bins if b not in cov]
        res.append(f"{split}: {len(cov)}/{len(bins)}" + (f" (misses {', '.join(bad)})" if bad else ""))
        covered, total = covered + len(cov), total + len(bins)
    return covered, total, res


def split_risk_check(j, p, group=None):
    """split_cover as "k of n (per split)"."""
    covered, total, res = split_cover(j, p, group)
    return f"{covered} of {total}" + (" (" + "; ".join(res) + ")" if res else "")


def groups_of(j):
    """The horizon groups the JSON reports, in order (empty before issue 28)."""
    for r in j["rows"]:
        if "by_horizon" in r:
            return list(r["by_horizon"].keys())
    return []


def horizon_table(j, preds, ref):
    """HDR_1, HDR_3 and NLL per horizon group (means of the groups' per-step figures)."""
    groups = groups_of(j)
    rows = rows_of(j)
    head = "| predictor | split | " + " | ".join(
        f"{g} HDR1 / HDR3 % | {g} NLL (- {ref})" for g in groups) + " |"
    out = [head, "|---|---|" + "---|---:|" * len(groups)]
    for split in SPLITS:
        r0 = find(rows, ref, split)
        for p in preds:
            r = find(rows, p, split)
            if r is None or "by_horizon" not in r:
                continue
            cells = []
            for g in groups:
                e = r["by_horizon"].get(g)
                e0 = r0["by_horizon"].get(g) if r0 and "by_horizon" in r0 else None
                if e is None:
                    cells += ["-", "-"]
                    continue
                dn = f" ({e['nll'] - e0['nll']:+.3f})" if e0 else ""
                cells += [f"{e['hdr1']:.1f} / {e['hdr3']:.1f}", f"{e['nll']:.3f}{dn}"]
            out.append(f"| {p} | {split} | " + " | ".join(cells) + " |")
    return "\n".join(out)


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
    groups = groups_of(j)
    if groups:
        print("\n## HDR and NLL by horizon group (all agents; means of the groups' steps)\n")
        print(horizon_table(j, preds, a.reference))
    if any("risk_calibration" in r for r in j["rows"]):
        for group in [None] + groups:
            steps = "all steps" if group is None else group.replace("_", " ", 1).replace("_", "-")
            print(f"\n## Disc-hit reliability, {steps}, pooled over the splits run (P in [0.001, 0.1])\n")
            print(risk_table(j, preds, group))
            print(f"\nPooled bins with ratio in [0.8, 1.25] and, per split, bins with >= 30 expected "
                  f"hits whose 95 % interval covers 1 ({steps}):\n")
            for p in preds:
                print(f"- {p}: pooled {pooled_count(j, p, group)}; per split {split_risk_check(j, p, group)}")
    if a.recommended:
        print(f"\n## Targets: {a.recommended}\n")
        print(target_check(j, a.recommended, a.reference))


if __name__ == "__main__":
    main()

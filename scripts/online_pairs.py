#!/usr/bin/env python3
"""The online scale mixture's prior strength and forgetting, pair by pair (issue 28, session 23).

Reads `covnav evaluate --predictor covnet_igsm ... --risk-calibration --json` files, one per
(prior strength lambda, forgetting rho) pair, named l<lambda>_r<rho>.json[.gz]:

- NESTED: `covnav evaluate --part nested --prior-strengths L --forgettings R` (the pair scored
  held out on the training scenes of each split; every fold uses it);
- --test DIR: `covnav evaluate` on the test scenes with models whose ogsm files hold that pair
  (a diagnosis: nothing may be chosen on it).

Prints, per split, every pair's HDR_3, NLL, pooled reliability bins in [0.8, 1.25] (all steps +
steps 1-3) and the bins (>= 30 expected hits) whose interval covers 1, and the pair the selection
rule of docs/calibration.md picks on the nested scores (eligible, then pooled bins, then the
covering share, then NLL). With --test, also each pair's test figures, and every pair used on all
five splits at once: the per-split counts the issue's targets read.

Usage: scripts/online_pairs.py NESTED_DIR [--test TEST_DIR] [--reference NESTED_DEFAULT.json]
(standard library only; NESTED_DEFAULT holds covnet's nested row, the rule's NLL bar)
"""
import argparse
import gzip
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tails_report as T  # noqa: E402

SPLITS = ["eth", "hotel", "univ", "zara1", "zara2"]
PAIRS = [(lam, rho) for lam in (3, 10, 30, 100, 300) for rho in (0.98, 0.995, 1.0)]
HDR3 = 98.89


def load(path):
    for p in (path, path + ".gz"):
        if os.path.exists(p):
            with (gzip.open(p, "rt") if p.endswith(".gz") else open(p)) as f:
                return json.load(f)
    return None


def figures(j, predictor, split):
    r = T.find(T.rows_of(j), predictor, split)
    if r is None:
        return None

    def pooled(group):
        bins = T.risk_bins(r, group)
        return sum(1 for b in bins if b["ratio"] is not None and 0.8 <= b["ratio"] <= 1.25)

    def covering(group):
        bins = [b for b in T.risk_bins(r, group) if b["expected_hits"] >= 30]
        return sum(1 for b in bins if b["ci95"]["ratio"][0] <= 1 <= b["ci95"]["ratio"][1]), len(bins)

    return {"hdr3": r["hdr3"], "nll": r["nll"], "pooled": pooled(None), "pooled13": pooled("steps_1_3"),
            "cover": covering(None), "cover13": covering("steps_1_3")}


def pair_file(folder, lam, rho):
    for name in (f"l{lam}_r{rho}.json", f"l{lam}_r{rho}/all.json"):
        j = load(os.path.join(folder, name))
        if j is not None:
            return j
    return None


def text(f):
    return (f"HDR3 {f['hdr3']:.2f} NLL {f['nll']:.4f} pooled {f['pooled']}+{f['pooled13']} "
            f"cover {f['cover'][0]}/{f['cover'][1]} steps 1-3 {f['cover13'][0]}/{f['cover13'][1]}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("nested")
    ap.add_argument("--test")
    ap.add_argument("--reference", help="nested JSON with covnet's rows (the NLL bar)")
    a = ap.parse_args()
    nested = {p: pair_file(a.nested, *p) for p in PAIRS}
    nested = {p: j for p, j in nested.items() if j is not None}
    test = {}
    if a.test:
        test = {p: pair_file(a.test, *p) for p in PAIRS}
        test = {p: j for p, j in test.items() if j is not None}
    ref = load(a.reference) if a.reference else None
    if not nested:
        sys.exit(f"online_pairs: no l<lambda>_r<rho>.json in {a.nested}")
    for s in SPLITS:
        bar = figures(ref, "covnet", s)["nll"] if ref else float("inf")
        print(f"## {s} (nested; covnet's NLL {bar:.3f})" if ref else f"## {s} (nested)")
        ranked = []
        for p, j in nested.items():
            f = figures(j, "covnet_igsm", s)
            if f is None:
                continue
            eligible = abs(f["hdr3"] - HDR3) <= 1.0 and f["nll"] < bar
            key = (eligible, f["pooled"] + f["pooled13"], f["cover"][0] / max(1, f["cover"][1]), -f["nll"])
            ranked.append((key, p))
            line = f"  {p[0]:>4} {p[1]:<5} {'eligible' if eligible else 'not eligible'} {text(f)}"
            if p in test:
                line += " || test " + text(figures(test[p], "covnet_igsm", s))
            print(line)
        if ranked:
            print(f"  the rule picks {max(ranked)[1]}")
    if test:
        print("## every pair on all five test splits: covering bins (all steps, steps 1-3), "
              "HDR_3 per split, mean NLL")
        for p, j in test.items():
            fs = [figures(j, "covnet_igsm", s) for s in SPLITS]
            c = [sum(f["cover"][i] for f in fs) for i in (0, 1)]
            c13 = [sum(f["cover13"][i] for f in fs) for i in (0, 1)]
            print(f"  {p[0]:>4} {p[1]:<5} {c[0]}/{c[1]} {c13[0]}/{c13[1]} " +
                  " ".join(f"{f['hdr3']:.1f}" for f in fs) + f" {sum(f['nll'] for f in fs) / 5:.4f}")


if __name__ == "__main__":
    main()

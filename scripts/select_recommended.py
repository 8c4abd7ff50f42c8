#!/usr/bin/env python3
"""The selection rule of docs/calibration.md ("The selection rule"), applied to nested scores.

Usage: scripts/select_recommended.py NESTED.json[.gz] [NESTED.json ...] [--cost NAME=MS ...]
Each file is one `covnav evaluate --part nested --split all --risk-calibration --json` run (one
base and its _gsm, _ogsm, _igsm). Candidates are every calibrated row (not the base itself).
Prints each candidate's figure at every level of the rule and the winner:
  1. eligible: HDR_3 (five-split mean) within 1 point of 98.89 %, NLL below its base's on
     every split;
  2. pooled bins (P in [0.001, 0.1]) with observed/predicted in [0.8, 1.25], all steps plus
     steps 1-3 (0 to 12);
  3. share of per-split bins (>= 30 expected hits, all steps) whose interval covers 1;
  4. five-split mean NLL (lower wins);
  5. cost per cycle (--cost, ms; lower wins).
A tie at one level goes to the next. Reads only the JSON (no build needed).
"""
import argparse
import gzip
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tails_report as tr  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("json", nargs="+")
    ap.add_argument("--cost", nargs="*", default=[], help="NAME=MS per cycle")
    a = ap.parse_args()
    cost = {}
    for c in a.cost:
        name, _, ms = c.partition("=")
        try:
            cost[name] = float(ms)
        except ValueError:
            ap.error(f"--cost: '{c}' is not NAME=MS")
        if not name or not cost[name] >= 0 or cost[name] == float("inf"):
            ap.error(f"--cost: '{c}' needs a name and a finite cost >= 0 ms")
    cands = []
    for path in a.json:
        try:
            j = json.load(gzip.open(path, "rt") if path.endswith(".gz") else open(path))
        except (OSError, ValueError) as e:
            ap.error(f"{path}: not a readable `covnav evaluate --json` file ({e})")
        if j.get("part") != "nested":
            ap.error(f"{path}: part '{j.get('part')}', not the nested scores (--part nested)")
        rows = tr.rows_of(j)
        names = []
        for r in rows:
            if r["predictor"] not in names:
                names.append(r["predictor"])
        base = min(names, key=len)  # the base: the others are base_<method>
        for p in names:
            if p == base:
                continue
            avg = tr.find(rows, p, "average")
            if avg is None:
                ap.error(f"{path}: no five-split average row of {p} (run with --split all)")
            nll_below = all(tr.find(rows, p, s)["nll"] < tr.find(rows, base, s)["nll"]
                            for s in tr.SPLITS[:-1] if tr.find(rows, p, s))
            eligible = abs(avg["hdr3"] - tr.IDEAL3) <= 1.0 and nll_below
            pooled_all = (tr.pooled_ok(j, p) or (0, 0))[0]
            pooled_13 = (tr.pooled_ok(j, p, "steps_1_3") or (0, 0))[0]
            pooled = pooled_all + pooled_13
            cov, tot, _ = tr.split_cover(j, p)
            cands.append({"name": p, "eligible": eligible, "hdr3": avg["hdr3"],
                          "nll_below": nll_below, "pooled": pooled,
                          "pooled_all": pooled_all, "pooled_13": pooled_13, "split": (cov, tot),
                          "share": cov / tot if tot else 0.0, "nll": avg["nll"],
                          "cost": cost.get(p)})
    print("| candidate | HDR3 % | NLL below base on every split | eligible | pooled bins in "
          "[0.8, 1.25]: all + steps 1-3 | per-split intervals covering 1 | NLL | cost ms |")
    print("|---|---:|---|---|---|---|---:|---:|")
    for c in cands:
        print(f"| {c['name']} | {c['hdr3']:.2f} | {'yes' if c['nll_below'] else 'no'} | "
              f"{'yes' if c['eligible'] else 'no'} | {c['pooled_all']} + {c['pooled_13']} = "
              f"{c['pooled']} | {c['split'][0]} of {c['split'][1]} ({100 * c['share']:.0f} %) | "
              f"{c['nll']:.3f} | {c['cost'] if c['cost'] is not None else '-'} |")
    left = [c for c in cands if c["eligible"]]
    if not left:
        print("\nno eligible candidate")
        return
    levels = [("pooled bins", lambda c: -c["pooled"]), ("per-split share", lambda c: -c["share"]),
              ("NLL", lambda c: round(c["nll"], 3))]
    if all(c["cost"] is not None for c in left):
        levels.append(("cost", lambda c: c["cost"]))
    for name, key in levels:
        best = min(key(c) for c in left)
        left = [c for c in left if key(c) == best]
        print(f"\nafter {name}: {', '.join(c['name'] for c in left)}", end="")
        if len(left) == 1:
            break
    print(f"\n\nselected: {', '.join(c['name'] for c in left)}"
          + (" (a tie the rule leaves open)" if len(left) > 1 else ""))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Issue 32's table: each closed-loop row against the arrival targets, from the episode files alone.

Usage: scripts/arrival_table.py FOLDER... [--markdown OUT.md]

Reads the episodes as scripts/recount_closed_loop.py does (each episode once) and prints, per
protocol (crossing; replace-a-pedestrian), pedestrian motion and row (predictor, risk model, delta
or budget), one markdown line: episodes, success % with its Wilson 95 % interval, timeouts %,
collisions % with the unseen / walk-in / avoidable classes as % of the episodes, infeasible cycles
%, the time to goal of the successes over the straight line at the robot's top speed (median),
and paired with the oracle row of the same protocol, motion and delta on the episodes both
completed (median ratio of the times), and the promise: for a per-drive row the share of drives
over budget and, of the drives within budget, the promised sum against their collisions with
pedestrians seen in time (the exact Poisson 95 % interval of the ratio); for a per-plan row the
same over the cycles within delta; and for a per-drive row, after how many of its episodes (in
the order of the sets) the promise is broken with 95 % confidence for good. Only the standard
library is used.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from recount_closed_loop import median, model, poisson95, read, row  # noqa: E402

V_MAX = 1.2  # the robot's top speed in the shipped episode sets (m/s)


def wilson(k, n):
    if n == 0:
        return float("nan"), float("nan")
    z = 1.959963984540054
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return 100 * (c - h), 100 * (c + h)


def resolved_at(eps):
    """Per-drive rows: the fewest episodes, taken in the order of the sets (episode index, then
    scene), after which the within-budget ratio's 95 % interval lies above 1 (the promise is
    broken with 95 % confidence) and stays so; None if it never does."""
    if not eps or eps[0].get("risk_budget") is None:
        return None
    promised, k, first = 0.0, 0, None
    for n, e in enumerate(sorted(eps, key=lambda e: (e["episode"], e["scenario"])), 1):
        if e["promised_risk"] <= e["risk_budget"] * (1 + 1e-9):
            promised += e["promised_risk"]
            k += bool(e["collision"] and not e["collision_unobserved"])
        above = k > 0 and promised > 0 and poisson95(k)[0] / promised > 1.0
        first = (first or n) if above else None
    return first


def key_of(e):
    return (e["scenario"], e["episode"])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+")
    ap.add_argument("--markdown", default="")
    a = ap.parse_args()
    eps = [e for e in read(a.folders) if e["recorded"]]
    if not eps:
        sys.exit("arrival_table: no episodes of recorded scenes in " + ", ".join(a.folders))
    groups = {}
    for e in eps:
        protocol = "replace" if e.get("replaces_agent", -1) >= 0 else "crossing"
        groups.setdefault((protocol, e["motion"], e["predictor"], model(e), e["delta"]), []).append(e)
    lines = ["| protocol | motion | predictor | risk model | delta or D | episodes | success % (95 % CI) "
             "| timeouts % | collisions % (unseen / walk-in / avoidable) | infeasible % of cycles "
             "| time to goal / straight line at v_max | / the oracle's (pairs) | over budget % of drives "
             "| within: promised sum, seen-in-time collisions, ratio (95 % CI) | broken (95 %) from episode |",
             "|" + "---|" * 15]
    for k in sorted(groups, key=lambda k: tuple(str(x) for x in k)):
        g = groups[k]
        r = row(g)
        n = r["episodes"]
        lo, hi = wilson(r["success"], n)
        succ = [e for e in g if e["success"]]
        t_line = median([e["time_to_goal_s"] / (e["straight_line_m"] / V_MAX) for e in succ
                         if e.get("time_to_goal_s") is not None and e["straight_line_m"] > 0])
        oracle = groups.get((k[0], k[1], "oracle", k[3], k[4]))
        vs = "-"
        if oracle is not None and k[2] != "oracle":
            done = {key_of(e): e["time_to_goal_s"] for e in oracle if e["success"]}
            ratios = [e["time_to_goal_s"] / done[key_of(e)] for e in succ if key_of(e) in done]
            vs = "%.2f (%d)" % (median(ratios), len(ratios)) if ratios else "-"
        pct = lambda x: 100.0 * x / n  # noqa: E731
        delta = "-" if k[4] is None else "%g" % k[4]
        over = "%.1f" % r["over_budget_pct"] if "over_budget_pct" in r else "-"
        lines.append(
            "| %s | %s | %s | %s | %s | %d | %.1f (%.1f-%.1f) | %.1f | %.1f (%.1f / %.1f / %.1f) | %.2f | %.2f | %s | %s "
            "| %.3f, %d, %.2f (%.2f-%.2f) | %s |" % (
                k[0], k[1], k[2], k[3], delta, n, pct(r["success"]), lo, hi, pct(r["timeouts"]),
                pct(r["collisions"]), pct(r["unseen"]), pct(r["walk_in"]), pct(r["avoidable"]),
                r["infeasible_cycles_pct"], t_line, vs, over, r["within_bound_sum"], r["within_collisions"],
                r["within_ratio"], r["within_ratio_ci95"][0], r["within_ratio_ci95"][1],
                "-" if resolved_at(g) is None else str(resolved_at(g))))
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if a.markdown:
        tmp = a.markdown + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, a.markdown)


if __name__ == "__main__":
    main()

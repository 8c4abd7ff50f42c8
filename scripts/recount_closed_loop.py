#!/usr/bin/env python3
"""Recounts closed-loop report figures from the episode files alone (docs/closed_loop.md).

Usage: scripts/recount_closed_loop.py FOLDER... [--scenes eth,hotel,...] [--json OUT]

Reads every episodes*.jsonl and episodes*.jsonl.gz of the folders (each episode counted once, by
scenario, episode, predictor, risk model, delta and motion, as `covnav report` does) and prints,
per method (predictor, risk model, delta, motion) and protocol (crossing, or replace-a-pedestrian:
episodes with replaces_agent) pooled over the recorded scenes, the figures of
report.md that an independent reader should be able to reproduce:

  success, collisions and their disjoint classes (unseen: seen too late to stop for; walk-in:
  a pedestrian seen in time walked into the standing robot; avoidable: the rest), timeouts;
  cycle statuses (fallback = braking within delta, infeasible = the least-risk escape over
  delta); the promise on what it covers: the summed executed bounds of cycles within delta
  (solved, approximate, fallback) against the collisions with pedestrians seen in time that
  began in such a cycle (the last cycle of a collision episode), with an exact Poisson 95 %
  interval of their ratio; the over-delta cycles (share of cycles, share of episodes with one,
  collisions at most 2 s after one began); and, where episodes carry robot states, where the
  timeouts ended. With a risk budget per drive (risk_model "... per-drive", since session 13) the
  promise is tested per drive instead: the drives whose promise is within the budget (their
  summed promise against their seen-in-time collisions), the share over budget, and the cycles
  whose executed bound exceeded their allocation.

It also applies the two accounting repairs that older files need (docs/results.md, "Closed-loop
truth"): an episode whose contact came at the first instant of a cycle recorded no bound for that
cycle (its executed-step loop stopped at step 0): its plan's whole bound (plan_risk, an upper bound
of the missing first step) is added (`repaired bound`); and a success with a negative clearance met
a pedestrian only after the goal instant: its clearance is unknown and is left out of the mean.
Only the standard library is used.
"""
import argparse
import gzip
import json
import math
import os
import sys

WITHIN = {"solved", "approximate", "fallback"}


def model(e):
    """The risk model, and the controller when it is not the planner (a row of its own)."""
    c = e.get("controller", "planner")
    return e["risk_model"] if c == "planner" else e["risk_model"] + "|" + c


def read(folders):
    seen, out = set(), []
    for d in folders:
        for name in sorted(os.listdir(d)):
            if not name.startswith("episodes") or not (name.endswith(".jsonl") or name.endswith(".jsonl.gz")):
                continue
            opener = gzip.open if name.endswith(".gz") else open
            with opener(os.path.join(d, name), "rt") as f:
                for line in f:
                    if not line.strip():
                        continue
                    e = json.loads(line)
                    key = (e["scenario"], e["episode"], e["predictor"], model(e), e["delta"], e["motion"])
                    if key not in seen:
                        seen.add(key)
                        out.append(e)
    return out


def poisson_cdf(k, mu):
    return sum(math.exp(i * math.log(mu) - mu - math.lgamma(i + 1)) for i in range(k + 1)) if mu > 0 else 1.0


def poisson95(k):
    """Garwood's exact 95 % interval of a Poisson mean from one count."""
    def solve(f):
        a, b = 0.0, 10.0 * k + 20.0
        for _ in range(200):
            m = 0.5 * (a + b)
            a, b = (m, b) if f(m) else (a, m)
        return 0.5 * (a + b)
    lo = solve(lambda m: 1.0 - poisson_cdf(k - 1, m) < 0.025) if k > 0 else 0.0
    hi = solve(lambda m: poisson_cdf(k, m) > 0.025)
    return lo, hi


def median(v):
    v = sorted(v)
    return v[max(0, math.ceil(0.5 * len(v)) - 1)] if v else float("nan")


def row(eps):
    n = len(eps)
    r = {"episodes": n, "success": sum(e["success"] for e in eps), "timeouts": sum(e["status"] == "timeout" for e in eps)}
    col = [e for e in eps if e["collision"]]
    r["collisions"] = len(col)
    r["unseen"] = sum(e["collision_unobserved"] for e in col)
    r["walk_in"] = sum(e["collision_robot_stopped"] and not e["collision_unobserved"] for e in col)
    r["avoidable"] = r["collisions"] - r["unseen"] - r["walk_in"]
    cycles = [c for e in eps for c in e["cycle_log"]]
    r["cycles"] = len(cycles)
    for s in ("fallback", "infeasible", "approximate", "timeout"):
        r[s + "_cycles_pct"] = 100.0 * sum(c["status"] == s for c in cycles) / max(1, len(cycles))
    r["episodes_with_infeasible_pct"] = 100.0 * sum(any(c["status"] == "infeasible" for c in e["cycle_log"]) for e in eps) / max(1, n)
    r["collisions_after_infeasible"] = sum(
        any(c["status"] == "infeasible" and 0 <= e["collision_time_s"] - c["t_s"] + 1e-9 <= 2.0 + 1e-9 for c in e["cycle_log"])
        for e in col)
    within = sum(c["risk_bound"] for c in cycles if c["status"] in WITHIN)
    over = sum(c["risk_bound"] for c in cycles if c["status"] not in WITHIN)
    k = sum(1 for e in col if not e["collision_unobserved"] and e["cycle_log"] and e["cycle_log"][-1]["status"] in WITHIN)
    # The first-instant repair: a contact at the last cycle's start with nothing recorded for it.
    repaired = [e for e in col if e["cycle_log"] and abs(e["collision_time_s"] - e["cycle_log"][-1]["t_s"]) < 1e-9
                and e["cycle_log"][-1]["risk_bound"] == 0.0]
    r["first_instant_contacts"] = len(repaired)
    r["estimate_above_bound"] = sum(e["promised_risk_estimate"] > e["promised_risk"] + 1e-12 for e in eps)
    within_repaired = within + sum(e["cycle_log"][-1]["plan_risk"] for e in repaired if e["cycle_log"][-1]["status"] in WITHIN)
    r["within_bound_sum"], r["within_bound_sum_repaired"], r["over_bound_sum"] = within, within_repaired, over
    r["within_collisions"] = k
    lo, hi = poisson95(k)
    r["within_ratio"] = k / within if within > 0 else float("nan")
    r["within_ratio_ci95"] = [lo / within, hi / within] if within > 0 else [float("nan")] * 2
    r["mean_union_bound_pct"] = 100.0 * sum(e["promised_risk"] for e in eps) / max(1, n)
    if eps and eps[0].get("risk_budget") is not None:
        kept = [e for e in eps if e["promised_risk"] <= e["risk_budget"] * (1 + 1e-9)]
        within = sum(e["promised_risk"] for e in kept)
        k = sum(1 for e in kept if e["collision"] and not e["collision_unobserved"])
        lo, hi = poisson95(k)
        r["within_bound_sum"], r["within_collisions"] = within, k
        r["over_bound_sum"] = sum(e["promised_risk"] for e in eps if e not in kept)
        r["within_ratio"] = k / within if within > 0 else float("nan")
        r["within_ratio_ci95"] = [lo / within, hi / within] if within > 0 else [float("nan")] * 2
        r["over_budget_pct"] = 100.0 * (n - len(kept)) / max(1, n)
        r["over_allocation_cycles_pct"] = 100.0 * sum(
            c["risk_bound"] > c["allocation"] * (1 + 1e-9) for c in cycles) / max(1, len(cycles))
    neg = [e for e in eps if e["success"] and e["min_clearance_m"] is not None and e["min_clearance_m"] < 0]
    r["successes_with_negative_clearance"] = len(neg)
    clear = [e["min_clearance_m"] for e in eps if e["min_clearance_m"] is not None and e not in neg]
    r["mean_min_clearance_m"] = sum(clear) / len(clear) if clear else float("nan")
    to = [e for e in eps if e["status"] == "timeout" and e.get("final_distance_m") is not None]
    r["timeout_distance_left_m"] = median([e["final_distance_m"] for e in to])
    r["timeout_line_covered_pct"] = 100.0 * median([1.0 - e["final_distance_m"] / e["straight_line_m"] for e in to])
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+")
    ap.add_argument("--scenes", default="", help="comma-separated scenario names to pool (default: every recorded one)")
    ap.add_argument("--json", default="")
    a = ap.parse_args()
    eps = [e for e in read(a.folders) if e["recorded"]]
    if a.scenes:
        keep = set(a.scenes.split(","))
        eps = [e for e in eps if e["scenario"] in keep]
    if not eps:
        sys.exit("recount: no episodes of recorded scenes in " + ", ".join(a.folders))
    groups = {}
    for e in eps:
        protocol = "replace" if e.get("replaces_agent", -1) >= 0 else "crossing"
        groups.setdefault((e["predictor"], model(e), e["delta"], e["motion"], protocol), []).append(e)
    out = []
    for key in sorted(groups, key=lambda k: tuple(str(x) for x in k)):
        r = row(groups[key])
        r.update(dict(zip(("predictor", "risk_model", "delta", "motion", "protocol"), key)))
        r["scenes"] = sorted({e["scenario"] for e in groups[key]})
        out.append(r)
        print(f"{key[0]} {key[1]} delta {key[2]} {key[3]} {key[4]}: {r['episodes']} episodes, success {r['success']}, "
              f"collisions {r['collisions']} (unseen {r['unseen']}, walk-in {r['walk_in']}, avoidable {r['avoidable']}), "
              f"timeouts {r['timeouts']}; cycles {r['cycles']}: infeasible {r['infeasible_cycles_pct']:.2f} %, "
              f"fallback {r['fallback_cycles_pct']:.2f} %; within delta: bound sum {r['within_bound_sum']:.3f}, "
              f"{r['within_collisions']} seen-in-time collisions, ratio {r['within_ratio']:.2f} "
              f"[{r['within_ratio_ci95'][0]:.2f}, {r['within_ratio_ci95'][1]:.2f}]"
              + (f"; per drive (within budget, as above): over budget {r['over_budget_pct']:.1f} % of "
                 f"episodes, {r['over_allocation_cycles_pct']:.2f} % of cycles over their allocation"
                 if "over_budget_pct" in r else ""))
    if a.json:
        with open(a.json + ".tmp", "w") as f:
            json.dump(out, f, indent=1)
        os.replace(a.json + ".tmp", a.json)


if __name__ == "__main__":
    main()

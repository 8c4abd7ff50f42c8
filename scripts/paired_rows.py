#!/usr/bin/env python3
"""Every closed-loop row side by side, paired on the same episodes, with a success / collision plot.

Usage: scripts/paired_rows.py FOLDER... --reference LABEL [--svg OUT.svg] [--markdown OUT.md]

Reads the episodes files of the folders (as scripts/recount_closed_loop.py does: each episode
counted once by scenario, episode, predictor, risk model and controller, delta and motion) and
prints, per protocol (crossing; replace-a-pedestrian) and pedestrian motion, one line per row
(method = controller or planner, predictor, risk model, delta): episodes, success %, collisions %
with the unseen / walk-in / avoidable classes, timeouts, and, paired with the reference row on the
episodes both ran, how many the row completed that the reference did not (wins) and the other way
round (losses), and how the row failed on its losses (timeout, unseen, walk-in, avoidable
collision). LABEL names the reference as the lines print it, e.g.
"planner covnet_gsm chance shared-draw 0.05". The SVG draws success against collision rate, one
dot per row and protocol and motion. Only the standard library is used.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from recount_closed_loop import read  # noqa: E402


def label(e):
    c = e.get("controller", "planner")
    d = "" if e["delta"] is None else " %g" % e["delta"]
    return "%s %s %s%s" % (c, e["predictor"], e["risk_model"], d) if c == "planner" else "%s %s" % (c, e["predictor"])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+")
    ap.add_argument("--reference", required=True)
    ap.add_argument("--svg", default="")
    ap.add_argument("--markdown", default="")
    a = ap.parse_args()
    eps = [e for e in read(a.folders) if e["recorded"]]
    groups = {}
    for e in eps:
        protocol = "replace" if e.get("replaces_agent", -1) >= 0 else "crossing"
        groups.setdefault((protocol, e["motion"]), {}).setdefault(label(e), {})[(e["scenario"], e["episode"])] = e
    lines, dots = [], []
    for (protocol, motion) in sorted(groups):
        rows = groups[(protocol, motion)]
        ref = rows.get(a.reference, {})
        lines.append("\n%s, %s pedestrians (reference: %s, %d episodes)\n" % (protocol, motion, a.reference, len(ref)))
        lines.append("| row | episodes | success % | collisions % | unseen / walk-in / avoidable | timeouts | wins / losses vs reference "
                     "| its losses: timeout / unseen / walk-in / avoidable |")
        lines.append("|---|---|---|---|---|---|---|---|")
        for name in sorted(rows, key=lambda n: -sum(e["success"] for e in rows[n].values()) / max(1, len(rows[n]))):
            r = rows[name]
            n = len(r)
            s = sum(e["success"] for e in r.values())
            col = [e for e in r.values() if e["collision"]]
            unseen = sum(e["collision_unobserved"] for e in col)
            walk = sum(e["collision_robot_stopped"] and not e["collision_unobserved"] for e in col)
            to = sum(e["status"] == "timeout" for e in r.values())
            common = set(r) & set(ref)
            wins = sum(r[k]["success"] and not ref[k]["success"] for k in common)
            losses = sum(ref[k]["success"] and not r[k]["success"] for k in common)
            pair = "-" if name == a.reference or not common else "%d / %d (of %d)" % (wins, losses, len(common))
            lost = [r[k] for k in common if ref[k]["success"] and not r[k]["success"]]
            how = "-" if name == a.reference or not common else "%d / %d / %d / %d" % (
                sum(e["status"] == "timeout" for e in lost),
                sum(e["collision"] and e["collision_unobserved"] for e in lost),
                sum(e["collision"] and e["collision_robot_stopped"] and not e["collision_unobserved"] for e in lost),
                sum(e["collision"] and not e["collision_robot_stopped"] and not e["collision_unobserved"] for e in lost))
            lines.append("| %s | %d | %.1f | %.1f | %d / %d / %d | %d | %s | %s |" % (
                name, n, 100.0 * s / n, 100.0 * len(col) / n, unseen, walk, len(col) - unseen - walk, to, pair, how))
            dots.append((protocol, motion, name, 100.0 * s / n, 100.0 * len(col) / n))
    text = "\n".join(lines) + "\n"
    print(text)
    if a.markdown:
        with open(a.markdown + ".tmp", "w") as f:
            f.write(text)
        os.replace(a.markdown + ".tmp", a.markdown)
    if a.svg:
        write_svg(a.svg, dots)


def write_svg(path, dots):
    panels = sorted({(p, m) for p, m, *_ in dots})
    w, h, pad = 420, 360, 50
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="10">'
           % (w * len(panels), h - 2 * pad + 70)]
    colors = {"planner": "#1f77b4", "orca": "#d62728", "mpc": "#2ca02c", "dwa": "#ff7f0e", "social_force": "#9467bd"}
    for i, (p, m) in enumerate(panels):
        x0 = i * w
        out.append('<text x="%d" y="16" font-size="12">%s, %s pedestrians: success against collisions</text>' % (x0 + pad, p, m))
        out.append('<rect x="%d" y="30" width="%d" height="%d" fill="none" stroke="#999"/>' % (x0 + pad, w - 2 * pad + 20, h - 2 * pad))
        for t in range(0, 101, 20):
            X = x0 + pad + t / 100.0 * (w - 2 * pad + 20)
            Y = 30 + (h - 2 * pad) * (1 - t / 100.0)
            out.append('<text x="%.1f" y="%d" text-anchor="middle">%d</text>' % (X, 30 + (h - 2 * pad) + 14, t))
            out.append('<text x="%d" y="%.1f" text-anchor="end">%d</text>' % (x0 + pad - 4, Y + 3, t))
        out.append('<text x="%d" y="%d">collisions %%</text>' % (x0 + w // 2 - 20, 30 + (h - 2 * pad) + 30))
        out.append('<text x="%d" y="%d" transform="rotate(-90 %d %d)">success %%</text>' % (x0 + 12, h // 2, x0 + 12, h // 2))
        k = 0
        for (pp, mm, name, s, c) in dots:
            if (pp, mm) != (p, m):
                continue
            X = x0 + pad + c / 100.0 * (w - 2 * pad + 20)
            Y = 30 + (h - 2 * pad) * (1 - s / 100.0)
            col = colors.get(name.split()[0], "#555")
            out.append('<circle cx="%.1f" cy="%.1f" r="4" fill="%s"/>' % (X, Y, col))
            out.append('<text x="%.1f" y="%.1f" fill="%s">%s</text>' % (X + 6, Y + 3 + (k % 3 - 1) * 9, col, name))
            k += 1
    out.append("</svg>\n")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(out))
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()

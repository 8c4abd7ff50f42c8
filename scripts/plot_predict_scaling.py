#!/usr/bin/env python3
"""Plots `covnav bench predict --json` files as p50 (and thread-CPU p50) milliseconds per call over
the number of agents, one line per file, and prints the least-squares slope (ms per agent) over
10..100 agents. Usage: scripts/plot_predict_scaling.py out.svg LABEL=before.json LABEL=after.json
Standard library only (writes the SVG by hand)."""
import json
import sys


def slope(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")


def main():
    out = sys.argv[1]
    series = []
    for arg in sys.argv[2:]:
        label, path = arg.split("=", 1)
        j = json.load(open(path))
        series.append((label, j["agents"], j["p50_ms"], j["cpu_p50_ms"]))
    w, h, left, bottom, top, right = 640, 400, 60, 50, 30, 150
    xmax = max(max(s[1]) for s in series)
    ymax = max(max(s[2]) for s in series) * 1.1
    sx = lambda x: left + (w - left - right) * x / xmax
    sy = lambda y: h - bottom - (h - bottom - top) * y / ymax
    colours = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd"]
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
             'font-family="sans-serif" font-size="12">',
             f'<rect width="{w}" height="{h}" fill="white"/>',
             f'<line x1="{left}" y1="{sy(0)}" x2="{w - right}" y2="{sy(0)}" stroke="black"/>',
             f'<line x1="{left}" y1="{sy(0)}" x2="{left}" y2="{top}" stroke="black"/>',
             f'<text x="{(left + w - right) / 2}" y="{h - 12}" text-anchor="middle">agents</text>',
             f'<text x="14" y="{(top + h - bottom) / 2}" transform="rotate(-90 14 '
             f'{(top + h - bottom) / 2})" text-anchor="middle">p50 ms per predict() call</text>']
    for t in range(0, 6):
        x = xmax * t / 5
        parts.append(f'<text x="{sx(x)}" y="{sy(0) + 16}" text-anchor="middle">{x:.0f}</text>')
        y = ymax * t / 5
        parts.append(f'<text x="{left - 6}" y="{sy(y) + 4}" text-anchor="end">{y:.1f}</text>')
        parts.append(f'<line x1="{left}" y1="{sy(y)}" x2="{w - right}" y2="{sy(y)}" '
                     'stroke="#ddd"/>')
    for k, (label, agents, p50, cpu) in enumerate(series):
        c = colours[k % len(colours)]
        pts = " ".join(f"{sx(a):.1f},{sy(p):.1f}" for a, p in zip(agents, p50))
        parts.append(f'<polyline points="{pts}" fill="none" stroke="{c}" stroke-width="2"/>')
        for a, p in zip(agents, p50):
            parts.append(f'<circle cx="{sx(a):.1f}" cy="{sy(p):.1f}" r="3" fill="{c}"/>')
        parts.append(f'<text x="{w - right + 10}" y="{top + 20 * k + 10}" fill="{c}">{label}</text>')
        sel = [(a, p) for a, p in zip(agents, p50) if 10 <= a <= 100]
        if len(sel) >= 2:
            s = slope([a for a, _ in sel], [p for _, p in sel])
            print(f"{label}: slope {s:.4f} ms/agent over 10..100 agents; per agent "
                  + ", ".join(f"{a}: {p / a:.4f}" for a, p in sel))
    parts.append("</svg>")
    open(out, "w").write("\n".join(parts) + "\n")


if __name__ == "__main__":
    main()

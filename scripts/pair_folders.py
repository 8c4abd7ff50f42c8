#!/usr/bin/env python3
"""Two closed-loop episode folders of the same rows made by two binaries, paired drive by drive.

Usage: scripts/pair_folders.py NEW OLD

For each (predictor, delta or budget D) the drives both folders ran (by scenario and episode):
how many NEW completed that OLD did not (wins) and the other way round (losses). Where
scripts/paired_rows.py pairs different rows, this pairs the same row across binaries (its rows
have one label, so the other script would count them as one). Standard library only.
"""
import collections
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from loss_diagnostics import episodes  # noqa: E402


def load(folder):
    return {(e['scenario'], e['episode'], e['predictor'], e.get('risk_budget') or e.get('delta')): e
            for e in episodes(folder)}


def main():
    if len(sys.argv) != 3 or not all(os.path.isdir(d) for d in sys.argv[1:]):
        sys.exit(__doc__)
    new, old = load(sys.argv[1]), load(sys.argv[2])
    c = collections.Counter()
    for k, e in new.items():
        if k not in old:
            continue
        row = k[2:]
        c[row + ('pairs',)] += 1
        c[row + ('wins',)] += e['success'] and not old[k]['success']
        c[row + ('losses',)] += old[k]['success'] and not e['success']
    print('predictor | D | drives paired | wins | losses')
    for row in sorted({k[:2] for k in c}, key=str):
        print('%s | %s | %d | %d | %d' % (row + tuple(c[row + (w,)] for w in ('pairs', 'wins', 'losses'))))


if __name__ == '__main__':
    main()

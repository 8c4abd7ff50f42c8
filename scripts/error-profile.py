#!/usr/bin/env python3
"""Profile of constant-velocity endpoint errors on one split part, straight from the ETH/UCY
files (no build needed): how many 20-frame windows stand (net observed speed under 0.05 m/s),
how many end within 1 cm of the cv prediction, and the error quantiles. It explains why a single
Gaussian per step cannot be calibrated on these data (docs/results.md).

usage: scripts/error-profile.py [--data ROOT] [--split eth] [--part val]
"""
import argparse, collections, glob, math, os

ap = argparse.ArgumentParser()
ap.add_argument('--data', default=os.environ.get('COVNAV_DATA', os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', 'shared', 'data', 'eth_ucy')))
ap.add_argument('--split', default='eth')
ap.add_argument('--part', default='val')
a = ap.parse_args()
errs, stand = [], []
for path in sorted(glob.glob(os.path.join(a.data, a.split, a.part, '*.txt'))):
    tracks, frames = collections.defaultdict(dict), set()
    for line in open(path):
        p = line.split()
        if len(p) < 4:
            continue
        f = int(float(p[0]))
        tracks[int(float(p[1]))][f] = (float(p[2]), float(p[3]))
        frames.add(f)
    fl = sorted(frames)
    step = min(b - x for x, b in zip(fl, fl[1:]) if b > x)
    for d in tracks.values():
        for f0 in sorted(d):
            seq = [f0 + k * step for k in range(20)]
            if (f0 - fl[0]) % step or not all(s in d for s in seq):
                continue
            o, fut = [d[s] for s in seq[:8]], [d[s] for s in seq[8:]]
            vx, vy = o[7][0] - o[6][0], o[7][1] - o[6][1]
            e = math.hypot(o[7][0] + 12 * vx - fut[11][0], o[7][1] + 12 * vy - fut[11][1])
            errs.append(e)
            if math.hypot(o[7][0] - o[0][0], o[7][1] - o[0][1]) / (7 * 0.4) < 0.05:
                stand.append(e)
if not errs:
    raise SystemExit(f'error-profile: no full 20-frame track in {os.path.join(a.data, a.split, a.part)}')
errs.sort(); stand.sort()
q = lambda v, x: v[int(x * (len(v) - 1))]
qs = (0.1, 0.25, 0.5, 0.75, 0.9, 0.99)
print(f'{a.split}/{a.part}: {len(errs)} windows, {len(stand)} standing '
      f'({100 * len(stand) / len(errs):.1f} %), {sum(e < 0.01 for e in errs)} end within 1 cm '
      f'({100 * sum(e < 0.01 for e in errs) / len(errs):.1f} %)')
print('cv endpoint error quantiles', dict((x, round(q(errs, x), 3)) for x in qs))
if stand:
    print('standing agents', dict((x, round(q(stand, x), 3)) for x in qs))

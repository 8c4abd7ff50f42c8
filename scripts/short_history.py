#!/usr/bin/env python3
"""How well predictors do on tracks that just began: every agent a predictor is asked about at
t0, grouped by how many samples its recording has up to t0 (1 to 7, or 8 and more), scored at
the first three steps (0.4, 0.8, 1.2 s) on the ETH/UCY test scenes with each scene's own split
models (trained without it): the mean error of the mixture's mean, and how often the truth
(linear between the recording's samples) lies within 1 and 3 sigma of the moment-matched
Gaussian (HDR_1 and HDR_3; ideal 39.35 and 98.89 %).

  PYTHONPATH=build/python /usr/bin/python3 scripts/short_history.py \\
      --predictors covnet_igsm,cv [--scenes eth,hotel,univ,zara1,zara2] [--every 5] [--data PATH]

t0 runs over the recording's instants, every `--every`-th from the 9th on. The protocol's
windows (docs/protocol.md) hold only agents with full 8-sample histories; a robot meets the
others too, every time someone enters its view.
"""
import argparse, collections, os, sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'build', 'python'))
import covnav  # noqa: E402

SCENES = {'eth': ('eth/test/biwi_eth.txt', 10, 0.4 * 10 / 6),
          'hotel': ('hotel/test/biwi_hotel.txt', 10, 0.4),
          'univ': ('univ/test/students003.txt', 10, 0.4),
          'zara1': ('zara1/test/crowds_zara01.txt', 10, 0.4),
          'zara2': ('zara2/test/crowds_zara02.txt', 10, 0.4)}


def moment(pr, step):
    w = np.nan_to_num(pr.weights[:, step])
    ok = w > 0
    w, m, c = w[ok] / w[ok].sum(), pr.means[ok, step], pr.covariances[ok, step]
    mu = (w[:, None] * m).sum(0)
    cov = sum(w[i] * (c[i] + np.outer(m[i] - mu, m[i] - mu)) for i in range(len(w)))
    return mu, cov


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--predictors', required=True)
    ap.add_argument('--scenes', default='eth,hotel,univ,zara1,zara2')
    ap.add_argument('--every', type=int, default=5)
    ap.add_argument('--data', default=os.environ.get('COVNAV_DATA', os.path.join(
        os.path.dirname(__file__), '..', '..', 'shared', 'data', 'eth_ucy')))
    a = ap.parse_args()
    if a.every < 1:
        sys.exit('short_history: --every must be at least 1')
    out = collections.defaultdict(lambda: collections.defaultdict(list))
    names = a.predictors.split(',')
    for scene in a.scenes.split(','):
        if scene not in SCENES:
            sys.exit(f"short_history: unknown scene '{scene}' (known: {', '.join(SCENES)})")
        f, step, dt = SCENES[scene]
        rows = covnav.read_tracks(os.path.join(a.data, f), frame_step=step, frame_dt=dt)
        by = collections.defaultdict(list)
        for agent, t, x, y in rows:
            by[int(agent)].append((t, x, y))
        predictors = {n: covnav.Predictor(n, model_set=scene) for n in names}
        for t0 in sorted(set(np.round(rows[:, 1], 3)))[8::a.every]:
            past = rows[(rows[:, 1] <= t0 + 1e-6) & (rows[:, 1] >= t0 - 30.0)]
            for n in names:
                for agent, pr in predictors[n].predict(past, t0=t0).items():
                    track = by[agent]
                    ts = np.array([s[0] for s in track])
                    k = min(8, int(np.sum(ts <= t0 + 1e-6)))
                    for j in range(3):
                        t = pr.times[j]
                        if t > ts[-1] + 1e-6:
                            continue
                        truth = np.array([np.interp(t, ts, [s[1] for s in track]),
                                          np.interp(t, ts, [s[2] for s in track])])
                        mu, cov = moment(pr, j)
                        d = truth - mu
                        md2 = d @ np.linalg.solve(cov, d)
                        o = out[(n, k, j + 1)]
                        o['err'].append(np.linalg.norm(d))
                        o['in1'].append(md2 <= 1.0)
                        o['in3'].append(md2 <= 9.0)
    print('predictor | samples up to t0 (8: 8 and more) | step | cases | mean error m | HDR_1 % | HDR_3 %')
    print('---|---|---|---|---|---|---')
    for key in sorted(out):
        o = out[key]
        print('%s | %d | %d | %d | %.3f | %.1f | %.1f' % (key + (len(o['err']), np.mean(o['err']),
                                                           100 * np.mean(o['in1']), 100 * np.mean(o['in3']))))


if __name__ == '__main__':
    try:
        main()
    except covnav.Error as e:  # an unknown predictor, a missing data file: the library's words
        sys.exit(f'short_history: {e}')

#!/usr/bin/env python3
"""scripts/online_pairs.py on hand-made rows: the rule picks the eligible pair with the most
pooled bins in [0.8, 1.25] (all steps plus steps 1-3), an ineligible pair (HDR_3 off the band or
NLL above covnet's) never wins, and the test table adds up the covering intervals of the five
splits. Stdlib only; exits 1 on a mismatch."""
import json, os, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, '..', '..', 'scripts', 'online_pairs.py')
SPLITS = ['eth', 'hotel', 'univ', 'zara1', 'zara2']


def b(lo, hi, ratio, ci, expected=40.0):
    return {'p_lo': lo, 'p_hi': hi, 'probes': 100, 'ratio': ratio, 'expected_hits': expected,
            'ci95': {'ratio': ci}}


def row(predictor, split, hdr3, nll, good):
    """good: how many of the six bins (all steps and steps 1-3 alike) lie in [0.8, 1.25] and
    cover 1."""
    edges = [(0.001, 0.002), (0.002, 0.005), (0.005, 0.01), (0.01, 0.02), (0.02, 0.05), (0.05, 0.1)]
    bins = [b(lo, hi, 1.0, [0.9, 1.1]) if i < good else b(lo, hi, 1.5, [1.3, 1.7])
            for i, (lo, hi) in enumerate(edges)]
    return {'predictor': predictor, 'split': split, 'agents': 'all', 'hdr3': hdr3, 'nll': nll,
            'risk_calibration': bins, 'by_horizon': {'steps_1_3': {'risk_calibration': bins}}}


def write(path, rows):
    with open(path, 'w') as f:
        json.dump({'rows': rows}, f)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        nested, test = os.path.join(tmp, 'n'), os.path.join(tmp, 't')
        os.makedirs(nested)
        os.makedirs(test)
        write(os.path.join(nested, 'default.json'), [row('covnet', s, 95.0, 0.5, 0) for s in SPLITS])
        # (3, 0.98): 4 good bins; (3, 1.0): 5, the winner; (10, 1.0): 6 but HDR_3 off the band;
        # (30, 1.0): 6 but NLL above covnet's.
        for (lam, rho), (hdr3, nll, good) in {(3, 0.98): (98.9, 0.1, 4), (3, 1.0): (98.5, 0.2, 5),
                                               (10, 1.0): (97.5, 0.0, 6),
                                               (30, 1.0): (99.0, 0.6, 6)}.items():
            write(os.path.join(nested, f'l{lam}_r{rho}.json'),
                  [row('covnet_igsm', s, hdr3, nll, good) for s in SPLITS])
            os.makedirs(os.path.join(test, f'l{lam}_r{rho}'))
            write(os.path.join(test, f'l{lam}_r{rho}', 'all.json'),
                  [row('covnet_igsm', s, hdr3, nll, good) for s in SPLITS])
        out = subprocess.run([sys.executable, SCRIPT, nested, '--test', test, '--reference',
                              os.path.join(nested, 'default.json')], capture_output=True, text=True)
        text = out.stdout + out.stderr
        want = ['the rule picks (3, 1.0)', '10 1.0   not eligible', '30 1.0   not eligible',
                '3 0.98  20/30 20/30', '3 1.0   25/30 25/30']
        missing = [w for w in want if w not in text]
        if out.returncode != 0 or missing or text.count('the rule picks (3, 1.0)') != 5:
            print(text)
            print('missing:', missing)
            return 1
    print('online_pairs: the rule and the test table as expected')
    return 0


if __name__ == '__main__':
    sys.exit(main())

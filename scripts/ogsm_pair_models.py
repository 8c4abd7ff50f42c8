#!/usr/bin/env python3
"""A copy of a models folder whose <base>_ogsm files hold one prior strength and forgetting
(issue 28, session 23): `covnav evaluate --models OUT` then scores covnet_igsm / covnet_ogsm with
that pair on every split. A diagnosis of the pairs (scripts/online_pairs.py --test), never a
deployed model: the shipped files are chosen by `covnav calibrate ogsm`.

Usage: scripts/ogsm_pair_models.py MODELS OUT LAMBDA RHO [BASE]   (BASE: covnet by default)
"""
import glob
import json
import os
import shutil
import sys


def main():
    if len(sys.argv) not in (5, 6):
        sys.exit(__doc__.strip().splitlines()[-1].strip())
    src, out, lam, rho = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    base = sys.argv[5] if len(sys.argv) == 6 else "covnet"
    if not (lam > 0 and 0 < rho <= 1):
        sys.exit("ogsm_pair_models: LAMBDA must be > 0 and RHO in (0, 1]")
    os.makedirs(out, exist_ok=True)
    for f in glob.glob(os.path.join(src, "*")):
        if os.path.isfile(f):
            shutil.copy2(f, out)
    changed = 0
    for f in glob.glob(os.path.join(out, f"{base}_ogsm_*.json")):
        with open(f) as fh:
            m = json.load(fh)
        m["prior_strength"], m["forgetting"] = lam, rho
        with open(f + ".tmp", "w") as fh:
            json.dump(m, fh)
        os.replace(f + ".tmp", f)
        changed += 1
    if changed == 0:
        sys.exit(f"ogsm_pair_models: no {base}_ogsm_*.json in {src}")
    print(f"{out}: {changed} {base}_ogsm files with prior strength {lam:g}, forgetting {rho:g}")


if __name__ == "__main__":
    main()

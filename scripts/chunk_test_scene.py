#!/usr/bin/env python3
"""A data root whose test scene is cut into pieces of a given length (issue 28, session 23).

Each piece becomes a file of its own, so `covnav evaluate --data OUT --split SPLIT` walks an
online predictor over every piece from its prior, as if each were a scene: how a choice of
memory (prior strength, forgetting) depends on how long the predictor stays in one scene. The
split's train and val parts are linked, not copied. A diagnosis only: it reads the test scene.

Usage: scripts/chunk_test_scene.py DATA_ROOT SPLIT FRAMES OUT_ROOT
  (FRAMES: frames per piece, 0.4 s each on the ETH/UCY grid; 80 = 32 s, 250 = 100 s)
"""
import glob
import os
import sys


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__.strip().splitlines()[-2].strip())
    data, split, frames, out = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
    if frames < 20:
        sys.exit("chunk_test_scene: a piece needs at least 20 frames (8 observed + 12 predicted)")
    root = os.path.join(out, split)
    os.makedirs(os.path.join(root, "test"), exist_ok=True)
    for part in ("train", "val"):
        link = os.path.join(root, part)
        if not os.path.lexists(link):
            os.symlink(os.path.realpath(os.path.join(data, split, part)), link)
    files = sorted(glob.glob(os.path.join(data, split, "test", "*.txt")))
    if not files:
        sys.exit(f"chunk_test_scene: no test files in {os.path.join(data, split, 'test')}")
    for path in files:
        rows = [line.split() for line in open(path) if line.strip()]
        times = sorted({float(r[0]) for r in rows})
        step = times[1] - times[0]
        pieces = {}
        for r in rows:
            pieces.setdefault(int(round((float(r[0]) - times[0]) / step)) // frames, []).append(r)
        stem = os.path.splitext(os.path.basename(path))[0]
        for k, piece in sorted(pieces.items()):
            with open(os.path.join(root, "test", f"{stem}_part{k:02d}.txt"), "w") as f:
                f.writelines("\t".join(r) + "\n" for r in piece)
        print(f"{path}: {len(pieces)} pieces of {frames} frames")


if __name__ == "__main__":
    main()

#!/usr/bin/env bash
# Sourced by the CLI tests: a seeded synthetic ETH/UCY data root, no dataset needed.
# write_walker_root DIR: DIR/eth/{train,val,test}/scene.txt, each 14 walkers on curved paths with
# 3 cm of noise over 70 frames of 0.4 s (644 rows, awk's seeded generator, the same every run),
# and DIR/walk.txt, the same file.
write_walker_root() {
  local root=$1 p
  mkdir -p "$root/eth/train" "$root/eth/val" "$root/eth/test"
  awk 'BEGIN { srand(7)
    for (id = 1; id <= 14; id++) { x[id] = 16 * rand(); y[id] = 12 * rand(); h[id] = 6.283 * rand()
      s[id] = 0.8 + 0.6 * rand(); w[id] = 0.6 * (rand() - 0.5); f0[id] = int(20 * rand()) }
    for (f = 0; f < 70; f++) for (id = 1; id <= 14; id++) {
      if (f < f0[id] || f > f0[id] + 45) continue
      h[id] += 0.4 * w[id]; x[id] += 0.4 * s[id] * cos(h[id]); y[id] += 0.4 * s[id] * sin(h[id])
      printf "%d.0\t%d.0\t%.3f\t%.3f\n", 10 * f, id, x[id] + 0.03 * (rand() - 0.5), y[id] + 0.03 * (rand() - 0.5) } }' \
    > "$root/walk.txt"
  for p in train val test; do cp "$root/walk.txt" "$root/eth/$p/scene.txt"; done
}

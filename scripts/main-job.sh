#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and runs `covnav demo`: the robot drives three
# closed-loop episodes through a synthetic crowd (no dataset needed) with the recommended
# predictor and the shipped all5 models, writes a picture and an HTML replay per episode to
# out/demo/ and prints success, clearance, promised and realized risk and latency. Extra
# arguments go to `covnav demo` (e.g. --scene eth with the ETH/UCY data present).
# The paper's Table I: scripts/reproduce-table1.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/bin/covnav demo "$@"

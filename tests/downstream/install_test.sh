#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and builds and runs a downstream project that
# finds it with find_package(covnav). Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src" -B "$tmp/down" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/down" >/dev/null
out=$(cd "$tmp" && env -u COVNAV_MODELS "$tmp/down/downstream")
echo "$out"
# The installed models are found beside the installed library, not in the source tree.
grep -qF "models folder $tmp/prefix/share/covnav/models" <<<"$out" \
  || { echo "install: downstream did not find the installed models"; exit 1; }
"$tmp/prefix/bin/covnav" --help >/dev/null
echo "install: 1 passed, 0 failed"

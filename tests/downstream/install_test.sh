#!/usr/bin/env bash
# Installs the build tree into a prefix and builds and runs a downstream project that finds it
# with find_package(covnav), links covnav::planner, covnav::collision and covnav::prediction,
# loads the installed all5 models and plans once (main.cpp), and the example of docs/embedding.md
# (embedding_example.cpp, covnav::navigation's loop), and data_only.cpp against the
# libtorch-free targets (covnav::prediction_data, covnav::scenario_format), which must load no
# libtorch library. Checks that no libtorch header
# reaches the downstream project: none in the installed public headers, no torch include path in
# its compile commands, none in the compiler's list of the headers each program included. Then the installed
# `covnav demo` runs one short episode from the installed scenarios and models, and the
# installed Python module imports and predicts.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
# The work folder is BUILD_DIR/downstream_test (fixed paths, so that the main build's compiler
# launcher, e.g. ccache, hits on a rerun).
set -euo pipefail
build=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
work=$build/downstream_test
rm -rf "$work"; mkdir -p "$work/run"
prefix=$work/prefix
fail() { echo "install: FAILED: $*"; echo "install: 0 passed, 1 failed"; exit 1; }
t0=$(date +%s%N)
lap() {
  local ms=$((($(date +%s%N) - t0) / 1000000))
  printf 'install: %-34s at %d.%d s\n' "$1" $((ms / 1000)) $((ms % 1000 / 100))
}

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || fail "cmake --install (see $work/install.log)"
lap "cmake --install"
for f in covnet_gsm_all5.json covnet_all5.pt goal_all5.pt sfm_transformer_all5.json cv_all5.json; do
  [[ -f $prefix/share/covnav/models/$f ]] || fail "the installed models lack $f"
done
[[ -f $prefix/share/covnav/scenarios/closed_loop/crossing.yaml ]] || fail "scenarios not installed"
if grep -rlE '#[[:space:]]*include[[:space:]]*[<"](torch|ATen|c10)/' "$prefix/include"; then
  fail "an installed public header includes libtorch"
fi

launcher=$(sed -n 's/^CMAKE_CXX_COMPILER_LAUNCHER:[A-Z]*=//p' "$build/CMakeCache.txt")
cmake -S "$src" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher} >"$work/configure.log" \
  || fail "configure (see $work/configure.log)"
lap "configure the downstream project"
if grep -iE 'torch|/ATen|/c10' "$work/build/compile_commands.json"; then
  fail "a torch path is on the downstream compile line"
fi
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build"; }
lap "build it"
for target in downstream embedding_example data_only; do
  depfile=$(find "$work/build" -path "*/$target.dir/*" -name '*.cpp.o.d' | head -1)
  [[ -s $depfile ]] || fail "no dependency file of $target to check the included headers"
  grep -q "$prefix/include/covnav/planner/plan_types.h" "$depfile" || fail "$target's depfile lists no covnav header from the install prefix"
  if grep -iE 'torch|/ATen/|/c10/' "$depfile"; then fail "$target included a libtorch header"; fi
done

out=$(cd "$work/run" && env -u COVNAV_MODELS -u COVNAV_SCENARIOS "$work/build/downstream") \
  || { echo "$out"; fail "the downstream program"; }
echo "$out"
lap "run it"
# The installed models are found beside the installed library, not in the source tree.
grep -qF "models folder $prefix/share/covnav/models" <<<"$out" \
  || fail "downstream did not find the installed models"
# The libtorch-free targets: the program runs and loads no libtorch library.
(cd "$work/run" && "$work/build/data_only") || fail "the data_only program"
if ldd "$work/build/data_only" | grep -E 'libtorch|libc10'; then
  fail "data_only (covnav::prediction_data, covnav::scenario_format) loads libtorch"
fi
lap "run the libtorch-free data_only"
# The example of docs/embedding.md against the installed covnav::navigation.
(cd "$work/run" && env -u COVNAV_MODELS -u COVNAV_SCENARIOS "$work/build/embedding_example") \
  || fail "the embedding example"
lap "run the embedding example"
demo=$(cd "$work/run" && env -u COVNAV_MODELS -u COVNAV_SCENARIOS "$prefix/bin/covnav" demo \
  --episodes 1 --predictor cv --iterations 100 --out "$work/run/demo" --no-progress) \
  || { echo "$demo"; fail "the installed covnav demo"; }
grep -qF "$prefix/share/covnav/scenarios/closed_loop/crossing.yaml" <<<"$demo" \
  || { echo "$demo"; fail "the installed covnav demo did not use the installed scenarios"; }
[[ -s $work/run/demo/crossing_streams_ep0.html ]] || fail "the installed covnav demo wrote no replay"
lap "run the installed covnav demo"
# The Python module (when the build has it, docs/python.md) imports from the prefix alone and
# finds the installed libraries and models.
python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
pydir=$(sed -n 's/^COVNAV_PYTHON_INSTALL_DIR:[A-Z]*=//p' "$build/CMakeCache.txt")
if [[ -n $python && -n $pydir && -f $build/python/covnav/__init__.py ]]; then
  [[ -d $prefix/$pydir/covnav ]] || fail "the Python package is not installed in $prefix/$pydir"
  out=$(cd "$work/run" && env -u COVNAV_MODELS PYTHONPATH="$prefix/$pydir" "$python" -c '
import covnav
print(covnav.__file__)
print(covnav.models_dir())
p = covnav.Predictor("recommended").predict(covnav.synthetic_walkers(agents=3))
print(len(p), "predictions")
') || { echo "$out"; fail "import covnav from the prefix"; }
  grep -qF "$prefix/$pydir/covnav/__init__.py" <<<"$out" || { echo "$out"; fail "covnav imported from elsewhere"; }
  grep -qF "$prefix/share/covnav/models" <<<"$out" || { echo "$out"; fail "the installed module did not find the installed models"; }
  grep -qF "3 predictions" <<<"$out" || { echo "$out"; fail "the installed module did not predict"; }
  lap "import covnav from the prefix"
fi
echo "install: 1 passed, 0 failed"

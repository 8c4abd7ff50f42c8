#!/usr/bin/env bash
# Checks that every tracked C++ source and header is as clang-format (the repository's
# .clang-format, Debian's clang-format 14) writes it; names each file that is not, with the fix.
# Run by ctest (format.ClangFormat) and so by the README's test command and CI.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "clang-format not found (scripts/install-deps.sh installs it)"; exit 1; }
mapfile -t files < <(git ls-files '*.cpp' '*.h' 2>/dev/null ||
                     find . \( -name '*.cpp' -o -name '*.h' \) -not -path './build*')
# One run over all files: each violation is reported as "FILE:LINE:COL: error: ...".
report=$(clang-format --dry-run -Werror "${files[@]}" 2>&1 >/dev/null || true)
mapfile -t bad < <(grep -o '^[^:]*:[0-9]*:[0-9]*: error' <<<"$report" | cut -d: -f1 | sort -u)
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "${#bad[@]} of ${#files[@]} file(s) differ from clang-format:"
  printf '  %s\n' "${bad[@]}"
  echo "fix: clang-format -i ${bad[*]}"
  exit 1
fi
if [[ -n $report ]]; then echo "$report"; exit 1; fi  # clang-format itself failed
echo "clang-format: all ${#files[@]} tracked C++ files are formatted"

#!/usr/bin/env bash
# Runs the README's quick-start examples as written: the fenced block after
# each "<!-- quick-start: KIND -->" marker, from the source tree's root, with
# the README's build/gcc replaced by the build tree under test.
#
#   quick_start.sh SOURCE_DIR BUILD_DIR PYTHON
set -euo pipefail
src="$1" build="$2" python="$3"
cd "$src"

# block KIND: the lines of the first fenced block after the KIND marker.
block() {
  awk -v marker="<!-- quick-start: $1 -->" '
    $0 == marker { found = 1; next }
    found && /^```/ { if (inside) exit; inside = 1; next }
    inside { print }' README.md | sed "s|build/gcc|$build|g"
}

cli="$(block cli)"
py="$(block python)"
[[ -n "$cli" ]] || { echo "README.md has no quick-start cli block" >&2; exit 1; }
[[ -n "$py" ]] || { echo "README.md has no quick-start python block" >&2; exit 1; }
[[ "$(wc -l <<<"$py")" -le 5 ]] || { echo "the README's Python example is longer than five lines" >&2; exit 1; }

echo "--- cli: $cli"
out="$(bash -c "$cli")"
echo "$out"
grep -q "udds" <<<"$out" && grep -q "hwfet" <<<"$out" || { echo "the CLI printed no udds/hwfet rows" >&2; exit 1; }

echo "--- python"
pyout="$("$python" -c "$py")"
echo "$pyout"
# "<mpge> MPGe, <L> L, SoC change <d>": a positive fuel economy and fuel use.
grep -Eq '^[0-9]+\.[0-9] MPGe, 0\.[0-9]{3} L, SoC change [-+]0\.[0-9]{3}$' <<<"$pyout" ||
  { echo "the Python example printed something else" >&2; exit 1; }

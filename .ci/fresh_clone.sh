#!/usr/bin/env bash
# The README's two Quick start blocks as a newcomer runs them: a fresh clone of this repository
# in DIR (default: a new temporary folder), a new .venv, CI unset (fresh Hypothesis randomness),
# the pytest of the second block timed on its own. Prints one line: blocks' exit codes and times,
# and pytest's summary. Usage: bash .ci/fresh_clone.sh [DIR]
set -u
repo="$(cd "$(dirname "$0")/.." && pwd)"
dir="${1:-$(mktemp -d)/clone}"
rm -rf "$dir"
git clone -q "$repo" "$dir" && cd "$dir" || exit 1
readme_block() {
  awk -v want="$1" '/^## Quick start/{q=1;next} /^## /{q=0}
    q && /^```sh/{n++; inb=1; next} inb && /^```/{inb=0; next} inb && n==want' README.md
}
first="$(readme_block 1)"
second="$(readme_block 2)"
start=$SECONDS
env -u CI bash -euo pipefail -c "$first" > "$dir.block1.log" 2>&1
rc1=$?
t1=$((SECONDS - start))
start=$SECONDS
env -u CI bash -euo pipefail -c ". .venv/bin/activate
$(printf '%s\n' "$second" | grep -v '^pytest')
began=\$SECONDS; pytest; echo \"PYTEST_SECONDS \$((SECONDS - began))\"" > "$dir.block2.log" 2>&1
rc2=$?
t2=$((SECONDS - start))
echo "fresh clone of $(git rev-parse --short HEAD) in $dir: block 1 exit $rc1 in ${t1} s;" \
  "block 2 exit $rc2 in ${t2} s; $(grep PYTEST_SECONDS "$dir.block2.log");" \
  "$(grep -E '(passed|failed).* in ' "$dir.block2.log" | tail -1)"
[ "$rc1" = 0 ] && [ "$rc2" = 0 ]

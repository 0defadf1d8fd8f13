#!/usr/bin/env bash
# Mutation check of the test suite: applies one deliberate fault at a time to a copy of the
# source tree, builds it, runs the whole ctest suite and prints which tests caught the fault.
# A mutant that no test catches is a hole in the suite: the script then exits 1.
#
# Usage: scripts/mutate.sh [mutant ...]     (default: every mutant below)
# Environment: JOBS (default nproc), MUTANT_DIR (default /tmp/dayflux-mutants).
#
# Each mutant is a file, a piece of text that must occur in it exactly once, and its
# replacement; the script refuses to run a mutant whose text it cannot find, so a mutant cannot
# silently stop applying as the code moves on. Not part of CI (about ten minutes a mutant on
# the 2-core machine: a rebuild and the whole suite).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
jobs=${JOBS:-$(nproc)}
work=${MUTANT_DIR:-/tmp/dayflux-mutants}

# name | file | text | replacement
mutants=(
  "side-faces+10%|src/radiosity/hemicube.cpp|delta_ff_[cell] = rectangleFormFactor(f, u0, u1, v0, v1);|delta_ff_[cell] = rectangleFormFactor(f, u0, u1, v0, v1) * (f == 0 ? 1.0 : 1.1);"
  "top-face+10%|src/radiosity/hemicube.cpp|delta_ff_[cell] = rectangleFormFactor(f, u0, u1, v0, v1);|delta_ff_[cell] = rectangleFormFactor(f, u0, u1, v0, v1) * (f == 0 ? 1.1 : 1.0);"
  "glazing-transmittance-dropped|src/daylight/glazing.h|  glm::dvec3 rgb(double cos_theta) const { return (*this)(cos_theta) * tint_; }|  glm::dvec3 rgb(double cos_theta) const { return glm::dvec3(1 + 0 * cos_theta) * tint_; }"
  "sun-cosine-dropped|src/daylight/sun_beam.cpp|  return normal_illuminance_ * cos_p * it->second.through;|  return normal_illuminance_ * it->second.through;"
  "one-patch-solid-angle+10%|src/sky/tregenza.cpp|    const double cell = dz * daz;|    const double cell = dz * daz * (i == 40 ? 1.1 : 1.0);"
)

selected=("$@")
wanted() {
  [ ${#selected[@]} -eq 0 ] && return 0
  local m
  for m in "${selected[@]}"; do [ "$m" = "$1" ] && return 0; done
  return 1
}

mkdir -p "$work"
tree=$work/tree
build=$work/build
# The tree is brought up to date file by file: a file whose content changed is written anew (so
# make sees it newer than the objects an earlier run left), the others keep their times, and
# the build folder is reused.
mkdir -p "$tree"
git ls-files -co --exclude-standard | python3 -c '
import os, shutil, sys
tree = sys.argv[1]
names = [n for n in sys.stdin.read().splitlines() if os.path.isfile(n)]
wanted = set(names)
for root, dirs, files in os.walk(tree):
    for f in files:
        rel = os.path.relpath(os.path.join(root, f), tree)
        if rel not in wanted:
            os.remove(os.path.join(root, f))
for name in names:
    dest = os.path.join(tree, name)
    if os.path.isfile(dest) and open(dest, "rb").read() == open(name, "rb").read():
        continue
    os.makedirs(os.path.dirname(dest) or ".", exist_ok=True)
    shutil.copyfile(name, dest)
' "$tree"
cmake -S "$tree" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"

results=()
escaped=0
for spec in "${mutants[@]}"; do
  IFS='|' read -r name file text replacement <<< "$spec"
  wanted "$name" || continue
  cp "$root/$file" "$tree/$file"
  if ! python3 - "$tree/$file" "$text" "$replacement" <<'EOF'
import sys
path, text, replacement = sys.argv[1:4]
source = open(path).read()
if source.count(text) != 1:
    sys.exit(f"{path}: the mutant's text occurs {source.count(text)} times, not once: {text!r}")
open(path, "w").write(source.replace(text, replacement))
EOF
  then
    echo "mutate.sh: mutant $name does not apply" >&2
    exit 2
  fi
  echo "== $name: building" >&2
  if ! cmake --build "$build" -j"$jobs" > "$work/$name.build.log" 2>&1; then
    echo "mutate.sh: mutant $name does not build (see $work/$name.build.log)" >&2
    cp "$root/$file" "$tree/$file"
    exit 2
  fi
  echo "== $name: running the suite" >&2
  DAYFLUX_GL_REQUIRED=1 ctest --test-dir "$build" -j"$jobs" > "$work/$name.ctest.log" 2>&1 || true
  cp "$root/$file" "$tree/$file"
  failed=$(grep -E '^\s+[0-9]+ - ' "$work/$name.ctest.log" | sed -E 's/^\s+[0-9]+ - //; s/ \((Failed|SEGFAULT|Subprocess aborted|Timeout|Exception)\)$//' || true)
  count=$(printf '%s' "$failed" | grep -c . || true)
  if [ "$count" -eq 0 ]; then
    escaped=$((escaped + 1))
    results+=("| $name | **not caught** | |")
  else
    # (head closes the pipe early: with pipefail that is not a failure of the script)
    first=$(printf '%s\n' "$failed" | grep -v 'in one process' | head -4 | sed 's/|/\\|/g' | paste -sd ';' | sed 's/;/; /g' || true)
    results+=("| $name | $count | $first |")
  fi
done
# The build folder keeps the last mutant's objects: rebuild the clean tree so a rerun starts clean.
cmake --build "$build" -j"$jobs" > "$work/restore.build.log" 2>&1 || true

echo
echo "| mutant | tests failing | some of them |"
echo "| --- | --- | --- |"
printf '%s\n' "${results[@]}"
if [ "$escaped" -gt 0 ]; then
  echo "mutate.sh: $escaped mutant(s) escaped the suite" >&2
  exit 1
fi

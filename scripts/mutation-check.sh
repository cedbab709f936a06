#!/usr/bin/env bash
# Mutation check of the test suite (issue 15): plants one small bug at a time into a scratch copy
# of the sources, rebuilds incrementally, runs the suites and reports which suite (and which
# Boost test cases) caught each plant, or SURVIVED, and the score. Not part of CI: it takes tens
# of minutes (about a minute per plant on two cores).
#
# usage: scripts/mutation-check.sh [--full] [--only ID[,ID...]] [--plants FILE] [--jobs N]
#   --full     run every ctest entry for every plant (default: each plant's own regex, the
#              fifth field of the plant list; `measurements` is in all of them)
#   --only     run only these plants
#   --plants   the plant list (default test/mutation/plants.txt; its header gives the format)
#   --jobs N   ninja jobs (default 2)
# environment: MUTATION_SCRATCH (default build/mutation-scratch): the scratch copy and its
#   build (build/ keeps the relative layout of the worktree, so ccache hits across them);
#   CTEST_TIMEOUT (default 900 s per ctest entry).
#
# The copy is taken from the working tree (committed or not) with `git ls-files`; the worktree
# itself is never modified. The score is printed twice: with every suite run, and without the
# `measurements` suite (the suite before issue 15's tests). Run it niced on a shared machine:
#   nice -n 10 scripts/mutation-check.sh
set -uo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
plants="$repo/test/mutation/plants.txt"
scratch="${MUTATION_SCRATCH:-$repo/build/mutation-scratch}"
timeout="${CTEST_TIMEOUT:-900}"
full=0 only="" jobs=2
while [ $# -gt 0 ]; do
  case "$1" in
  --full) full=1 ;;
  --only) only=",$2," && shift ;;
  --plants) plants="$2" && shift ;;
  --jobs) jobs="$2" && shift ;;
  -h | --help) sed -n '2,21p' "${BASH_SOURCE[0]}" && exit 0 ;;
  *) echo "mutation-check: unknown option $1" >&2 && exit 2 ;;
  esac
  shift
done
[ -f "$plants" ] || { echo "mutation-check: no plant list $plants" >&2; exit 2; }
command -v python3 > /dev/null || { echo "mutation-check: python3 is needed" >&2; exit 1; }

tree="$scratch/tree"
build="$tree/build"
log="$scratch/logs"
mkdir -p "$tree" "$log"
start=$(date +%s)

# ---- the scratch copy: files whose content changed are written (with a new modification time,
# so that ninja rebuilds them); the files of every plant are touched, so that no object built
# from a plant of an earlier, interrupted run survives ----
(cd "$repo" && git ls-files -z --cached --others --exclude-standard) | python3 -c '
import os, sys
repo, tree = sys.argv[1], sys.argv[2]
for name in sys.stdin.buffer.read().decode().split("\0"):
    if not name or name.startswith("build"): continue
    src, dst = os.path.join(repo, name), os.path.join(tree, name)
    if not os.path.isfile(src): continue
    data = open(src, "rb").read()
    if os.path.isfile(dst) and open(dst, "rb").read() == data: continue
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    open(dst, "wb").write(data)
    os.chmod(dst, os.stat(src).st_mode)
' "$repo" "$tree"
grep -v '^#' "$plants" | grep ' @@ ' | awk -F' @@ ' '{print $2}' | sort -u |
  while read -r f; do [ -f "$tree/$f" ] && touch "$tree/$f"; done
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$tree" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release > "$log/configure.txt" 2>&1 ||
    { echo "mutation-check: configure failed, see $log/configure.txt" >&2; exit 1; }
fi

# The ninja targets of the ctest entries matching a regex (test_NAME for the Boost suites, the
# program for the examples and benchmarks: everything).
targets_for() {
  local regex="$1" t names
  names=$(cd "$build" && ctest -N -R "$regex" | sed -n 's/^ *Test *#[0-9]*: //p')
  local out=""
  for t in $names; do
    case "$t" in
    core | io | mesh_io | pictures | volume | segmentation | measurements) out="$out test_$t" ;;
    segmentation_*) out="$out test_segmentation skeleton_digest" ;;
    *) out="all" && break ;;
    esac
  done
  [ "$full" = 1 ] && out="all"
  echo "${out:-all}"
}

# Applies (or, with --revert, undoes) one plant: the original must occur exactly once.
apply_plant() {
  python3 - "$@" << 'EOF'
import sys
mode, path, old, new = sys.argv[1:5]
if mode == "revert":
    old, new = new, old
text = open(path).read()
n = text.count(old)
if n != 1:
    sys.stderr.write("found %d times in %s: %s\n" % (n, path, old))
    sys.exit(1)
open(path, "w").write(text.replace(old, new))
EOF
}

# Runs the ctest entries matching $1; sets failed_suites and failed_cases.
run_suites() {
  local regex="$1" out="$2"
  [ "$full" = 1 ] && regex="."
  (cd "$build" && ctest -R "$regex" --timeout "$timeout" --output-on-failure) < /dev/null > "$out" 2>&1
  local clean
  clean=$(sed 's/\x1b\[[0-9;]*m//g' "$out")
  failed_suites=$(echo "$clean" | sed -nE 's/^[[:space:]]*[0-9]+ - ([^ ]+) \(.*\)$/\1/p' |
    sort -u | tr '\n' ' ')
  failed_cases=$(echo "$clean" | grep -o 'error: in "[^"]*"' | sed 's/error: in "\(.*\)"/\1/' |
    sort -u | head -3 | tr '\n' ' ')
}

# ---- the baseline: every suite the selected plants use must pass unplanted ----
selected() { # the plant lines to run
  grep -v '^#' "$plants" | grep ' @@ ' | while IFS= read -r l; do
    [ -z "$only" ] || [[ "$only" == *",${l%% @@ *},"* ]] && echo "$l"
  done
}
all_regex=$(selected | awk -F' @@ ' '{print $5}' |
  sed 's/^\^(//; s/)\$$//' | tr '|' '\n' | sort -u | paste -sd'|')
all_regex="^($all_regex)\$"
echo "mutation-check: scratch copy in $tree; building ($(targets_for "$all_regex"))" >&2
if ! ninja -C "$build" -j "$jobs" $(targets_for "$all_regex") > "$log/build-baseline.txt" 2>&1; then
  echo "mutation-check: the unplanted copy does not build, see $log/build-baseline.txt" >&2
  exit 1
fi
run_suites "$all_regex" "$log/baseline.txt"
if [ -n "$failed_suites" ]; then
  echo "mutation-check: the unplanted suites fail ($failed_suites), see $log/baseline.txt" >&2
  exit 1
fi
echo "mutation-check: baseline passes ($all_regex, $(($(date +%s) - start)) s)" >&2

# ---- the plants (an interrupted run reverts the plant it was on) ----
cur_file="" cur_old="" cur_new=""
revert_current() {
  [ -n "$cur_file" ] && apply_plant revert "$cur_file" "$cur_old" "$cur_new"
  cur_file=""
}
trap revert_current EXIT
total=0 caught=0 caught_old=0 survivors="" invalid=""
printf '%-22s %-8s %-30s %s\n' "plant" "time" "caught by (suite)" "failing test cases" > "$log/table.txt"
while IFS= read -r line <&3; do
  case "$line" in '#'* | '') continue ;; esac
  id=$(echo "$line" | awk -F' @@ ' '{print $1}')
  [ -n "$only" ] && [[ "$only" != *",$id,"* ]] && continue
  file=$(echo "$line" | awk -F' @@ ' '{print $2}')
  old=$(echo "$line" | awk -F' @@ ' '{print $3}')
  new=$(echo "$line" | awk -F' @@ ' '{print $4}')
  regex=$(echo "$line" | awk -F' @@ ' '{print $5}')
  t0=$(date +%s)
  if ! apply_plant apply "$tree/$file" "$old" "$new" 2> "$log/$id.apply.txt"; then
    row="DOES NOT APPLY (see logs/$id.apply.txt)"
    invalid="$invalid $id"
  elif cur_file="$tree/$file" cur_old="$old" cur_new="$new" && ! ninja -C "$build" -j "$jobs" $(targets_for "$regex") > "$log/$id.build.txt" 2>&1; then
    row="DOES NOT BUILD (see logs/$id.build.txt)"
    invalid="$invalid $id"
    revert_current
  else
    run_suites "$regex" "$log/$id.test.txt"
    revert_current
    total=$((total + 1))
    if [ -n "$failed_suites" ]; then
      caught=$((caught + 1))
      old_suites=$(echo "$failed_suites" | tr ' ' '\n' | grep -v '^measurements$' | grep -c .)
      [ "$old_suites" -gt 0 ] && caught_old=$((caught_old + 1))
      row=$(printf '%-30s %s' "$failed_suites" "$failed_cases")
    else
      row="SURVIVED"
      survivors="$survivors $id"
    fi
  fi
  printf '%-22s %-8s %s\n' "$id" "$(($(date +%s) - t0)) s" "$row" | tee -a "$log/table.txt" >&2
done 3< "$plants"

elapsed=$(($(date +%s) - start))
echo
cat "$log/table.txt"
echo
if [ "$total" -gt 0 ]; then
  echo "score: $caught of $total plants caught ($((100 * caught / total))%)"
  echo "score without the measurements suite: $caught_old of $total ($((100 * caught_old / total))%)"
fi
[ -n "$survivors" ] && echo "survivors:$survivors"
[ -n "$invalid" ] && echo "plants that do not apply or build (not scored):$invalid"
echo "time: $elapsed s ($([ "$full" = 1 ] && echo 'every suite' || echo 'per-plant suites'))"
[ -z "$survivors" ] && [ -z "$invalid" ]

#!/usr/bin/env bash
# mutate.sh: the mutation check. Each mutant of tests/mutants/mutants.txt (a
# small change to rtl/ or model/, or to both alike) is applied alone to a
# scratch copy of the committed tree, its tests and fuzz seeds are run, and
# the mutant is killed (something failed) or survived (nothing noticed).
#
#   tools/mutate.sh [--list] [--baseline] [--file LIST] [PATTERN ...]
#
# PATTERN: run only the mutants whose name matches one of these (bash regular
# expressions, e.g. `clip` or '^model_'); none runs every mutant. --list
# prints the mutants (name, files, why) and stops. --baseline first runs
# every selected mutant's tests and fuzz seeds on the tree as committed: they
# must pass, or a kill would prove nothing. --file LIST reads another list.
# BUILD (default build) names the folder: $BUILD-mutate/ holds the copy
# (src/), its build (src/build/), a log per mutant (logs/) and the report
# (report.md). JOBS (default 2) is ninja's and ctest's parallelism.
#
# The copy is the committed tree (git archive HEAD), not the work tree: a
# mutant runs against what is committed, so the report says what a commit
# kills. Only the files that differ from the last copy are replaced, so ninja
# rebuilds what a new commit changed and nothing else. The build folder lies
# inside the copy, as build/ lies inside the work tree, so the compile lines
# (relative to CCACHE_BASEDIR, set to the copy) are the normal build's and
# ccache gives the host and model objects back. The verilated models embed
# their RTL's paths, so they are compiled once here and then come back from
# ccache too whenever an RTL file is restored.
#
# Per mutant: its edits are applied (a `from` that does not occur exactly once
# in its file stops the run before anything is built), its targets rebuilt (a
# failing build is "stillborn", counted apart), its tests run (ctest -R, the
# first failure kills), then `rastersim fuzz --seed 1 --streams N` (a non-zero
# exit kills), and its files restored. A restored file gets a new time stamp,
# as the mutant did: ninja then rebuilds from the original, where keeping the
# old stamp would leave the mutant's objects in place. On exit or an
# interrupt the applied files are restored; an interrupt stops the run and is
# never counted as a kill.
set -euo pipefail

tool=mutate.sh
usage() { sed -n '7p' "$0" | sed 's/^#  *//' >&2; exit 2; }

top=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
list_file=$top/tests/mutants/mutants.txt
do_list=0 do_baseline=0 patterns=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --list) do_list=1; shift ;;
    --baseline) do_baseline=1; shift ;;
    --file) list_file=$(realpath "$2"); shift 2 ;;
    -h|--help) usage ;;
    -*) echo "$tool: unknown option $1" >&2; usage ;;
    *) patterns+=("$1"); shift ;;
  esac
done
cd "$top"
BUILD=${BUILD:-build}
JOBS=${JOBS:-2}
work=$top/$BUILD-mutate
src=$work/src
bdir=$src/build

# ---------------------------------------------------------------------------
# The list: mutant blocks, one keyword a line, TEXT the rest of the line.
# M_* per mutant, E_* per edit (E_MUT the mutant's index).
# ---------------------------------------------------------------------------
M_NAME=() M_BUILD=() M_TEST=() M_FUZZ=() M_WHY=() M_FILES=()
E_MUT=() E_FILE=() E_FROM=() E_TO=()
parse_list() {
  local n=-1 line key rest lineno=0 file=""
  fail() { echo "$tool: $list_file:$lineno: $*" >&2; exit 2; }
  while IFS= read -r line || [[ -n $line ]]; do
    lineno=$((lineno + 1))
    [[ $line =~ ^[[:space:]]*(#|$) ]] && continue
    key=${line%% *}
    rest=""
    [[ $line == *" "* ]] && rest=${line#* }
    case "$key" in
      mutant)
        [[ $rest =~ ^[A-Za-z0-9_.-]+$ ]] || fail "a mutant's name is letters, digits, _ . -: '$rest'"
        local m
        for m in "${M_NAME[@]}"; do [[ $m != "$rest" ]] || fail "mutant $rest named twice"; done
        n=$((n + 1)); M_NAME[n]=$rest; M_BUILD[n]=""; M_TEST[n]=""; M_FUZZ[n]=0; M_WHY[n]=""
        M_FILES[n]=""; file="" ;;
      edit|from|to|build|test|fuzz|why)
        [[ $n -ge 0 ]] || fail "'$key' before the first 'mutant'" ;;&
      edit)
        [[ -f $top/$rest ]] || fail "no file $rest"
        [[ $rest == rtl/* || $rest == model/* ]] || fail "a mutant edits rtl/ or model/, not $rest"
        file=$rest
        [[ " ${M_FILES[n]} " == *" $rest "* ]] || M_FILES[n]="${M_FILES[n]:+${M_FILES[n]} }$rest" ;;
      from)
        [[ -n $file ]] || fail "'from' without an 'edit' before it"
        [[ -n $rest ]] || fail "an empty 'from'"
        E_MUT+=("$n"); E_FILE+=("$file"); E_FROM+=("$rest"); E_TO+=("") ;;
      to)
        local k=$((${#E_MUT[@]} - 1))
        [[ $k -ge 0 && ${E_MUT[k]} == "$n" && ${E_TO[k]} == "" && -n ${E_FROM[k]} ]] ||
          fail "'to' without its 'from'"
        [[ $rest != "${E_FROM[k]}" ]] || fail "'to' is its 'from'"
        E_TO[k]=$rest; file="" ;;
      build) M_BUILD[n]=$rest ;;
      test) M_TEST[n]=$rest ;;
      fuzz) [[ $rest =~ ^[0-9]+$ ]] || fail "fuzz takes a number of streams"; M_FUZZ[n]=$rest ;;
      why) M_WHY[n]=$rest ;;
      *) fail "unknown keyword '$key'" ;;
    esac
  done < "$list_file"
  local i
  for i in "${!M_NAME[@]}"; do
    [[ -n ${M_FILES[i]} ]] || { echo "$tool: mutant ${M_NAME[i]} has no edit" >&2; exit 2; }
    [[ -n ${M_TEST[i]} || ${M_FUZZ[i]} -gt 0 ]] ||
      { echo "$tool: mutant ${M_NAME[i]} has neither tests nor fuzz seeds" >&2; exit 2; }
    [[ -n ${M_WHY[i]} ]] || { echo "$tool: mutant ${M_NAME[i]} has no 'why'" >&2; exit 2; }
  done
  local k
  for k in "${!E_MUT[@]}"; do
    [[ -n ${E_TO[k]} ]] || { echo "$tool: mutant ${M_NAME[${E_MUT[k]}]}: a 'from' without its 'to'" >&2; exit 2; }
  done
}
parse_list

selected=()
for i in "${!M_NAME[@]}"; do
  if [[ ${#patterns[@]} -eq 0 ]]; then selected+=("$i"); continue; fi
  for p in "${patterns[@]}"; do
    if [[ ${M_NAME[i]} =~ $p ]]; then selected+=("$i"); break; fi
  done
done
[[ ${#selected[@]} -gt 0 ]] || { echo "$tool: no mutant matches ${patterns[*]}" >&2; exit 2; }

if [[ $do_list == 1 ]]; then
  for i in "${selected[@]}"; do printf '%-28s %s\n%28s %s\n' "${M_NAME[i]}" "${M_FILES[i]}" "" "${M_WHY[i]}"; done
  exit 0
fi

# ---------------------------------------------------------------------------
# The copy of the committed tree
# ---------------------------------------------------------------------------
occurrences() {  # FILE TEXT: how many times TEXT occurs in FILE, literally
  MUT_TEXT=$2 perl -0777 -ne '$t = $ENV{MUT_TEXT}; $n = () = /\Q$t\E/g; print $n' "$1"
}

export_tree() {
  local fresh=$work/export
  rm -rf "$fresh"
  mkdir -p "$fresh" "$src"
  git -C "$top" archive HEAD | tar -x -C "$fresh"
  # Replace what changed, remove what went; the build folder stays.
  (cd "$fresh" && find . -type f -print0) | while IFS= read -r -d '' f; do
    if ! cmp -s "$fresh/$f" "$src/$f"; then
      mkdir -p "$(dirname "$src/$f")"
      cp "$fresh/$f" "$src/$f"
    fi
  done
  (cd "$src" && find . -path ./build -prune -o -type f -print0) | while IFS= read -r -d '' f; do
    [[ -e $fresh/$f ]] || rm -f "$src/$f"
  done
  rm -rf "$fresh"
}

# Every edit of the selected mutants checked on the pristine copy before
# anything is built: a list that no longer fits the sources stops here.
check_edits() {
  local bad=0 k n
  for k in "${!E_MUT[@]}"; do
    [[ " ${selected[*]} " == *" ${E_MUT[k]} "* ]] || continue
    n=$(occurrences "$src/${E_FILE[k]}" "${E_FROM[k]}")
    if [[ $n != 1 ]]; then
      echo "$tool: mutant ${M_NAME[${E_MUT[k]}]}: '${E_FROM[k]}' occurs $n times in ${E_FILE[k]}, not once" >&2
      bad=1
    fi
  done
  [[ $bad == 0 ]] || { echo "$tool: fix ${list_file#$top/} (a 'from' must occur exactly once)" >&2; exit 2; }
}

applied=""  # the files of the mutant applied now, restored by restore()
restore() {
  local f
  for f in $applied; do cp "$work/orig/$f" "$src/$f"; done
  applied=""
}
trap 'restore' EXIT
# An interrupt reaches ctest, ninja and rastersim as well; they end on it with a failure of
# their own, and bash then leaves its trap alone (the child took the signal), so their results
# are read for it too (interrupted below): an interrupt is never counted as a kill.
interrupted() {
  restore
  echo "$tool: interrupted; the sources are restored" >&2
  exit 130
}
trap interrupted INT TERM

apply_mutant() {  # INDEX
  local i=$1 f k
  rm -rf "$work/orig"
  for f in ${M_FILES[i]}; do
    mkdir -p "$(dirname "$work/orig/$f")"
    cp -p "$src/$f" "$work/orig/$f"
  done
  applied=${M_FILES[i]}
  for k in "${!E_MUT[@]}"; do
    [[ ${E_MUT[k]} == "$i" ]] || continue
    local n
    n=$(occurrences "$src/${E_FILE[k]}" "${E_FROM[k]}")
    if [[ $n != 1 ]]; then  # an earlier edit of the same mutant took it away, or made a second
      echo "$tool: mutant ${M_NAME[i]}: '${E_FROM[k]}' occurs $n times in ${E_FILE[k]} after its earlier edits" >&2
      exit 2
    fi
    MUT_FROM=${E_FROM[k]} MUT_TO=${E_TO[k]} perl -0777 -i -pe \
      '$f = $ENV{MUT_FROM}; $t = $ENV{MUT_TO}; s/\Q$f\E/$t/' "$src/${E_FILE[k]}"
  done
}

targets_of() {  # INDEX: its build targets, rastersim added when it fuzzes
  local t=${M_BUILD[$1]}
  [[ ${M_FUZZ[$1]} -gt 0 && " $t " != *" rastersim "* ]] && t="$t rastersim"
  echo $t
}

# run_checks INDEX LOG: prints "killed BY", "survived" or "interrupted"
run_checks() {
  local i=$1 log=$2
  if [[ -n ${M_TEST[i]} ]]; then
    local out=$work/ctest.out
    if ! ctest --test-dir "$bdir" -R "${M_TEST[i]}" -j "$JOBS" --timeout 600 --stop-on-failure \
         --output-on-failure > "$out" 2>&1; then
      cat "$out" >> "$log"
      if grep -q "(INTERRUPT)" "$out"; then echo interrupted; return; fi
      local by
      # The summary's "NNN - Name (Failed)" lines: the first is the killer.
      by=$(sed -n '/The following tests FAILED/,$p' "$out" | sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\).* (\([^()]*\))$/\1 (\2)/p' | head -1)
      echo "killed ${by:-ctest failed}"
      return
    fi
    cat "$out" >> "$log"
  fi
  if [[ ${M_FUZZ[i]} -gt 0 ]]; then
    local rc=0
    "$bdir/sim/rastersim" fuzz --seed 1 --streams "${M_FUZZ[i]}" --no-shrink \
      --out "$work/fuzz_out" --overwrite >> "$log" 2>&1 || rc=$?
    # Stopped by SIGHUP, SIGINT or SIGTERM (rastersim dies by the signal it took); a crash is a kill.
    if [[ $rc == 129 || $rc == 130 || $rc == 143 ]]; then echo interrupted; return; fi
    if [[ $rc != 0 ]]; then echo "killed fuzz --seed 1 --streams ${M_FUZZ[i]} (exit $rc)"; return; fi
  fi
  echo "survived"
}

export CCACHE_BASEDIR=$src
mkdir -p "$work/logs"
commit=$(git -C "$top" rev-parse --short HEAD)  # the report names what was exported, not a later HEAD
echo "$tool: exporting $commit to $src"
export_tree
check_edits

union=""
for i in "${selected[@]}"; do
  for t in $(targets_of "$i"); do [[ " $union " == *" $t "* ]] || union="$union $t"; done
done
echo "$tool: configuring and building$union (the unmutated tree)"
cmake -S "$src" -B "$bdir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRASTERSIM_WERROR=ON > "$work/configure.log" 2>&1 ||
  { tail -30 "$work/configure.log" >&2; exit 1; }
# shellcheck disable=SC2086
ninja -C "$bdir" -j "$JOBS" $union > "$work/build.log" 2>&1 || { tail -40 "$work/build.log" >&2; exit 1; }
for i in "${selected[@]}"; do
  [[ -z ${M_TEST[i]} ]] && continue
  # grep -c reads to the end: grep -q would stop ctest with SIGPIPE, a failure under pipefail.
  if [[ $(ctest --test-dir "$bdir" -N -R "${M_TEST[i]}" | grep -c "^ *Test *#" || true) == 0 ]]; then
    echo "$tool: mutant ${M_NAME[i]}: no test matches '${M_TEST[i]}' (are its targets in 'build'?)" >&2
    exit 2
  fi
done

if [[ $do_baseline == 1 ]]; then
  for i in "${selected[@]}"; do
    log=$work/logs/baseline-${M_NAME[i]}.log
    : > "$log"
    r=$(run_checks "$i" "$log")
    [[ $r != interrupted ]] || interrupted
    if [[ $r != survived ]]; then
      echo "$tool: the unmutated tree fails ${M_NAME[i]}'s checks: ${r#killed } (see $log)" >&2
      exit 1
    fi
  done
  echo "$tool: baseline: every selected mutant's checks pass on the unmutated tree"
fi

killed=0 survived=0 stillborn=0
rows=() survivors=() stillborns=()
total_start=$SECONDS
for i in "${selected[@]}"; do
  name=${M_NAME[i]} log=$work/logs/${M_NAME[i]}.log start=$SECONDS
  : > "$log"
  apply_mutant "$i"
  for f in ${M_FILES[i]}; do diff -u "$work/orig/$f" "$src/$f" >> "$log" || true; done
  # shellcheck disable=SC2046
  if ! ninja -C "$bdir" -j "$JOBS" $(targets_of "$i") >> "$log" 2>&1; then
    ! grep -q "interrupted by user" "$log" || interrupted
    result=stillborn by="the build failed"
    stillborn=$((stillborn + 1)); stillborns+=("$name")
  else
    r=$(run_checks "$i" "$log")
    [[ $r != interrupted ]] || interrupted
    if [[ $r == survived ]]; then
      result=survived by=""
      survived=$((survived + 1)); survivors+=("$i")
    else
      result=killed by=${r#killed }
      killed=$((killed + 1))
    fi
  fi
  restore
  secs=$((SECONDS - start))
  printf '%s: %-28s %-9s %s (%d s)\n' "$tool" "$name" "$result" "$by" "$secs"
  rows+=("| $name | ${M_FILES[i]// /, } | $result | ${by//|/\\|} | $secs |")
done
# The restored files built again, so the build folder holds the committed tree.
ninja -C "$bdir" -j "$JOBS" $union > "$work/build.log" 2>&1 || true

ratio="n/a"
if [[ $((killed + survived)) -gt 0 ]]; then
  ratio=$(awk -v k=$killed -v s=$survived 'BEGIN { printf "%d / %d = %.0f %%", k, k + s, 100 * k / (k + s) }')
fi
{
  echo "# Mutation check"
  echo
  echo "Commit $commit, $(date -u '+%Y-%m-%d %H:%M UTC'), ${#selected[@]} mutants" \
       "in $(( (SECONDS - total_start) / 60 )) min."
  echo
  echo "Killed $killed, survived $survived, stillborn $stillborn (left out of the ratio)."
  echo "Kill ratio killed / (killed + survived): $ratio."
  echo
  echo "| mutant | files | result | killed by | seconds |"
  echo "| --- | --- | --- | --- | ---: |"
  printf '%s\n' "${rows[@]}"
  if [[ ${#survivors[@]} -gt 0 ]]; then
    echo
    echo "Survivors:"
    echo
    for i in "${survivors[@]}"; do echo "* ${M_NAME[i]}: ${M_WHY[i]}"; done
  fi
  if [[ ${#stillborns[@]} -gt 0 ]]; then
    echo
    echo "Stillborn (see logs/NAME.log): ${stillborns[*]}"
  fi
} > "$work/report.md"
echo "$tool: killed $killed, survived $survived, stillborn $stillborn; kill ratio $ratio"
echo "$tool: report $work/report.md, a log per mutant in $work/logs/"

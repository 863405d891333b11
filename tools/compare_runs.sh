#!/usr/bin/env bash
# tools/compare_runs.sh - the restructuring guard: do two commits produce the same results?
#
# usage: tools/compare_runs.sh [options] OLD NEW
#   OLD, NEW   commits (sha, branch, tag, HEAD~2 ...) of the repository this script lives in;
#              NEW may be WORKTREE: the repository's current working tree (tracked and untracked,
#              not ignored files), uncached - to check a change before committing it.
#   --all      also the runs whose tests are labelled long or slow (default: skipped, listed)
#   --only RE  only the runs whose name matches the extended regular expression RE
#   -j N       runs at a time (default 2)
#   --timeout S  per run (default 1800 s; exit status 124 when it fires)
#   --all-snapshots  compare every snapshot, not only the last one
#   --rebuild  throw away the cached sources, builds and runs of OLD and NEW first
#   --manifest-from REF  take the run list from REF's manifest (default: NEW's; see below)
#   --exact    run the tests' command lines only (default: a run that writes no snapshot gets
#              --set output.snapshot_interval=1e9, its first and final states; see 2.)
#   --list     print the runs and their command lines, run nothing
# Environment: FSI_CMP_DIR, the scratch folder (default /work/cmp; keep it outside the repository).
#
# What it does:
# 1. Each commit is exported (git archive) into $FSI_CMP_DIR/src-<full sha>, configured (Release,
#    the options' defaults) into build-<sha> and only `sphfsi` is built. Its runs go to
#    runs-<sha>/<run>/{out,log,rc,args,wall}. Everything is cached by full sha: a build with its
#    marker and a run whose rc is 0 and whose command line is the same are reused, so comparing a
#    baseline with each new step reruns only the new side. A dirty working tree is never a commit:
#    only WORKTREE runs it (src-WORKTREE, always rerun). OLD = NEW reruns NEW's side afresh
#    (runs-<sha>-rerun) to show that the runs themselves are deterministic.
# 2. The runs are the rows of the run manifest, build-<sha>/tests/case_runs.tsv, which the test
#    CMake code writes at configure time from the same SET lists the tests use
#    (tests/CMakeLists.txt fsi_manifest_add): every case test's run, the uninterrupted run of each
#    restart test and the one-rank run of each MPI test, and the capped runs of
#    tests/cases/capped.cmake (the decks of cases/ that only long or slow tests run, the bench
#    decks; cut short). Rows with the same deck and --set values are one run (named after its
#    first test of the default tier, else its first test; the others are listed with it). NEW's manifest is used for both commits, so both run
#    the same command lines; a NEW that predates the manifest takes the manifest of the commit
#    the script's repository has checked out (HEAD), and says so. Each run is
#      (cd src-<sha> && build-<sha>/sphfsi run DECK --out runs-<sha>/<run>/out --quiet --set ...)
#    on one rank, the deck by its path relative to the repository (deck.resolved.yml names it).
#    A run whose snapshot interval is 0 (the last output.snapshot_interval of its sets, else the
#    deck's, read from NEW's deck) writes no snapshot, so only its probes would be compared: the
#    guard appends --set output.snapshot_interval=1e9 to it (the first and the final state;
#    output times do not change the steps, the integrators stop at end_time only), unless
#    --exact.
# 3. Compared, per run: the set of files in OUT (a file on one side only is a difference),
#    every probe CSV, deck.resolved.yml and the XDMF index byte for byte (cmp), and the last
#    snapshot (by step) dataset for dataset and attribute for attribute with zero tolerance:
#    h5diff without -d/-p (status 0 same, 1 differ - values, attributes, an object in one file
#    only -, 2 error; NaN equals NaN, -0 differs from 0) plus `h5dump -H` (datatypes and shapes:
#    h5diff passes a float64 dataset against a float32 one holding the same values). The HDF5
#    files themselves are not cmp'ed: their bytes carry time stamps.
# 4. One line per run: OK, DIFF (which files, the first differing probe row and column, which
#    datasets; details in $FSI_CMP_DIR/diff-<old>-<new>/<run>.*) or FAIL (the exit status of the
#    side(s) that failed and the log). Exit status 0 only if every run is identical, 1 if any
#    differs or failed, 2 for a usage or build error.
set -euo pipefail
export LC_ALL=C

# --- one run (the script calls itself: `compare_runs.sh __run RUNDIR SRC BIN TIMEOUT`) -------
if [ "${1:-}" = "__run" ]; then
  rundir=$2 src=$3 bin=$4 tmo=$5
  rm -rf "$rundir/out" "$rundir/rc" "$rundir/wall" "$rundir/log"
  mapfile -d '' args <"$rundir/args"
  t0=$(date +%s.%N)
  set +e
  (cd "$src" && exec timeout --kill-after=30 "$tmo" "$bin" "${args[@]}") >"$rundir/log" 2>&1
  rc=$?
  set -e
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f\n", b - a }' >"$rundir/wall"
  echo "$rc" >"$rundir/rc.tmp" && mv "$rundir/rc.tmp" "$rundir/rc" # rc: the completion marker
  printf '  ran %-8s %-44s exit %d, %6.1f s\n' "$(basename "$(dirname "$rundir")" | cut -c6-13)" \
    "$(basename "$rundir")" "$rc" "$(cat "$rundir/wall")" >&2
  exit 0
fi

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; }
die() { echo "compare_runs: error: $*" >&2; exit 2; }

all=0 only="" jobs=2 tmo=1800 all_snaps=0 rebuild=0 manifest_from="" list=0 exact=0
pos=()
while [ $# -gt 0 ]; do
  case "$1" in
    --all) all=1 ;;
    --only) only=${2:?--only needs a value}; shift ;;
    -j) jobs=${2:?-j needs a value}; shift ;;
    -j[0-9]*) jobs=${1#-j} ;;
    --timeout) tmo=${2:?--timeout needs a value}; shift ;;
    --all-snapshots) all_snaps=1 ;;
    --rebuild) rebuild=1 ;;
    --manifest-from) manifest_from=${2:?--manifest-from needs a value}; shift ;;
    --list) list=1 ;;
    --exact) exact=1 ;;
    -h|--help) usage; exit 0 ;;
    -*) die "unknown option '$1' (--help)" ;;
    *) pos+=("$1") ;;
  esac
  shift
done
[ ${#pos[@]} -eq 2 ] || { usage >&2; exit 2; }
[[ $jobs =~ ^[1-9][0-9]*$ ]] || die "-j needs a positive integer"
for tool in git cmake h5diff h5dump flock timeout python3; do
  command -v $tool >/dev/null || die "$tool not found (hdf5-tools has h5diff and h5dump)"
done

self=$(readlink -f "$0")
repo=$(git -C "$(dirname "$self")" rev-parse --show-toplevel) || die "not inside a git repository"
cmp=${FSI_CMP_DIR:-/work/cmp}
mkdir -p "$cmp"
cmp=$(cd "$cmp" && pwd)
case "$cmp/" in "$repo"/*) die "FSI_CMP_DIR ($cmp) is inside the repository $repo" ;; esac
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

resolve() { # ref -> full sha (or WORKTREE)
  if [ "$1" = WORKTREE ]; then echo WORKTREE; return; fi
  git -C "$repo" rev-parse --verify --quiet "$1^{commit}" || die "'$1' is not a commit of $repo"
}
old=$(resolve "${pos[0]}")
new=$(resolve "${pos[1]}")
[ "$old" != WORKTREE ] || die "OLD must be a commit (only NEW may be WORKTREE)"
short() { [ "$1" = WORKTREE ] && echo WORKTREE || echo "${1:0:12}"; }

exec 9>"$cmp/.lock"
if ! flock -n 9; then
  echo "compare_runs: waiting for another compare_runs.sh on $cmp" >&2
  flock 9
fi

if [ $rebuild = 1 ]; then
  for s in "$old" "$new"; do
    [[ $s =~ ^[0-9a-f]{40}$ || $s = WORKTREE ]] || die "bad sha '$s'"
    rm -rf "${cmp:?}/src-$s" "${cmp:?}/build-$s" "${cmp:?}/runs-$s" "${cmp:?}/runs-$s-rerun"
  done
fi

# --- sources and builds ---------------------------------------------------------------------
prepare_src() { # sha -> $cmp/src-<sha>, complete (marker .cmp-src)
  local s=$1 src=$cmp/src-$1
  if [ "$s" = WORKTREE ]; then
    # a copy (mtimes kept: the build stays incremental) of what `git status` would show
    rm -rf "$src" && mkdir -p "$src"
    (cd "$repo" && git ls-files -z --cached --others --exclude-standard |
       while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done |
       tar --null -T - -cf -) | tar -xf - -C "$src"
  elif [ ! -f "$src/.cmp-src" ]; then
    rm -rf "$src" && mkdir -p "$src"
    git -C "$repo" archive --format=tar "$s" | tar -xf - -C "$src"
    echo "$s" >"$src/.cmp-src"
  fi
}
configure() { # sha: configure build-<sha> (no build); log in build-<sha>/cmp-build.log
  local s=$1 b=$cmp/build-$1
  mkdir -p "$b"
  [ -f "$b/CMakeCache.txt" ] && [ -f "$b/.cmp-configured" ] && return 0
  if ! cmake -S "$cmp/src-$s" -B "$b" -DCMAKE_BUILD_TYPE=Release -DFSI_BUILD_TESTS=ON \
       >"$b/cmp-build.log" 2>&1; then
    tail -20 "$b/cmp-build.log" >&2
    die "configuring $(short "$s") failed (log $b/cmp-build.log)"
  fi
  touch "$b/.cmp-configured"
}
build() { # sha: build-<sha>/sphfsi (marker .cmp-built); prints the build's wall time or "cached"
  local s=$1 b=$cmp/build-$1
  prepare_src "$s"
  if [ "$s" != WORKTREE ] && [ -f "$b/.cmp-built" ] && [ -x "$b/sphfsi" ]; then
    echo cached; return 0
  fi
  local t0=$SECONDS
  [ "$s" = WORKTREE ] && rm -f "$b/.cmp-configured"
  configure "$s"
  if ! cmake --build "$b" --target sphfsi -j"$jobs" >>"$b/cmp-build.log" 2>&1; then
    tail -20 "$b/cmp-build.log" >&2
    die "building $(short "$s") failed (log $b/cmp-build.log)"
  fi
  { "$b/sphfsi" --version; cmake -LA -N "$b" 2>/dev/null | grep -E '^CMAKE_C_COMPILER:|^CMAKE_BUILD_TYPE:'; } \
    >"$b/.cmp-built"
  echo "$((SECONDS - t0)) s"
}

echo "compare_runs: OLD $(short "$old") ($(git -C "$repo" log -1 --format=%s "$old" | cut -c1-60))"
if [ "$new" = WORKTREE ]; then
  echo "compare_runs: NEW WORKTREE ($repo, uncommitted changes included)"
else
  echo "compare_runs: NEW $(short "$new") ($(git -C "$repo" log -1 --format=%s "$new" | cut -c1-60))"
fi
echo "compare_runs: scratch folder $cmp"

# NEW first: its manifest is the run list
t_new_build=$(build "$new")
mf_sha=$new
if [ -n "$manifest_from" ]; then
  mf_sha=$(resolve "$manifest_from")
  [ "$mf_sha" = "$new" ] || { prepare_src "$mf_sha"; configure "$mf_sha"; }
elif [ ! -f "$cmp/build-$new/tests/case_runs.tsv" ]; then
  head=$(git -C "$repo" rev-parse HEAD)
  echo "compare_runs: NEW $(short "$new") writes no run manifest (it predates it); using HEAD $(short "$head")'s"
  mf_sha=$head
  prepare_src "$mf_sha"
  configure "$mf_sha"
fi
manifest=$cmp/build-$mf_sha/tests/case_runs.tsv
[ -f "$manifest" ] || die "no run manifest $manifest (does $(short "$mf_sha")'s tests/CMakeLists.txt write one?)"
echo "compare_runs: run manifest $manifest"

# --- the runs: manifest rows, one per distinct (deck, sets) ---------------------------------
declare -A key_idx=()
names=() decks=() setss=() labelss=() alsos=() keeps=()
while IFS= read -r line || [ -n "$line" ]; do
  case "$line" in '#'*|'') continue ;; esac
  IFS=$'\t' read -r -a f <<<"$line"
  [ ${#f[@]} -ge 4 ] || die "malformed manifest line: $line"
  name=${f[0]} labels=${f[2]} deck=${f[3]}
  sets=("${f[@]:4}")
  key=$deck$'\t'$(IFS=$'\t'; echo "${sets[*]}")
  keep=1
  case ",$labels," in *,long,*|*,slow,*) keep=0 ;; esac
  if [ -n "${key_idx[$key]+x}" ]; then
    i=${key_idx[$key]}
    if [ $keep = 1 ] && [ "${keeps[$i]}" = 0 ]; then # named after a test of the default tier
      alsos[$i]=" ${names[$i]}${alsos[$i]}"
      names[$i]=$name labelss[$i]=$labels keeps[$i]=1
    else
      alsos[$i]+=" $name"
    fi
    continue
  fi
  i=${#names[@]}
  key_idx[$key]=$i
  names+=("$name") decks+=("$deck") labelss+=("$labels") alsos+=("") keeps+=("$keep")
  setss+=("$(IFS=$'\t'; echo "${sets[*]}")")
done <"$manifest"

sel=() skipped=()
for i in "${!names[@]}"; do
  if [ -n "$only" ] && ! [[ ${names[$i]} =~ $only ]]; then continue; fi
  if [ $all = 1 ] || [ "${keeps[$i]}" = 1 ]; then sel+=("$i"); else skipped+=("${names[$i]}"); fi
done
[ ${#sel[@]} -gt 0 ] || die "no run selected"

run_args() { # index -> NUL-separated argv of sphfsi into stdout, OUT=$2
  local i=$1 out=$2 s
  printf '%s\0' run "${decks[$i]}" --out "$out" --quiet
  if [ -n "${setss[$i]}" ]; then
    IFS=$'\t' read -r -a s <<<"${setss[$i]}"
    for x in "${s[@]}"; do printf '%s\0' --set "$x"; done
  fi
  if [ $exact = 0 ] && [ "${finals[$i]}" = 1 ]; then
    printf '%s\0' --set output.snapshot_interval=1e9
  fi
}

snapshot_interval() { # index -> the run's snapshot interval as written (sets, else NEW's deck)
  local i=$1 v="" x s
  if [ -n "${setss[$i]}" ]; then
    IFS=$'\t' read -r -a s <<<"${setss[$i]}"
    for x in "${s[@]}"; do
      case "$x" in output.snapshot_interval=*) v=${x#output.snapshot_interval=} ;; esac
    done
  fi
  if [ -z "$v" ] && [ -f "$cmp/src-$new/${decks[$i]}" ]; then
    v=$(awk '/^[^ #]/ { out = ($0 ~ /^output:/) } out && /^ +snapshot_interval:/ { print $2; exit }' \
          "$cmp/src-$new/${decks[$i]}")
  fi
  echo "${v:-default}"
}
finals=()
n_final=0
for i in "${sel[@]}"; do
  finals[$i]=0
  if awk -v v="$(snapshot_interval "$i")" 'BEGIN { exit !(v ~ /^[-+0-9.eE]+$/ && v + 0 == 0) }'; then
    finals[$i]=1
    n_final=$((n_final + 1))
  fi
done

if [ $list = 1 ]; then
  for i in "${sel[@]}"; do
    printf '%s%s\n   ' "${names[$i]}" "${alsos[$i]:+ (also:${alsos[$i]})}"
    run_args "$i" OUT | xargs -0 printf ' %q'
    echo
  done
  echo "${#sel[@]} runs; skipped (long/slow, --all runs them): ${#skipped[@]}"
  exit 0
fi

# decks of the NEW tree that no selected run runs (a new deck without a test or capped run)
srcnew=$cmp/src-$new
uncovered=()
declare -A ran_deck=()
for i in "${sel[@]}"; do ran_deck[${decks[$i]}]=1; done
if [ -z "$only" ]; then
  while IFS= read -r d; do
    [ -n "${ran_deck[$d]+x}" ] || uncovered+=("$d")
  done < <(cd "$srcnew" && find cases bench -name '*.yml' 2>/dev/null | sort)
fi

t_old_build=$(build "$old")
echo "compare_runs: build OLD: $t_old_build, NEW: $t_new_build"

newruns=$cmp/runs-$new
[ "$old" = "$new" ] && newruns=$cmp/runs-$new-rerun # determinism: NEW's side run again
if [ "$new" = WORKTREE ] || [ "$old" = "$new" ]; then rm -rf "$newruns"; fi
[ "$old" != "$new" ] || echo "compare_runs: OLD = NEW: NEW's runs are run again into $newruns"
oldruns=$cmp/runs-$old

run_side() { # sha runroot label -> runs what is not cached; prints "ran N cached M, elapsed S"
  local s=$1 root=$2 label=$3 i rd n_run=0 n_cached=0 t0=$SECONDS
  local jobsfile
  jobsfile=$(mktemp)
  mkdir -p "$root"
  for i in "${sel[@]}"; do
    rd=$root/${names[$i]}
    mkdir -p "$rd"
    run_args "$i" "$rd/out" >"$rd/args.new"
    if [ -f "$rd/rc" ] && [ "$(cat "$rd/rc")" = 0 ] && [ -f "$rd/args" ] && cmp -s "$rd/args" "$rd/args.new"; then
      rm -f "$rd/args.new"
      n_cached=$((n_cached + 1))
      continue
    fi
    mv "$rd/args.new" "$rd/args"
    rm -f "$rd/rc"
    printf '%s\0%s\0%s\0%s\0' "$rd" "$cmp/src-$s" "$cmp/build-$s/sphfsi" "$tmo" >>"$jobsfile"
    n_run=$((n_run + 1))
  done
  echo "compare_runs: $label: $n_run runs to do, $n_cached cached" >&2
  if [ $n_run -gt 0 ]; then
    xargs -0 -n 4 -P "$jobs" "$self" __run <"$jobsfile" || true
  fi
  rm -f "$jobsfile"
  local sum
  sum=$(for i in "${sel[@]}"; do cat "$root/${names[$i]}/wall" 2>/dev/null || echo 0; done |
        awk '{ s += $1 } END { printf "%.0f", s }')
  echo "$label: $n_run run, $n_cached cached, $((SECONDS - t0)) s elapsed (-j$jobs); the runs' own wall times sum to $sum s"
}
summ_old=$(run_side "$old" "$oldruns" OLD)
summ_new=$(run_side "$new" "$newruns" NEW)

# --- comparison -----------------------------------------------------------------------------
diffdir=$cmp/diff-$(short "$old")-$(short "$new")
rm -rf "$diffdir" && mkdir -p "$diffdir"

csv_detail() { # a b -> "line L, column C: x vs y" of the first difference
  python3 - "$1" "$2" <<'EOF'
import sys
a = open(sys.argv[1]).read().split("\n")
b = open(sys.argv[2]).read().split("\n")
head = a[0].split(",")
for k in range(max(len(a), len(b))):
    x = a[k] if k < len(a) else None
    y = b[k] if k < len(b) else None
    if x != y:
        if x is None or y is None:
            print("line %d: only in %s" % (k + 1, "NEW" if x is None else "OLD"))
            break
        xs, ys = x.split(","), y.split(",")
        for c in range(max(len(xs), len(ys))):
            u = xs[c] if c < len(xs) else ""
            v = ys[c] if c < len(ys) else ""
            if u != v:
                col = head[c] if c < len(head) else str(c)
                print("line %d, column %s: %s vs %s" % (k + 1, col, u, v))
                break
        break
EOF
}

h5diff_objects() { # h5diff -v output -> the objects that differ or are in one file only (<= 6)
  awk '/^(dataset|attribute|group) *: </ { obj = $0; sub(/^[a-z]+ *: </, "", obj); sub(/> and <.*$/, "", obj) }
       /^[0-9]+ differences? found$/ && $1 != "0" { print obj }
       /^    x      x  / { next }
       /^           x  / { print $2 " (only in NEW)" }
       /^    x  +\// && !/^    x      x/ { print $2 " (only in OLD)" }' "$1" | awk '!seen[$0]++' | head -6 |
    tr '\n' ',' | sed 's/,$//; s/,/, /g'
}

n_ok=0 n_diff=0 n_fail=0
report=()
for i in "${sel[@]}"; do
  name=${names[$i]}
  o=$oldruns/$name n=$newruns/$name
  rco=$(cat "$o/rc" 2>/dev/null || echo "none")
  rcn=$(cat "$n/rc" 2>/dev/null || echo "none")
  if [ "$rco" != 0 ] || [ "$rcn" != 0 ]; then
    msg=""
    [ "$rco" != 0 ] && msg+="OLD exit $rco (log $o/log) "
    [ "$rcn" != 0 ] && msg+="NEW exit $rcn (log $n/log)"
    printf 'FAIL  %s: %s\n' "$name" "${msg% }"
    n_fail=$((n_fail + 1))
    continue
  fi
  if [ ! -d "$o/out" ] || [ ! -d "$n/out" ]; then
    printf 'FAIL  %s: %s\n' "$name" "exit 0 but no output folder (OLD $o/out, NEW $n/out)"
    n_fail=$((n_fail + 1))
    continue
  fi
  what=()
  lo=$(cd "$o/out" && find . \( -type f -o -type l \) -printf '%P\n' | sort)
  ln=$(cd "$n/out" && find . \( -type f -o -type l \) -printf '%P\n' | sort)
  if [ "$lo" != "$ln" ]; then
    only_o=$(comm -23 <(echo "$lo") <(echo "$ln") | tr '\n' ' ' | sed 's/ $//')
    only_n=$(comm -13 <(echo "$lo") <(echo "$ln") | tr '\n' ' ' | sed 's/ $//')
    what+=("files:${only_o:+ only in OLD: $only_o}${only_n:+ only in NEW: $only_n}")
  fi
  common=$(comm -12 <(echo "$lo") <(echo "$ln"))
  while IFS= read -r f; do
    case "$f" in
      probes/*.csv)
        if ! cmp -s "$o/out/$f" "$n/out/$f"; then
          what+=("$f ($(csv_detail "$o/out/$f" "$n/out/$f"))")
        fi ;;
      deck.resolved.yml|*.xdmf)
        if ! cmp -s "$o/out/$f" "$n/out/$f"; then
          diff "$o/out/$f" "$n/out/$f" >"$diffdir/$name.$(basename "$f").diff" || true
          what+=("$f (diff in $diffdir/$name.$(basename "$f").diff)")
        fi ;;
    esac
  done <<<"$common"
  snaps=$(echo "$common" | grep -E '^snapshots/.*\.h5$' | sort -V || true)
  [ $all_snaps = 1 ] || snaps=$(echo "$snaps" | tail -n 1)
  while IFS= read -r f; do
    [ -n "$f" ] || continue
    set +e
    h5diff -q "$o/out/$f" "$n/out/$f" >/dev/null 2>&1
    st=$?
    set -e
    tag=$(basename "$f" .h5)
    if [ $st = 1 ]; then
      h5diff -v "$o/out/$f" "$n/out/$f" >"$diffdir/$name.$tag.h5diff" 2>&1 || true
      objs=$(h5diff_objects "$diffdir/$name.$tag.h5diff")
      [ -n "$objs" ] || objs="objects in one file only (see h5diff -v)"
      what+=("$f: ${objs% } (h5diff -v in $diffdir/$name.$tag.h5diff)")
    elif [ $st != 0 ]; then
      what+=("$f: h5diff error (status $st)")
    fi
    if ! diff <(h5dump -H "$o/out/$f" 2>&1 | tail -n +2) <(h5dump -H "$n/out/$f" 2>&1 | tail -n +2) \
         >"$diffdir/$name.$tag.header.diff"; then
      what+=("$f: header (types, shapes, attributes: $diffdir/$name.$tag.header.diff)")
    else
      rm -f "$diffdir/$name.$tag.header.diff"
    fi
  done <<<"$snaps"
  if [ ${#what[@]} -eq 0 ]; then
    printf 'OK    %s%s\n' "$name" "${alsos[$i]:+ (also:${alsos[$i]})}"
    n_ok=$((n_ok + 1))
  else
    printf 'DIFF  %s: %s\n' "$name" "$(IFS=';'; echo "${what[*]}" | sed 's/;/; /g')"
    n_diff=$((n_diff + 1))
  fi
done

echo "---"
echo "$summ_old"
echo "$summ_new"
if [ ${#skipped[@]} -gt 0 ]; then
  echo "skipped (labelled long or slow; --all runs them): ${#skipped[@]}: ${skipped[*]}"
fi
if [ ${#uncovered[@]} -gt 0 ]; then
  echo "not run (no selected run uses these decks of NEW): ${uncovered[*]}"
fi
if [ $exact = 1 ]; then
  echo "--exact: $n_final runs write no snapshot (probes and resolved deck compared only)"
else
  echo "final snapshot added (output.snapshot_interval=1e9) to the $n_final runs that write none (--exact: not)"
fi
echo "compare_runs: $(short "$old") vs $(short "$new"): ${#sel[@]} runs: $n_ok OK, $n_diff DIFF, $n_fail FAIL"
rmdir "$diffdir" 2>/dev/null || true
[ $n_diff = 0 ] && [ $n_fail = 0 ]

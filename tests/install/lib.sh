# Shared by install_test.sh and package_test.sh (sourced): checks, hiding the trees, and the runs
# an installed tree must do. Needs tests/netns-run's private mount namespace.
# shellcheck shell=bash

passed=0; failed=0
check() {  # check NAME COMMAND...: passes when COMMAND succeeds
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
finish() { echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; }

# hide_trees DIR...: mounts an empty tmpfs over each DIR, in this mount namespace only, so the
# installed programs cannot read anything of the source or build tree from here on.
hide_trees() {
  if [ "${UPWASH_NETNS:-}" != 1 ]; then
    echo "run this through tests/netns-run (it hides the trees by mounts in a private namespace)" >&2
    exit 2
  fi
  local dir
  for dir in "$@"; do
    if [ -d "$dir" ] && [ -n "$(ls -A "$dir")" ]; then mount -t tmpfs -o size=1m,mode=0755 upwash-hidden "$dir"; fi
  done
  for dir in "$@"; do check "$dir is hidden" test -z "$(ls -A "$dir" 2>/dev/null)"; done
}

# no_tree_paths ROOT TREE...: no file under ROOT names any TREE (no path baked in at build time).
# Of a program, only its constants (.rodata) count: debug information names the sources anyway.
no_tree_paths() {
  local root="$1" f tree patterns=(); shift
  for tree in "$@"; do patterns+=(-e "$tree/"); done
  while IFS= read -r -d '' f; do
    if [ "$(head -c 4 "$f" | tail -c 3)" = ELF ]; then readelf -p .rodata "$f" 2> /dev/null; else cat "$f"; fi |
      grep -F "${patterns[@]}" > /dev/null && { echo "names the source or build tree: $f"; return 1; }
  done < <(find "$root" -type f -print0)
  return 0
}

# has_files ROOT PATH...: every PATH exists under ROOT.
has_files() {
  local root="$1" f; shift
  for f in "$@"; do [ -e "$root/$f" ] || { echo "missing: $root/$f"; return 1; }; done
}

# installed_files PROGRAM...: the paths (relative to the prefix) an installation must hold.
installed_files() {
  local p
  for p in "$@"; do echo "bin/$p"; done
  echo share/upwash/scenarios/paper-3uav.yaml share/upwash/scenarios/paper-single.yaml \
    share/upwash/dds/fastdds-loopback.xml share/upwash/dds/cyclonedds-loopback.xml \
    share/upwash/plots/plot_run.py share/upwash/plots/plot_figures.py
}

# run_installed PREFIX VENDOR DOMAIN WORK PROGRAM...: from PREFIX, with the trees hidden and a PATH
# that holds only PREFIX/bin and the system: every program's --version; upwash-lab sim on the
# paper scenario (figure drawn from the installed plot scripts); upwash-lab montecarlo on its
# default scenario (the installed paper-3uav.yaml); upwash-launch on a 3 s paper scenario, with
# the installed loopback profile, equal to upwash-lab sim's run of it. compare_runs.py must be in WORK.
run_installed() {
  local prefix="$1" vendor="$2" domain="$3" work="$4" p; shift 4
  local share="$prefix/share/upwash"
  cd "$work" || return 1
  for p in "$@"; do
    check "$p --version" bash -c "'$prefix/bin/$p' --version | head -1 | grep -qx '$p [0-9.]*'"
  done
  check "$vendor programs" bash -c "'$prefix/bin/upwash-launch' --version | grep -q '^DDS vendor: $vendor '"
  PATH="$prefix/bin:/usr/bin:/bin" upwash-lab sim --scenario "$share/scenarios/paper-3uav.yaml" --out "$work/lab" \
    > "$work/lab.stdout" 2> "$work/lab.stderr"
  check "upwash-lab sim of the paper scenario exits 0" test $? -eq 0
  check "paper scenario: both followers converge" /usr/bin/python3 -c "
import json; f=json.load(open('$work/lab/summary.json'))['followers']
assert len(f)==2 and all(v['converged'] for v in f.values()), f"
  check "figure drawn by the installed plot script" test -s "$work/lab/trajectories.png"
  PATH="$prefix/bin:/usr/bin:/bin" upwash-lab montecarlo --runs 2 --json > "$work/mc.json" 2> "$work/mc.stderr"
  check "upwash-lab montecarlo on the installed default scenario exits 0" test $? -eq 0
  check "montecarlo: 2 runs of the paper scenario" /usr/bin/python3 -c "
import json; j=json.load(open('$work/mc.json')); assert j['scenario']=='paper-3uav' and j['runs']==2, j"
  sed -e 's/^duration_s: .*/duration_s: 3/' "$share/scenarios/paper-3uav.yaml" > "$work/short.yaml"
  PATH="$prefix/bin:/usr/bin:/bin" upwash-lab sim --scenario "$work/short.yaml" --out "$work/lab-short" --no-plot > /dev/null
  PATH="$prefix/bin:/usr/bin:/bin" upwash-launch --scenario "$work/short.yaml" --out "$work/run" --domain "$domain" \
    > "$work/run.stdout" 2> "$work/run.stderr"
  local rc=$?
  check "upwash-launch exits 0" test "$rc" -eq 0
  [ "$rc" -eq 0 ] || cat "$work/run.stderr" "$work"/run/logs/*.log 2>/dev/null | tail -20
  check "upwash-launch: byte-identical to the in-process run" /usr/bin/python3 "$work/compare_runs.py" "$work/lab-short" "$work/run"
  check "upwash-launch: 8 processes, all exit 0" /usr/bin/python3 -c "
import json; s=json.load(open('$work/run/summary.json')); p=s['processes']
assert s['vendor']=='$vendor' and len(p)==8 and all(x['exit_code']==0 for x in p), s"
}

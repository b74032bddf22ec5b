#!/usr/bin/env bash
# tests/corpus as a user meets it. Every bad scenario (tests/corpus/scenarios/*.yaml) is refused by
# `upwash-lab sim` with exit 1, one line on stderr and no run folder made; the line is the one the
# file's first line names: `# error: TEXT` (exactly "upwash-lab: FILE: TEXT") or `# error-prefix:
# TEXT` (its start, for messages that carry the machine's memory). Every bad points file
# (tests/corpus/points/NAME.csv) is refused by `upwash-lab wake --points` with exit 1, nothing on
# stdout and the line of NAME.error after "upwash-lab: ". Every bad tuned file
# (tests/corpus/tuned/*.yaml) is refused by `upwash-lab sim --tuned` as a scenario is; a file whose
# first line is `# accepted` is a fuzzing seed only.
# usage: corpus_test.sh UPWASH_LAB SOURCE_DIR
set -uo pipefail
lab="$1"; src="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
verdict() {  # verdict NAME PROBLEM: PROBLEM "" passes
  if [ -z "$2" ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $1: $2"; fi
}
# refused RC WANT MODE: why the refusal in $tmp/err is not the one wanted ("" if it is)
refused() {
  local got lines
  got="$(cat "$tmp/err")"; lines="$(wc -l < "$tmp/err")"
  if [ "$1" -ne 1 ]; then echo "exit $1, not 1 (stderr: $got)"
  elif [ "$lines" -ne 1 ]; then echo "$lines lines on stderr, not 1: $got"
  elif [ "$3" = exact ] && [ "$got" != "$2" ]; then echo "said '$got', not '$2'"
  elif [ "$3" = prefix ] && [ "${got#"$2"}" = "$got" ]; then echo "said '$got', which does not start '$2'"
  fi
}

# refuse_each FOLDER SIM_ARGS...: each FOLDER/*.yaml as FILE in `upwash-lab sim SIM_ARGS... FILE`
refuse_each() {
  local folder="$1" f first mode want rc problem; shift
  cd "$folder" || exit 1
  for f in *.yaml; do
    first="$(head -n 1 "$f")"
    case "$first" in
      "# error: "*) mode=exact; want="upwash-lab: $f: ${first#"# error: "}" ;;
      "# error-prefix: "*) mode=prefix; want="upwash-lab: $f: ${first#"# error-prefix: "}" ;;
      "# accepted"*) continue ;;
      *) verdict "$f" "its first line names no error"; continue ;;
    esac
    "$lab" sim "$@" "$f" --out "$tmp/run" --no-plot > /dev/null 2> "$tmp/err"; rc=$?
    problem="$(refused "$rc" "$want" "$mode")"
    [ -z "$problem" ] && [ -e "$tmp/run" ] && problem="refused, but made the run folder"
    verdict "$f" "$problem"
    rm -rf "$tmp/run"
  done
}
refuse_each "$src/tests/corpus/scenarios" --scenario
sed 's/^duration_s: .*/duration_s: 0.01/' "$src/deploy/scenarios/paper-3uav.yaml" > "$tmp/short.yaml"
refuse_each "$src/tests/corpus/tuned" --scenario "$tmp/short.yaml" --tuned

cd "$src/tests/corpus/points" || exit 1
for f in *.csv; do
  want="upwash-lab: $(cat "${f%.csv}.error")"
  "$lab" wake --points "$f" > "$tmp/out" 2> "$tmp/err"; rc=$?
  problem="$(refused "$rc" "$want" exact)"
  [ -z "$problem" ] && [ -s "$tmp/out" ] && problem="refused, but wrote to stdout: $(head -c 200 "$tmp/out")"
  verdict "$f" "$problem"
done

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]

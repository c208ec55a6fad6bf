#!/usr/bin/env bash
# The figures of docs/reliability.md, measured live with the built binary
# (build/limbmpc; run scripts/test.sh or scripts/reproduce.sh first):
#  1. every broken config of tests/experiment/invalid_configs/ is refused
#     (exit 2, file:line:col, nothing written);
#  2. a sweep killed with SIGKILL mid-run, then resumed, ends with the same
#     summary.csv as an uninterrupted run, rerunning only what was unfinished;
#  3. two processes started at once on one run folder share its trials and
#     run none twice;
#  4. a trial that crashes is a row with its error; the others finish; exit 1.
# Writes results/reliability/reliability.md; exits 1 if any check fails.
#   scripts/reliability.sh [BUILD_DIR]
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin=${1:-build}/limbmpc
[ -x "$bin" ] || { echo "no $bin: build first (scripts/test.sh)" >&2; exit 2; }
out=results/reliability
mkdir -p "$out"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
report=$T/reliability.md
failed=0
check() {  # description, then a command that must succeed
  local what=$1; shift
  if "$@"; then echo "- ok: $what" >> "$report"; else echo "- **FAILED**: $what" >> "$report"; failed=1; fi
}
ran() { grep -cE '\] [^ :]+: (success|failed|CRASHED)' "$1" || true; }

{
  echo "# Reliability checks"
  echo
  echo "\`scripts/reliability.sh\` with \`limbmpc $("$bin" --version)\`, $(date -u +%Y-%m-%dT%H:%M:%SZ), $(nproc) cores."
  echo
} > "$report"

# 1. Broken configs.
n=0; refused=0
for f in tests/experiment/invalid_configs/*.yaml; do
  n=$((n + 1))
  expect=$(sed -n 's/^# expect: //p' "$f" | head -1)
  out_dir="$T/bad-$n"  # its own: one accepted by mistake must not taint the rest
  err=$("$bin" run "$f" --out "$out_dir" 2>&1 >/dev/null); rc=$?
  if [ $rc -eq 2 ] && [ ! -e "$out_dir" ] && grep -qF -- "$expect" <<<"$err" && grep -qE "[^ ]+\.yaml:[0-9]+:[0-9]+: " <<<"$err"; then
    refused=$((refused + 1))
  else
    echo "  not refused as expected: $f (exit $rc): $err" >> "$report"
  fi
done
echo "## 1. Broken configs" >> "$report"; echo >> "$report"
check "$refused of $n broken configs refused with exit 2, file:line:col and the expected message, nothing written" test "$refused" -eq "$n"

# 2. SIGKILL mid-sweep, then --resume.
cfg=configs/smoke_sweep.yaml
"$bin" run "$cfg" --jobs 2 --out "$T/whole" > /dev/null 2>&1
"$bin" run "$cfg" --jobs 2 --out "$T/killed" > /dev/null 2>"$T/killed.log" &
pid=$!
# Kill as soon as the first trial is published: others are mid-run then.
for _ in $(seq 1 600); do
  [ "$(find "$T/killed/trials" -mindepth 1 -maxdepth 1 -type d ! -name '*.partial-*' 2>/dev/null | wc -l)" -ge 1 ] && break
  sleep 0.05
done
kill -KILL "$pid"; wait "$pid" 2>/dev/null
done_before=$(find "$T/killed/trials" -mindepth 1 -maxdepth 1 -type d ! -name '*.partial-*' | wc -l)
partial=$(find "$T/killed/trials" -mindepth 1 -maxdepth 1 -name '*.partial-*' | wc -l)
"$bin" run "$cfg" --jobs 2 --resume --out "$T/killed" > /dev/null 2>"$T/resume.log"; rc=$?
{ echo; echo "## 2. SIGKILL and resume"; echo; echo "configs/smoke_sweep.yaml (4 trials), killed with SIGKILL after its first trial was published:"
  echo "$done_before whole trial(s) and $partial unfinished scratch folder(s) left; the resume ran $(ran "$T/resume.log") trial(s) and exited $rc."; echo; } >> "$report"
check "the resume reran only the unfinished trials" test "$(ran "$T/resume.log")" -eq $((4 - done_before))
check "summary.csv after kill and resume equals the uninterrupted run's, byte for byte" cmp -s "$T/whole/summary.csv" "$T/killed/summary.csv"
check "no scratch folder is left" test "$(find "$T/killed/trials" -name '*.partial-*' | wc -l)" -eq 0

# 3. Two processes on one folder.
"$bin" run "$cfg" --jobs 1 --out "$T/shared" > /dev/null 2>"$T/p1.log" &
p1=$!
"$bin" run "$cfg" --jobs 1 --out "$T/shared" > /dev/null 2>"$T/p2.log" &
p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
{ echo; echo "## 3. Two processes on one run folder"; echo
  echo "Two \`limbmpc run --jobs 1\` started together on one folder: they ran $(ran "$T/p1.log") and $(ran "$T/p2.log") trials (exit $r1, $r2)."; echo; } >> "$report"
check "together they ran each of the 4 trials once" test $(($(ran "$T/p1.log") + $(ran "$T/p2.log"))) -eq 4
check "the shared folder's summary.csv equals a single process's" cmp -s "$T/whole/summary.csv" "$T/shared/summary.csv"

# 4. A crashing trial.
cat > "$T/crash.yaml" <<'YAML'
protocol: {hold_time: 1.0, settle_time: 0.5}
sweep:
  goals: [[0.26, -0.04]]
  variations:
    - name: pose
      options:
        - {name: ok}
        - {name: folded, set: {paddles: [{link: shank, distance: 0.198}, {link: thigh, distance: 0.2}]}}
YAML
"$bin" run "$T/crash.yaml" --out "$T/crash" > /dev/null 2>"$T/crash.log"; rc=$?
# The "crashed" cell of the folded trial's row, found by the header's names.
crashed=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "crashed") c = i; next }
                   $2 ~ /-folded$/ { print $c }' "$T/crash/summary.csv")
{ echo; echo "## 4. A crashing trial in a sweep"; echo
  echo "A sweep of two trials, one with its paddles listed shank first (a valid config the world refuses to build): exit $rc;"
  echo "its report.json: $(tr -d '\n ' < "$T/crash/report.json" | grep -o '"crashed":[0-9]*')."; echo; } >> "$report"
check "the run exits 1" test "$rc" -eq 1
check "the crashed trial is a row of summary.csv marked crashed, with its error" test "$crashed" = true
check "the other trial finished" test -f "$T/crash/trials/t0.26_s-0.04-ok/summary.json"

cp "$report" "$out/reliability.md"
cat "$out/reliability.md"
exit $failed

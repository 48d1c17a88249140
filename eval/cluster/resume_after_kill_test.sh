#!/usr/bin/env bash
# --resume after kill -9 (issue 15): a run killed midway, then resumed, gives the results of
# an uninterrupted run (metrics, not timings); the killed run left only whole records, plus
# a torn last line that the resume cuts off with a note.
#   resume_after_kill_test.sh LINESEG WORK
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
one_machine

"$LINESEG" "${EVAL_ARGS[@]}" --out "$WORK/killed" >/dev/null 2>&1 &
pid=$!
# Kill it once it has written 3 of its 12 records.
for _ in $(seq 1 600); do
  [ "$(records "$WORK/killed")" -ge 3 ] && break
  kill -0 "$pid" 2>/dev/null || fail "the run ended before it could be killed"
  sleep 0.1
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
n=$(records "$WORK/killed")
echo "killed with $n of 12 records written"
[ "$n" -ge 3 ] && [ "$n" -lt 12 ] || fail "expected the run killed midway, it has $n records"
[ ! -e "$WORK/killed/results.json" ] || fail "a killed run wrote results.json"
# What a kill inside the write would leave: a torn last line.
printf '{"schema":"lineseg.record/1","index":' >> "$WORK/killed/records.jsonl"

"$LINESEG" "${EVAL_ARGS[@]}" --resume --out "$WORK/killed" >/dev/null 2>"$WORK/resume.err"
cat "$WORK/resume.err"
grep -q "torn last record" "$WORK/resume.err" || fail "no note about the torn record"
grep -q "resumed: $n (frame, method) records kept, $((12 - n)) evaluated now" "$WORK/resume.err" ||
  fail "the resume did not keep the $n records"
[ "$(records "$WORK/killed")" -eq 12 ] || fail "expected 12 records after the resume"
same "$WORK/one" "$WORK/killed"
echo "PASS"

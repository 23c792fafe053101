#!/usr/bin/env bash
# The report's tests (ctest -L report; docs/report.md "Tests").
# Usage: report_test.sh CASE HAPTICBOARD SOURCE_DIR WORK_DIR
set -euo pipefail
case_name=$1
bin=$2
src=$3
work=$4/$1  # one folder a case: cases run at once under ctest -j
here="$src/tests/report"
data="$here/data"

fail() {
  echo "report_test $case_name: $*" >&2
  exit 1
}

# every figure and table file report.md names exists and is not empty; the
# HTML page needs no other file
check_files() {
  local dir=$1
  [ -s "$dir/report.md" ] || fail "no report.md in $dir"
  [ -s "$dir/report.html" ] || fail "no report.html in $dir"
  local n=0
  for f in $(grep -o '](figures/[^)]*)' "$dir/report.md" | sed 's/^](//; s/)$//'); do
    [ -s "$dir/$f" ] || fail "$f named in report.md is missing or empty"
    n=$((n + 1))
  done
  [ "$n" -ge "${2:-1}" ] || fail "report.md names $n figures, expected at least ${2:-1}"
  local t
  t=$(grep -c '^\*\*.*\*\*$' "$dir/report.md" || true)
  [ "$t" -ge "${3:-1}" ] || fail "report.md has $t tables, expected at least ${3:-1}"
  grep -q 'src="figures/' "$dir/report.html" && fail "report.html refers to a figure file"
  [ "$(grep -c 'src="data:image/png;base64,' "$dir/report.html")" -eq "$n" ] ||
    fail "report.html does not inline the $n figures"
  for f in "$dir"/tables/*.csv; do [ -s "$f" ] || fail "$f is empty"; done
}

study() {
  local design=$1 subjects=$2 dir="$work/study_$1"
  if [ ! -s "$dir/trials.csv" ]; then
    rm -rf "$dir"
    "$bin" experiment --design "$design" --subjects "$subjects" --seed 1 --out "$dir" --jobs 2 >/dev/null 2>&1
  fi
  echo "$dir"
}

# the bytes of everything but the HTML page (which only inlines the PNGs)
digest() { (cd "$1" && find . -type f ! -name report.html | sort | xargs sha256sum); }

case_exp2() {
  local dir out
  dir=$(study exp2 6)
  out="$work/report_exp2"
  rm -rf "$out" "$out.again"
  "$bin" report "$dir" --out "$out"
  check_files "$out" 8 12
  grep -q 'Table 3.1' "$out/report.md" || fail "no thesis Table 3.1 layout"
  Rscript --vanilla "$here/check_report.R" afex "$dir" "$out"
  "$bin" report "$dir" --out "$out.again" 2>/dev/null
  [ "$(digest "$out")" = "$(digest "$out.again")" ] || fail "two reports of one study differ"
  # the thesis's unit: 6 subjects x 5 trials are 30 cases, so the error df
  # is 29 times the df (6 - 1 = 5 times with trials averaged)
  rm -rf "$out.trials"
  "$bin" report "$dir" --cases trial --out "$out.trials" 2>/dev/null
  grep -q 'each subject x trial number a case (30 cases' "$out.trials/report.md" ||
    fail "the report does not say its cases"
  Rscript --vanilla "$here/check_report.R" afex-trials "$dir" "$out.trials"
  python3 - "$out/tables/anova.csv" "$out.trials/tables/anova.csv" <<'PY'
import csv, sys
for path, n in ((sys.argv[1], 6), (sys.argv[2], 30)):
    rows = [r for r in csv.DictReader(open(path)) if r["measure"] == "completion_time_s"]
    for r in rows:
        ratio = float(r["df_error"]) / float(r["df"])
        if int(r["n"]) != n or abs(ratio - (n - 1)) > 1e-9:
            sys.exit(f"{path}: n {r['n']}, error df / df {ratio}; want {n} and {n - 1}")
PY
}

case_exp1() {
  local dir out
  dir=$(study exp1 3)
  out="$work/report_exp1"
  rm -rf "$out"
  "$bin" report "$dir" --out "$out"
  check_files "$out" 4 4
  grep -q 'paired t-tests' "$out/report.md" || fail "exp1 report without paired t-tests"
  Rscript --vanilla "$here/check_report.R" ttest "$dir" "$out"
}

# Field, Miles and Field (2012), Discovering Statistics Using R, §13.4: the
# bushtucker trial, 8 participants x 4 foods; printed: F(3, 21) = 3.79,
# p = .026; Mauchly W = 0.136, p = .047; Huynh-Feldt epsilon .666, corrected
# F(2.00, 13.98), p = .048
case_textbook() {
  local out="$work/report_textbook"
  rm -rf "$out"
  "$bin" report "$data/bushtucker.csv" --out "$out" --no-outliers 2>/dev/null
  local row
  row=$(grep '^retch,FALSE,' "$out/tables/anova.csv") || fail "no retch row"
  python3 - "$row" <<'PY'
import sys
f = sys.argv[1].split(",")
got = dict(n=float(f[2]), df=float(f[3]), df_error=float(f[4]), F=float(f[5]), p=float(f[6]),
           w=float(f[8]), w_p=float(f[9]), eps=float(f[10]))
want = dict(n=(8, 0), df=(2.00, 0.005), df_error=(13.98, 0.005), F=(3.79, 0.005), p=(0.048, 0.0005),
            w=(0.136, 0.0005), w_p=(0.047, 0.0005), eps=(0.666, 0.0005))
for k, (v, tol) in want.items():
    if abs(got[k] - v) > tol:
        sys.exit(f"textbook: {k} is {got[k]}, the book prints {v}")
assert f[11] == "TRUE", "Huynh-Feldt correction not applied"
PY
  grep -q '| retch | 1.997 | 13.981 | 3.794 | .048 |' "$out/report.md" || fail "report.md's row differs"
}

# by hand (data/outliers.csv): EC's hinges 11.5 and 15.5 put the fence at
# 27.5, so 100 goes; RE's 20.5 and 24.5 put the low fence at 8.5, so -50
# goes; VHC's 18.5 sits on its fence (6.5 + 3 x 4) and stays. The grand mean
# of the 22 others is 298.5 / 22.
case_outliers() {
  local out="$work/report_outliers"
  rm -rf "$out"
  # a run's log of 2 s: the force figure's columns, S1 then S2 then S3 on x
  python3 -c "
print('t,f_hip_x,f_hip_z,role_x,role_z')
for k in range(2000): print(f'{k / 1000},{k % 7 / 7},{-k % 5 / 5},{1 + k // 700},1')" >"$work/log.csv"
  "$bin" report "$data/outliers.csv" --log "$work/log.csv" --out "$out" 2>/dev/null
  check_files "$out" 2 3
  [ -s "$out/figures/force_and_role_state.png" ] || fail "no force and role state figure"
  python3 - "$out/tables/outliers.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
got = sorted((r["condition"], r["subject"], float(r["value"]), float(r["replacement"])) for r in rows)
want = [("EC", "8", 100.0, 298.5 / 22), ("RE", "8", -50.0, 298.5 / 22)]
if len(got) != 2 or any(g[:3] != w[:3] or abs(g[3] - w[3]) > 1e-9 for g, w in zip(got, want)):
    sys.exit(f"outliers: {got}, by hand {want}")
PY
  grep -q 'The outlier rule replaced 2 of 24 values' "$out/report.md" || fail "count not reported"
}

# by hand (data/exchanges.csv, 3 subjects x EC, RE, VHC x 2 evaluation
# trials, and one RE practice trial of 100 takeovers and 9 N that must not
# count; EC's 5 of everything must not count in the places either). RE
# took: outside sum(s + t) = 21, at an entrance sum(t) = 9, in a pit 1;
# handed: outside 6 x 1, at an entrance sum(s) x 2 = 12, at an exit 6 x 2.
# VHC took outside sum(2 s) x 2 = 24, handed outside sum(t) x 3 = 9. Share:
# RE (0.1 + 0.2 + 0.3) / 3 and (0.4 + 0.5 + 0.6) / 3; VHC 0.3 and
# (0 + 0.3 + 0.6) / 3. Largest forces: RE 4.5, 4.5, 3.9, 3.9, 4.0, 4.0 (4.0
# is not above 4 N): 2 of 6, mean 24.8 / 6; VHC 5, 5, 2, 2, 6, 1: 3 of 6.
# Pit clearances (the practice row's 0 and 9 faults must not count): EC 0.5,
# 2, 1, 3, 2.5, 0 with 1 fault: 2 within 1 u (1.0 is not), least 0, mean
# 9 / 6; RE 2, 2.5, 3, 2, 0.9, 2.6: 1, 0.9, 13 / 6; VHC 2, missing, 3, 3,
# 1.5, 2.5: 5 trials, 0 within, 1.5, 12 / 5.
case_exchange_tables() {
  local out="$work/report_exchanges"
  rm -rf "$out"
  "$bin" report "$data/exchanges.csv" --measures completion_time_s --out "$out" 2>/dev/null
  python3 - "$out/tables" <<'PY'
import csv, sys
t = sys.argv[1]
def rows(name):
    return list(csv.DictReader(open(f"{t}/{name}")))
places = {(r["condition"], r["initiative"]): [int(r[k]) for k in ("outside", "at_entrance", "at_exit", "in_pit", "all")]
          for r in rows("exchange_places.csv")}
want = {("RE", "took control"): [21, 9, 0, 1, 31], ("RE", "handed over control"): [6, 12, 12, 0, 30],
        ("VHC", "took control"): [24, 0, 0, 0, 24], ("VHC", "handed over control"): [9, 0, 0, 0, 9]}
if places != want:
    sys.exit(f"places: {places}, by hand {want}")
share = {r["condition"]: (float(r["trial_1"]), float(r["trial_2"])) for r in rows("control_share_by_trial.csv")}
for c, w in {"RE": (0.2, 0.5), "VHC": (0.3, 0.3)}.items():
    if c not in share or any(abs(g - x) > 1e-9 for g, x in zip(share[c], w)):
        sys.exit(f"share {c}: {share.get(c)}, by hand {w}")
if set(share) != {"RE", "VHC"}:
    sys.exit(f"share has conditions {sorted(share)}, not RE and VHC")
# a table's rows by condition against the hand's: the first fields whole
# numbers (equal), the rest to 1e-9
def by_hand(name, counts, reals, want):
    table = {r["condition"]: r for r in rows(name)}
    for c, w in want.items():
        got = tuple(int(table[c][k]) for k in counts) + tuple(float(table[c][k]) for k in reals)
        n = len(counts)
        if got[:n] != w[:n] or any(abs(g - x) > 1e-9 for g, x in zip(got[n:], w[n:])):
            sys.exit(f"{name} {c}: {got}, by hand {w}")
by_hand("felt_force.csv", ("trials", "above_4_N"),
        ("above_4_N_percent", "largest_max_N", "mean_max_N", "mean_p95_N"),
        {"EC": (6, 0, 0.0, 3.0, 3.0, 2.5), "RE": (6, 2, 100 / 3, 4.5, 24.8 / 6, 2.0),
         "VHC": (6, 3, 50.0, 6.0, 3.5, 1.5)})
by_hand("pit_clearance.csv", ("trials", "faults", "within_1_u"),
        ("within_1_u_percent", "least_u", "mean_u"),
        {"EC": (6, 1, 2, 100 / 3, 0.0, 1.5), "RE": (6, 0, 1, 100 / 6, 0.9, 13 / 6),
         "VHC": (5, 0, 0, 0.0, 1.5, 2.4)})
PY
  grep -q '^## Force felt at the stylus' "$out/report.md" || fail "no force felt section"
  grep -q '^## Nearness to the pits' "$out/report.md" || fail "no nearness section"
  grep -q '| RE | took control | 21 | 9 | 0 | 1 | 31 |' "$out/report.md" || fail "report.md's places row differs"
}

# Figure 3.5 from a run's log in each format: the .csv.zst, .h5 and .delta.h5
# are decoded by the program's own reader, so the figure is the .csv's, byte for byte
case_compressed_log() {
  for ext in csv csv.zst h5 delta.h5; do
    "$bin" run --stylus simulated --condition RE --duration 3 --log "$work/run.$ext" >/dev/null ||
      fail "run with --log run.$ext"
    rm -rf "$work/report_log_$ext"
    "$bin" report "$data/outliers.csv" --log "$work/run.$ext" --out "$work/report_log_$ext" \
      2>/dev/null || fail "report with --log run.$ext"
    [ -s "$work/report_log_$ext/figures/force_and_role_state.png" ] || fail "no figure from .$ext"
  done
  for ext in csv.zst h5 delta.h5; do
    cmp -s "$work/report_log_csv/figures/force_and_role_state.png" \
      "$work/report_log_$ext/figures/force_and_role_state.png" || fail "the .$ext figure differs"
  done
  ls /tmp | grep -q '^hapticboard-report-' && fail "a decoded log was left behind" || true
}

case_questionnaire() {
  local out="$work/report_questionnaire"
  rm -rf "$out"
  "$bin" report "$data/outliers.csv" --responses "$data/responses.csv" --out "$out" 2>/dev/null
  python3 - "$out/tables" "$data" <<'PY'
import csv, sys
tables, data = sys.argv[1], sys.argv[2]
got = {(r["questionnaire"], r["category"], r["condition"], r["subject"]): float(r["score"])
       for r in csv.DictReader(open(f"{tables}/questionnaire_scores.csv"))}
want = {(r["questionnaire"], r["category"], r["condition"], r["subject"]): float(r["score"])
        for r in csv.DictReader(open(f"{data}/responses_expected.csv"))}
if got.keys() != want.keys() or any(abs(got[k] - want[k]) > 1e-9 for k in want):
    sys.exit(f"scores differ: {sorted(got.items())}")
means = {(r["questionnaire"], r["measure"], r["condition"]): float(r["mean"])
         for r in csv.DictReader(open(f"{tables}/questionnaire_descriptives.csv"))}
for r in csv.DictReader(open(f"{data}/responses_expected_means.csv")):
    k = (r["questionnaire"], r["category"], r["condition"])
    if abs(means[k] - float(r["mean"])) > 1e-9:
        sys.exit(f"mean {k}: {means[k]}, by hand {r['mean']}")
PY
  grep -q 'Friedman' "$out/report.md" || fail "no Friedman test"
  check_files "$out" 2 4
}

case_missing_condition() {
  local out="$work/report_missing" err="$work/missing.err"
  rm -rf "$out"
  "$bin" report "$data/missing_condition.csv" --out "$out" 2>"$err"
  grep -q 'warning: measure value_u: 1 subject(s) left out .*: 4$' "$err" || fail "no warning naming subject 4: $(cat "$err")"
  grep -q '1 subject(s) left out' "$out/report.md" || fail "report.md does not say who was left out"
  grep -q '^value_u,TRUE,7,' "$out/tables/anova.csv" || fail "the ANOVA is not on 7 subjects"
}

# a subject of the manifest with no row in trials.csv (every block of theirs
# failed) is named as left out, not passed over
case_subject_without_rows() {
  local dir copy="$work/study_gap" out="$work/report_gap" err="$work/gap.err"
  dir=$(study exp2 6)
  rm -rf "$copy" "$out"
  mkdir -p "$copy"
  cp "$dir/manifest.json" "$copy/"
  awk -F, 'NR == 1 || $1 != 3' "$dir/trials.csv" >"$copy/trials.csv"
  "$bin" report "$copy" --out "$out" 2>"$err"
  grep -q "warning: 1 subject(s) of the study's manifest have no trial in trials.csv .*: 3$" "$err" ||
    fail "no warning naming subject 3: $(cat "$err")"
  grep -q "1 subject(s) of the study's manifest have no trial" "$out/report.md" ||
    fail "report.md does not say subject 3 is missing"
  grep -q '^completion_time_s,TRUE,5,' "$out/tables/anova.csv" || fail "the ANOVA is not on 5 subjects"
  # the whole study: nobody is missing
  "$bin" report "$dir" --out "$out.whole" 2>"$err"
  grep -q 'No subject was left out' "$out.whole/report.md" || fail "the whole study has a subject left out"
}

# one bad input: exit 2, one line on stderr matching `pattern`, no output
expect_bad() {
  local pattern=$1 out=$2
  shift 2
  local err="$work/bad.err" rc=0
  "$bin" "$@" 2>"$err" >/dev/null || rc=$?
  [ "$rc" -eq 2 ] || fail "exit $rc, not 2, for: $* ($(cat "$err"))"
  [ "$(wc -l <"$err")" -eq 1 ] || fail "not one line for: $*: $(cat "$err")"
  grep -qE -- "$pattern" "$err" || fail "'$(cat "$err")' does not match '$pattern'"
  [ -z "$out" ] || [ ! -e "$out" ] || fail "$out was written by a failed run"
  if ls "$work"/*.tmp-* >/dev/null 2>&1; then fail "a temporary folder was left behind"; fi
}

case_bad_input() {
  local b="$work/bad" out="$work/bad_out"
  rm -rf "$b" "$out"
  mkdir -p "$b"
  printf 'subject,value_s\n1,2\n' >"$b/no_condition.csv"
  printf 'subject,condition,value_s\n1,A,2\n1,B,3\n' >"$b/no_trial.csv"
  printf 'subject,condition,value_s\n1,A,2\n2,A,abc\n' >"$b/not_number.csv"
  printf 'subject,condition,value_s\n1,A,2\n2,A\n' >"$b/short.csv"
  head -4 "$data/responses.csv" >"$b/r_text.csv"
  printf '3,EC,exp2,9,x\n' >>"$b/r_text.csv"
  head -3 "$data/responses.csv" >"$b/r_scale.csv"
  printf '3,EC,exp2,9,8\n' >>"$b/r_scale.csv"
  head -2 "$data/responses.csv" >"$b/r_item.csv"
  printf '3,EC,exp2,99,3\n' >>"$b/r_item.csv"
  local ok="$data/outliers.csv"
  expect_bad 'no_condition.csv:1: no column .condition.' "$out" report "$b/no_condition.csv" --out "$out"
  expect_bad "not_number.csv:3: column 3 \(value_s\): not a number: 'abc'" "$out" report "$b/not_number.csv" --out "$out"
  expect_bad 'short.csv:3: 2 fields, the header has 3' "$out" report "$b/short.csv" --out "$out"
  expect_bad "r_text.csv:5: column 5 \(answer\): not a whole number: 'x'" "$out" report "$ok" --responses "$b/r_text.csv" --out "$out"
  expect_bad 'r_scale.csv:4: column 5 \(answer\): 8 is outside the scale 1..7 of item 9' "$out" report "$ok" --responses "$b/r_scale.csv" --out "$out"
  expect_bad "r_item.csv:3: column 4 \(item\): no item '99' in questionnaire exp2" "$out" report "$ok" --responses "$b/r_item.csv" --out "$out"
  expect_bad "--measures: no measure 'nope'" "$out" report "$ok" --measures nope --out "$out"
  expect_bad 'bogus' "$out" report "$ok" --bogus
  expect_bad '--cases: .*not in' "$out" report "$ok" --cases trials --out "$out"
  expect_bad "no_trial.csv:1: --cases: 'trial' needs a trial column" "$out" report \
    "$b/no_trial.csv" --cases trial --out "$out"
  expect_bad 'no such file or folder' "$out" report "$b/none.csv" --out "$out"
  expect_bad "no questionnaire 'nope'" "" questionnaire print nope
  expect_bad 'a .md or .pdf path' "" questionnaire print exp2 --out "$b/form.txt"
}

case_print() {
  local md="$work/form_exp2.md" pdf="$work/form_exp2.pdf"
  rm -f "$md" "$pdf"
  "$bin" questionnaire print exp2 --out "$md"
  grep -q '^\*\*32\.\*\* The way that the computer played the game' "$md" || fail "item 32 missing"
  grep -q 'Strongly Disagree' "$md" || fail "no scale labels"
  [ "$("$bin" questionnaire print exp2)" = "$(cat "$md")" ] || fail "stdout and --out differ"
  for name in exp1 table nasa-tlx; do
    # (whole output first: grep -q would close the pipe under the writer)
    local form
    form=$("$bin" questionnaire print "$name")
    grep -q '^# ' <<<"$form" || fail "no form for $name"
  done
  "$bin" questionnaire print nasa-tlx --out "$pdf"
  [ "$(head -c 4 "$pdf")" = "%PDF" ] || fail "not a PDF"
}

# cmake --install into a prefix, then the installed program's report and
# form from a folder outside the tree (it finds share/hapticboard/scripts/analysis)
case_installed() {
  local build prefix
  build=$(cd "$(dirname "$bin")" && pwd)
  prefix="$work/prefix"
  rm -rf "$prefix" "$work/elsewhere"
  cmake --install "$build" --prefix "$prefix" >/dev/null
  [ -f "$prefix/share/hapticboard/scripts/analysis/report.R" ] || fail "report.R not installed"
  mkdir -p "$work/elsewhere"
  cp "$data/outliers.csv" "$work/elsewhere/"
  (cd "$work/elsewhere" && env -u HAPTICBOARD_ASSETS -u HAPTICBOARD_ANALYSIS \
    "$prefix/bin/hapticboard" report outliers.csv --out rep 2>/dev/null)
  [ -s "$work/elsewhere/rep/report.md" ] || fail "the installed program wrote no report"
  local form
  form=$("$prefix/bin/hapticboard" questionnaire print table)
  grep -q 'predicting what I will do' <<<"$form" || fail "the installed program printed no form"
}

mkdir -p "$work"
"case_$case_name"

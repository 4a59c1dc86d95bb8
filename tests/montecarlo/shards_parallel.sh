#!/usr/bin/env bash
# rocketsim montecarlo scales out through an existing engine: 4 shards run by GNU parallel and merged give the
# single-process summary byte for byte; a shard of another campaign run is refused; --replay flies one run
# alone and its scenario file reproduces the run's row. Usage: shards_parallel.sh ROCKETSIM CAMPAIGN WORKDIR
set -euo pipefail
rocketsim=$1 campaign=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
common=(--campaign "$campaign" --runs 8 --seed 21 --controller rti --quiet)

"$rocketsim" montecarlo "${common[@]}" --jobs 2 --out "$work/single" --json > "$work/single.json"
parallel --will-cite --jobs 2 --halt now,fail=1 \
  "$rocketsim" montecarlo "${common[@]}" --jobs 1 --shard {}/4 --out "$work/shard{}" ::: 0 1 2 3 > /dev/null
"$rocketsim" montecarlo merge "$work"/shard{0,1,2,3} --out "$work/merged" --json --quiet > "$work/merged.json"
cmp "$work/single/summary.json" "$work/merged/summary.json"
cmp "$work/single/rows.csv" "$work/merged/rows.csv"
echo "merged 4 shards: summary.json and rows.csv identical to the single-process run"

# a shard of another seed is refused (exit 2, one line naming the difference)
"$rocketsim" montecarlo --campaign "$campaign" --runs 8 --seed 22 --controller rti --quiet --jobs 1 \
  --shard 1/4 --out "$work/other" > /dev/null
if "$rocketsim" montecarlo merge "$work"/shard{0,2,3} "$work/other" --out "$work/bad" 2> "$work/bad.err"; then
  echo "merge accepted a shard of another seed" >&2; exit 1
fi
grep -q "seed" "$work/bad.err" || { cat "$work/bad.err" >&2; exit 1; }
if "$rocketsim" montecarlo merge "$work"/shard{0,1,2} --out "$work/bad" 2> "$work/bad.err"; then
  echo "merge accepted 3 of 4 shards" >&2; exit 1
fi
echo "merge refuses mismatched and missing shards"

# replay run 5: its scenario file, flown by simulate, lands the way row 5 says
"$rocketsim" montecarlo "${common[@]}" --replay 5 --out "$work/replay5" --json > "$work/replay5.json"
"$rocketsim" simulate --scenario "$work/replay5/scenario.toml" --controller rti --quiet --json > "$work/sim5.json"
/usr/bin/python3 - "$work" <<'PY'
import csv, json, sys
work = sys.argv[1]
row = [r for r in csv.DictReader(open(work + "/single/rows.csv")) if r["run"] == "5"][0]
for name in ("replay5.json", "sim5.json"):
    rep = json.load(open(work + "/" + name))
    assert rep["outcome"] == row["outcome"], (name, rep["outcome"], row["outcome"])
    assert rep["ticks"] == int(row["ticks"]), (name, rep["ticks"], row["ticks"])
    assert repr(rep["min_height"]) == repr(float(row["min_height"])), (name, rep["min_height"], row["min_height"])
print("replay of run 5 and its scenario file reproduce row 5 (outcome %s, %s ticks)" % (row["outcome"], row["ticks"]))
PY

#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, FLOTILLA_FUZZ=ON) and runs each of the
# five for $1 seconds (default 60; CI gives 36, so about 3 minutes in all). Seeds: the plans of
# plans/ (plan loader); the ../shared/data/pnml models when present (PNML importer); worlds/ (its
# scenarios and grid CSV) and tests/mission/data/ (scenario loader); tests/render/data/small.trace
# (trace reader); experiments/ and tests/experiment/data/ (experiment loader). Exits non-zero when
# a fuzzer finds a crash (the input is kept under <build>/artifacts/).
# FLOTILLA_FUZZ_BUILD_DIR picks another build folder; FLOTILLA_FUZZERS (space-separated) runs only
# some of them.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${FLOTILLA_FUZZ_BUILD_DIR:-build/fuzz}"
jobs="${FLOTILLA_FUZZ_JOBS:-2}"

if [[ "$build" == "build/fuzz" ]]; then
  cmake --preset fuzz >/dev/null
else
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DFLOTILLA_FUZZ=ON -DFLOTILLA_BUILD_TESTS=OFF -DFLOTILLA_BUILD_BENCH=OFF >/dev/null
fi
read -r -a fuzzers <<<"${FLOTILLA_FUZZERS:-plan_loader_fuzzer pnml_fuzzer scenario_loader_fuzzer trace_reader_fuzzer experiment_loader_fuzzer}"
cmake --build "$build" --target "${fuzzers[@]}" -j "$jobs"

mkdir -p "$build/artifacts"
for fuzzer in "${fuzzers[@]}"; do
  corpus="$build/corpus/$fuzzer"
  mkdir -p "$corpus"
  max_len=8192
  if [[ "$fuzzer" == scenario_loader_fuzzer ]]; then
    max_len=20000
    for f in worlds/*.yaml worlds/*.csv tests/mission/data/*.yaml; do
      cp "$f" "$corpus/$(basename "$(dirname "$f")")-$(basename "$f")"
    done
    # Leading `--set key=value` lines are overrides applied to the scenario below them.
    { printf -- '--set mission.execution=standard\n--set seed=7\n--set mission.locations.random=12\n'
      cat worlds/clv_lake.yaml; } >"$corpus/set-clv_lake.yaml"
  elif [[ "$fuzzer" == trace_reader_fuzzer ]]; then
    max_len=16384
    cp tests/render/data/small.trace "$corpus/small.trace"
  elif [[ "$fuzzer" == experiment_loader_fuzzer ]]; then
    max_len=16384
    for f in experiments/*.yaml tests/experiment/data/*.yaml; do
      cp "$f" "$corpus/$(basename "$(dirname "$f")")-$(basename "$f")"
    done
  elif [[ "$fuzzer" == pnml_fuzzer ]]; then
    # Seeds: the small contest models (when ../shared is there) and one written here.
    printf '%s' '<pnml><net id="n" type="ptnet"><place id="p"><initialMarking><text>1</text></initialMarking></place><transition id="t"/><arc id="a" source="p" target="t"><inscription><text>1</text></inscription></arc></net></pnml>' >"$corpus/seed.pnml"
    for m in ../shared/data/pnml/*/model.pnml; do
      if [[ -f "$m" && $(stat -c %s "$m") -lt 8192 ]]; then
        cp "$m" "$corpus/$(basename "$(dirname "$m")").pnml"
      fi
    done
  else
    cp plans/*.yaml "$corpus/"
  fi
  echo "fuzz: running $fuzzer for ${seconds}s"
  "$build/bin/$fuzzer" -max_total_time="$seconds" -max_len="$max_len" -timeout=20 -rss_limit_mb=2048 \
    -artifact_prefix="$build/artifacts/$fuzzer-" -print_final_stats=1 "$corpus"
done
echo "fuzz: no crash"

#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, FLOTILLA_FUZZ=ON) and runs each for $1
# seconds (default 60), seeded with the plans of plans/ (and for the PNML importer with
# ../shared/data/pnml models when present). Exits non-zero when a fuzzer finds a crash
# (the input is kept under <build>/artifacts/). FLOTILLA_FUZZ_BUILD_DIR picks another build folder.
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
fuzzers=(plan_loader_fuzzer pnml_fuzzer)
cmake --build "$build" --target "${fuzzers[@]}" -j "$jobs"

mkdir -p "$build/artifacts"
for fuzzer in "${fuzzers[@]}"; do
  corpus="$build/corpus/$fuzzer"
  mkdir -p "$corpus"
  if [[ "$fuzzer" == pnml_fuzzer ]]; then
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
  "$build/bin/$fuzzer" -max_total_time="$seconds" -max_len=8192 -timeout=20 -rss_limit_mb=2048 \
    -artifact_prefix="$build/artifacts/$fuzzer-" -print_final_stats=1 "$corpus"
done
echo "fuzz: no crash"

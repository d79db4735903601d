#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, FLOTILLA_FUZZ=ON) and runs each for $1
# seconds (default 60), seeded with the plans of plans/. Exits non-zero when a fuzzer finds a crash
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
fuzzers=(plan_loader_fuzzer)
cmake --build "$build" --target "${fuzzers[@]}" -j "$jobs"

mkdir -p "$build/artifacts"
for fuzzer in "${fuzzers[@]}"; do
  corpus="$build/corpus/$fuzzer"
  mkdir -p "$corpus"
  cp plans/*.yaml "$corpus/"
  echo "fuzz: running $fuzzer for ${seconds}s"
  "$build/bin/$fuzzer" -max_total_time="$seconds" -max_len=8192 -timeout=20 -rss_limit_mb=2048 \
    -artifact_prefix="$build/artifacts/$fuzzer-" -print_final_stats=1 "$corpus"
done
echo "fuzz: no crash"

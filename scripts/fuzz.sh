#!/usr/bin/env bash
# libFuzzer over every tests/fuzz/ target for a bounded time, then a summary table.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]   total time (default 120), split evenly over the targets
#                                           given (default: all of them)
#
# Builds into build-fuzz/ with clang (-DGROVE_FUZZ=ON: ASan + UBSan + fuzzer instrumentation)
# only the fuzz targets and the engine libraries they need (model, sim, the reward normaliser's
# sources; no LibTorch code).
# Before fuzzing, every file in tests/fuzz/regressions/<target>/ is replayed (each one a crash found
# once and fixed). A new crash, leak or hang is written to tests/fuzz/regressions/<target>/ (keep
# it, fix it, commit it) and the script exits 1. Corpora grow in build-fuzz/corpus/<target>/,
# seeded from models/, projects/ and tests/testdata/ on every run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
total=${1:-120}
build="${GROVE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
targets=(fuzz_mjcf fuzz_urdf fuzz_toml fuzz_states_csv fuzz_pose fuzz_checkpoint fuzz_reward_source)
if [ $# -gt 1 ]; then
  shift
  for t in "$@"; do
    [[ " ${targets[*]} " == *" $t "* ]] || { echo "fuzz.sh: no target '$t' (targets: ${targets[*]})" >&2; exit 2; }
  done
  targets=("$@")
fi
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang)" >&2; exit 4; }
ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1 ||
  { echo "fuzz.sh: libFuzzer runtime not found (apt-get install libclang-rt-14-dev)" >&2; exit 4; }

launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGROVE_FUZZ=ON \
    -DGROVE_BUILD_APP=OFF -DGROVE_BUILD_TESTS=OFF "${launcher[@]}" >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" -- --no-print-directory 2>&1 |
  grep -vE '^\[ *[0-9]+%\] (Building|Linking|Built)|^Consolidate|^-- ' || true
test "${PIPESTATUS[0]}" -eq 0

# Seed corpora (cp -n: the grown corpus is kept between runs).
seed() {  # target, files...
  local dir="$build/corpus/$1"; shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && cp -n "$f" "$dir/seed_$(echo "$f" | md5sum | cut -c1-12)" 2>/dev/null || true; done
}
shopt -s nullglob globstar
seed fuzz_mjcf "$root"/models/*.xml "$root"/tests/testdata/**/*.xml /usr/share/mujoco/model/humanoid/humanoid.xml
seed fuzz_urdf "$root"/tests/testdata/**/*.urdf
seed fuzz_toml "$root"/projects/*.toml "$root"/tests/testdata/**/*.toml
seed fuzz_states_csv "$root"/tests/fuzz/seeds/states_csv/*
seed fuzz_pose "$root"/assets/**/*.json "$root"/tests/fuzz/seeds/pose/*
seed fuzz_checkpoint "$root"/tests/fuzz/seeds/checkpoint/*
seed fuzz_reward_source "$root"/tests/testdata/reward/*.py "$root"/tests/fuzz/seeds/reward_source/*

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp"
per=$(( total / ${#targets[@]} )); [ "$per" -lt 1 ] && per=1
status=0
summary="$build/fuzz_summary.txt"
printf "%-18s %9s %10s %8s %8s %7s\n" target seconds runs exec/s corpus crashes > "$summary"
for t in "${targets[@]}"; do
  bin="$build/fuzz/$t"
  reg="$root/tests/fuzz/regressions/$t"
  mkdir -p "$reg"
  regs=("$reg"/*)
  if [ ${#regs[@]} -gt 0 ]; then
    if ! "$bin" -rss_limit_mb=2048 -timeout=20 "${regs[@]}" >"$build/$t.regressions.log" 2>&1; then
      echo "fuzz.sh: $t fails a regression fixture (see $build/$t.regressions.log)" >&2
      status=1
    fi
  fi
  before=$(ls "$reg" | wc -l)
  log="$build/$t.log"
  # -timeout: an input taking longer is a hang; -rss_limit_mb: unbounded memory is a bug too.
  "$bin" "$build/corpus/$t" -max_total_time="$per" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$reg/" >"$log" 2>&1 || status=1
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  eps=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  corpus=$(ls "$build/corpus/$t" | wc -l)
  crashes=$(( $(ls "$reg" | wc -l) - before ))
  printf "%-18s %9s %10s %8s %8s %7s\n" "$t" "$per" "$runs" "$eps" "$corpus" "$crashes" >> "$summary"
  [ "$crashes" -gt 0 ] && { echo "fuzz.sh: $t found $crashes crash(es): $reg (log $log)" >&2; status=1; }
done
cat "$summary"
exit $status

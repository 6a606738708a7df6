#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan, UBSan) into build-fuzz/ and runs each one.
#
#   fuzz/run.sh                      # each target for 10 million executions (or an hour, whichever is first)
#   fuzz/run.sh --smoke              # each target for about 4 seconds: what scripts/test runs
#   fuzz/run.sh --runs N --time S    # each target for N executions or S seconds
#   fuzz/run.sh fuzz_mesh ...        # only these targets
#   fuzz/run.sh --build-dir DIR      # the targets of a build configured with -DAIRBRUSH_WITH_FUZZ_TARGETS=ON
#                                    # (scripts/build --asan's build-asan, -O1: what scripts/test runs them in)
#
# Seeds: ../shared/data (meshes, images and art under 256 KB, looks and specs), tests/bad_inputs and the
# examples; the working corpus is kept in build-fuzz/corpus/TARGET and grows across runs. A crash leaves its
# input in build-fuzz/crashes/ and fails the run: add it to tests/bad_inputs (scripts/make_bad_inputs.py) so it
# stays fixed. The last lines of each run's log (build-fuzz/TARGET.log) give its executions and speed.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=10000000 seconds=3600 seed=0 targets=() dir=build-fuzz
while (($#)); do
  case "$1" in
    --build-dir) dir=$2; shift ;;
    --smoke) runs=100000000 seconds=4 seed=1 ;;
    --runs) runs=$2; shift ;;
    --time) seconds=$2; shift ;;
    *) targets+=("$1") ;;
  esac
  shift
done
all_targets=(fuzz_mesh fuzz_mesh_lines fuzz_image fuzz_lit_sphere fuzz_json_formats fuzz_json_depth fuzz_jobs
  fuzz_cli_parsers)
((${#targets[@]})) || targets=("${all_targets[@]}")

# The longest input each target takes: enough for what it reads, small enough that each input is fast.
max_len() {
  case $1 in
    fuzz_mesh | fuzz_image) echo 65536 ;;
    fuzz_lit_sphere) echo 16386 ;;
    fuzz_json_formats) echo 16384 ;;
    fuzz_mesh_lines | fuzz_json_depth | fuzz_jobs | fuzz_cli_parsers) echo 4096 ;;
  esac
}

if [ "$dir" != build-fuzz ] && ! grep -q '^AIRBRUSH_WITH_FUZZ_TARGETS:BOOL=ON' "$dir/CMakeCache.txt" 2>/dev/null; then
  echo "fuzz: --build-dir $dir: not a build configured with -DAIRBRUSH_WITH_FUZZ_TARGETS=ON (scripts/build --asan)" >&2
  exit 2
fi
if [ ! -f "$dir/CMakeCache.txt" ]; then
  generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  CC=clang CXX=clang++ cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAIRBRUSH_FUZZ=ON >/dev/null
fi
cmake --build "$dir" -j"${AIRBRUSH_JOBS:-2}" --target "${targets[@]}" >/dev/null

shared=../shared/data
seed() {  # seed TARGET PREFIX-BYTE FILES...: each file becomes a seed with the target's selector byte first
  local target=$1 prefix=$2
  shift 2
  mkdir -p "$dir/corpus/$target"
  for f in "$@"; do
    [ -f "$f" ] && [ "$(stat -c %s "$f")" -le 262144 ] || continue
    { printf "$prefix"; cat "$f"; } >"$dir/corpus/$target/seed_$(basename "$f")_$(printf '%s' "$prefix" | od -An -tx1 | tr -d ' ')"
  done
}
for t in "${targets[@]}"; do
  case $t in
    fuzz_mesh)
      i=0
      for ext in obj ply off stl gltf glb; do
        seed "$t" "\\x$(printf '%02x' $i)" tests/bad_inputs/*."$ext" "$shared"/meshes/*/*."$ext"
        i=$((i + 1))
      done
      seed "$t" '\x06' tests/bad_inputs/*.gz "$shared"/meshes/*/*.ply.gz ;;
    fuzz_image) seed "$t" '' tests/bad_inputs/image_* "$shared"/matcaps/*/* "$shared"/art/* ;;
    fuzz_mesh_lines | fuzz_lit_sphere)
      # Bytes are shapes here, not files: a few random seeds (the same each run) start the search.
      mkdir -p "$dir/corpus/$t"
      for i in 1 2 3 4; do
        python3 -c "import random,sys; r=random.Random($i); sys.stdout.buffer.write(bytes(r.randrange(256) for _ in range(${i}00)))" \
          >"$dir/corpus/$t/seed_random_$i"
      done ;;
    fuzz_json_depth)
      # reader, count (two bytes), opening 0xff closing: [ ], {"a": }, a look's "lines" as a list.
      mkdir -p "$dir/corpus/$t"
      printf '\x00\x01\x00[\xff]' >"$dir/corpus/$t/seed_lists"
      printf '\x81\xff\xff{"a": \xff}' >"$dir/corpus/$t/seed_objects_deep"
      printf '\x02\x00\x40[1,\xff]' >"$dir/corpus/$t/seed_job"
      printf '\x01\x00\x10[{"source": \xff}]' >"$dir/corpus/$t/seed_spec" ;;
    fuzz_jobs)
      mkdir -p "$dir/corpus/$t"
      for f in tests/bad_inputs/jobs_*.jsonl; do
        [ "$(stat -c %s "$f")" -le 4096 ] && head -n 1 "$f" >"$dir/corpus/$t/seed_$(basename "$f")"
      done
      printf '%s' '{"mesh": "builtin:head", "out": "a.png", "size": "64x80", "view_dir": [0.3, 0, -1], "turntable": 4, "frames": "1:2", "parts": ["skin", "eye*"]}' \
        >"$dir/corpus/$t/seed_full" ;;
    fuzz_json_formats)
      seed "$t" '\x01' tests/bad_inputs/look_*.json
      seed "$t" '\x00' tests/bad_inputs/regions_*.json docs/examples/*.json ;;
    fuzz_cli_parsers)
      mkdir -p "$dir/corpus/$t"
      for s in '\x00\x00640x480' '\x01\x001,2,3' '\x02\x240:8' '\x03\x003/4' '\x01\x00-1e39,nan,+4'; do
        printf "$s" >"$dir/corpus/$t/seed_$(printf "$s" | md5sum | cut -c1-8)"
      done ;;
  esac
done

mkdir -p "$dir/crashes"
failed=0 failed_count=0 total_runs=0
for t in "${targets[@]}"; do
  log=$dir/$t.log
  if ! LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0" "$dir/bin/$t" "$dir/corpus/$t" -runs="$runs" -max_total_time="$seconds" -rss_limit_mb=2560 -timeout=20 \
    -max_len="$(max_len "$t")" -artifact_prefix="$dir/crashes/$t-" -print_final_stats=1 -seed="$seed" >"$log" 2>&1; then
    echo "fuzz: $t FOUND A PROBLEM: see $log and $dir/crashes/" >&2
    failed=1
    failed_count=$((failed_count + 1))
  fi
  runs_done=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz: $t: $runs_done executions, $speed per second, corpus $(ls "$dir/corpus/$t" | wc -l) inputs" >&2
  [[ $runs_done =~ ^[0-9]+$ ]] && total_runs=$((total_runs + runs_done))
done
echo "fuzz: $total_runs executions in all, over ${#targets[@]} targets" >&2
# A closing line in the plain form test reports use.
echo "fuzz: $((${#targets[@]} - failed_count)) passed, $failed_count failed"
exit $failed

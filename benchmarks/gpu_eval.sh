#!/usr/bin/env bash
# The scenario suite on the GPU machine (16 CPU cores, one GPU), after `. benchmarks/gpu_env.sh`:
#   bash benchmarks/gpu_eval.sh stereo|known|cuda OUT_DIR [TRIALS] [more eval options, e.g. --resume]
# stereo: every suite scenario for TRIALS seeds (default 5) from stereo pixels, planned on the CPU, in 15 worker
# processes; known: the same from the true scene (the oracle); cuda: one seed per scenario planned on the GPU
# (--device cuda, 4 workers), for the per-stage times.
# The report stays in /tmp/eval_MODE (a later call with --resume continues it); results.json and summary.md are
# copied into OUT_DIR (the plots are drawn again from results.json where needed).
set -u
mode="${1:?stereo, known or cuda}"; out="${2:?OUT_DIR}"; trials="${3:-5}"; shift 3 2>/dev/null || shift $#
mkdir -p "$out"
export PYTHONUNBUFFERED=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
nvidia-smi --query-gpu=name --format=csv,noheader > "$out/card.txt"
if [[ $mode == stereo || $mode == known ]]; then
  timeout "${T:-540}" python3 -m tiptop_warp.cli eval --trials "$trials" --jobs 15 --perception "$mode" \
    --report /tmp/eval_$mode "$@" > "$out/eval_$mode.log" 2>&1
else
  timeout "${T:-540}" python3 -m tiptop_warp.cli eval --trials 1 --jobs 4 --device cuda --report /tmp/eval_$mode "$@" \
    > "$out/eval_$mode.log" 2>&1
fi
cp /tmp/eval_$mode/results.json "$out/results_$mode.json" 2>/dev/null || cp /tmp/eval_$mode/results.jsonl "$out/"
cp /tmp/eval_$mode/summary.md "$out/summary_$mode.md" 2>/dev/null
tail -30 "$out/eval_$mode.log"

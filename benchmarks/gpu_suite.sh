#!/usr/bin/env bash
# The GPU half of the measured figures: CUDA correctness tests, kernel benchmarks and the motion benchmark.
# Run on a CUDA machine with the package importable (pip install -e . or PYTHONPATH=repo root):
#   bash benchmarks/gpu_suite.sh [tamp|motion|kernels|tests|all] [OUT_DIR]
# Writes logs and JSON into OUT_DIR (default out/gpu). "all" runs tamp, motion, kernels, then tests (figures
# first: GPU time is scarce; each log is written as it runs). T=SECONDS caps each step (default 150). PLANNERS="trajopt rrtc auto" picks
# the motion-bench planners; SETS="published shipped" the problem sets: the 700 published MotionBenchMaker
# problems (benchmarks/mbm/problems.tar.bz2, extracted to out/mbm) and the 185 generated ones.
set -u
phase="${1:-all}"; out="${2:-out/gpu}"; mkdir -p "$out"
py="${PYTHON:-python3}"
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader | tee "$out/card.txt"
run() { echo "+ $*"; timeout "${T:-150}" "$@"; }
if [[ $phase == tamp || $phase == all ]]; then
  for p in pick_place stack_3 two_trays; do
    run "$py" -m tiptop_warp.cli plan "benchmarks/tamp_problems/$p.yaml" --device cuda --particles 512 \
      --json "$out/tamp_$p.json" 2>&1 | tee "$out/tamp_$p.log"
  done
  [ -f benchmarks/tamp.py ] && run "$py" benchmarks/tamp.py --device cuda 2>&1 | tee "$out/tamp_bench.log"
  run "$py" -m tiptop_warp.cli tamp-bench benchmarks/tamp_problems --device cuda --particles 512 --budget 20 \
    --json "$out/tamp_bench.json" 2>&1 | tee "$out/tamp_problems.log"
fi
if [[ $phase == motion || $phase == all ]]; then
  [ -d out/mbm/problems ] || { mkdir -p out/mbm && tar xjf benchmarks/mbm/problems.tar.bz2 -C out/mbm; }
  for set in ${SETS:-published shipped}; do
    folder=benchmarks/motion_problems; [[ $set == published ]] && folder=out/mbm/problems
    for p in ${PLANNERS:-trajopt rrtc auto}; do
      run "$py" -m tiptop_warp.cli motion-bench "$folder" --device cuda --planner "$p" \
        --json "$out/motion_${set}_$p.json" 2>&1 | tee "$out/motion_${set}_$p.log"
    done
  done
  run "$py" benchmarks/motion_gpu_profile.py out/mbm/problems --device cuda --planners trajopt,rrtc 2>&1 \
    | tee "$out/motion_gpu_profile.log"  # GPU time per kernel / graph / copy, 3 problems per family
fi
if [[ $phase == kernels || $phase == all ]]; then
  run "$py" benchmarks/kinematics.py --device cuda 2>&1 | tee "$out/kinematics.log"
  run "$py" benchmarks/trajopt.py --device cuda 2>&1 | tee "$out/trajopt.log"
fi
if [[ $phase == tests || $phase == all ]]; then
  run "$py" -m pytest -q -rs -k cuda tests/test_kinematics.py tests/test_collision.py tests/test_ik.py \
    tests/test_motion_checker.py tests/test_trajopt.py tests/test_trajopt_grad.py tests/test_trajopt_sampling.py \
    tests/test_rrt_kernel.py tests/test_collision_model.py tests/test_tamp_planner.py \
    2>&1 | tee "$out/tests.log"
fi

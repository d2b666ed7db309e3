#!/usr/bin/env bash
# On the GPU machine (no package index, at most 64 MiB per transfer): join the packed site-packages parts that
# earlier calls copied to /tmp/w (part_00, part_01, ...: warp-lang, ruckig, pyyaml and the Panda description of
# example-robot-data, unpacked, tarred, xz-compressed and split here), extract them to /tmp/gsite once, and make
# this checkout importable without installing it (tiptop_warp.kernels / tiptop_warp.robots are package-dir
# mappings of an install: symlinks stand in for them). Source it:  . benchmarks/gpu_env.sh
# Packing (here): unzip the cp312 wheels of ../shared/tools/gpu-wheels.sh into gsite/, copy
# cmeel.prefix/share/example-robot-data/robots/panda_description beside them, `tar cf - gsite | xz -T2 -6`,
# split -b 55M into .gpuw0/part_00, .gpuw1/part_01 (git-ignored), carry one per call within 30 s. The Panda
# description (11 MB) may instead travel in a git-ignored .extra/cmeel.prefix/share/example-robot-data/robots/
# carried with every call: then `export PYTHONPATH=$PWD/.extra:$PYTHONPATH` after sourcing this (the robot
# loader looks for cmeel.prefix/share/<package> on sys.path; planning needs only meshes/collision, 136 kB, so
# meshes/visual may stay behind when a call's 64 MiB is short). The cp312 wheels (warp-lang, ruckig, pyyaml) come
# from `pip download --only-binary=:all: --python-version 3.12 --platform manylinux_2_28_x86_64 ...`.
if [ ! -d /tmp/gsite ]; then
  cat /tmp/w/part_* | xz -d | tar xf - -C /tmp || { echo "gpu_env: cannot unpack /tmp/w/part_*" >&2; return 1; }
fi
for pkg in kernels robots; do [ -e "tiptop_warp/$pkg" ] || ln -s "../$pkg" "tiptop_warp/$pkg"; done
export PYTHONPATH=/tmp/gsite:$PWD
export WARP_CACHE_PATH=/tmp/warp_cache
python3 -c "import warp, ruckig, yaml, tiptop_warp.kernels.collision; print('gpu_env: warp', warp.__version__)"

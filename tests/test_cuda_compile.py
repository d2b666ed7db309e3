"""The kernel modules compile for an H100 (sm_90 PTX, NVRTC) on a machine without a GPU: CI never has one, and
CUDA code generation can fail where the CPU build does not (device-only intrinsics, register-heavy inlining).
Each module's PTX must hold an entry point for every one of its kernels."""

import importlib

import pytest
import warp as wp

MODULES = ["certify", "collision", "grasp_sampling", "kinematics", "optim", "particles", "perception", "rollout",
           "rrt_connect", "rrt_connect:thread", "rrt_connect:lanes", "sampling", "shortcut", "trajopt_grad",
           "validity"]  # name:variant, rrt_connect's search kernels, each a Warp module of its own


def _nvrtc_available() -> bool:
    wp.init()
    return bool(getattr(wp._src.context.runtime, "core", None)) and hasattr(wp._src.context.runtime.core,
                                                                          "wp_cuda_compile_program")


@pytest.mark.skipif(not _nvrtc_available(), reason="this warp-lang build has no NVRTC")
@pytest.mark.parametrize("name", MODULES)
def test_kernel_module_compiles_for_sm90(name, tmp_path):
    name, _, variant = name.partition(":")
    module = importlib.import_module(f"tiptop_warp.kernels.{name}")
    target = module.search_kernel(lanes=variant == "lanes").module if variant else wp.get_module(module.__name__)
    paths = wp.compile_aot_module(target, arch=90, module_dir=str(tmp_path), use_ptx=True)
    ptx = "".join(p.read_text() for p in paths if str(p).endswith(".ptx"))
    kernels = [o for k in target.kernels.values() for o in (k.overloads.values() if k.is_generic else [k])]
    assert kernels and ptx
    for k in kernels:
        assert f"{k.get_mangled_name()}_cuda_kernel_forward" in ptx, k.key

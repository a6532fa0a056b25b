"""Build the compiled core (rhes_gym/native/rhes_core.c) as an extension at install; everything else is in
pyproject.toml.

The core is optional: without a C compiler the install still succeeds and the envs run the numba kernels
(rhes_gym.native says why). The flags keep its arithmetic numba's (no fast-math, no contraction into fused
multiply-adds), so that the two give the same numbers to the bit; OpenMP runs a batch's cars on the cores.
"""

import importlib.util
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
NATIVE = HERE / "rhes_gym" / "native"


def _digest_module():
    """rhes_gym/native/digest.py, loaded by its path (the package cannot be imported before it is built)."""
    spec = importlib.util.spec_from_file_location("rhes_gym_native_digest", NATIVE / "digest.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


DIGEST = _digest_module()  # SOURCES and source_digest, declared once there


class OptionalBuild(build_ext):
    """Build the core with OpenMP if the compiler has it, without if not, and go on without the core (saying so)
    if there is no compiler at all."""

    def build_extension(self, ext):
        print("rhes-gym: compiling the core (rhes_gym/native/rhes_core.c) ...", file=sys.stderr, flush=True)
        try:
            super().build_extension(ext)
            return
        except Exception as err:  # no OpenMP: try again without it
            first = err
        ext.extra_compile_args = [a for a in ext.extra_compile_args if a != "-fopenmp"]
        ext.extra_link_args = [a for a in ext.extra_link_args if a != "-fopenmp"]
        try:
            super().build_extension(ext)
            print("rhes-gym: built the core without OpenMP: a batch's cars step on one thread", file=sys.stderr)
        except Exception as err:
            print(f"rhes-gym: the compiled core was not built ({first}; {err}); the envs will run the numba "
                  "kernels, which compile on first use", file=sys.stderr)
            # nothing to copy or install for it (an editable install copies every extension it lists)
            self.extensions = [e for e in self.extensions if e is not ext]


unix = sys.platform != "win32"
core = Extension(
    "rhes_gym.native._core",
    sources=["rhes_gym/native/rhes_core.c"],
    depends=[f"rhes_gym/native/{name}" for name in DIGEST.SOURCES if name != "rhes_core.c"],
    define_macros=[("RHES_SOURCE_DIGEST", f'"{DIGEST.source_digest(NATIVE)}"')],
    extra_compile_args=(["-O2", "-fno-fast-math", "-ffp-contract=off", "-fopenmp", "-fvisibility=hidden"] if unix
                        else ["/O2", "/fp:precise", "/openmp"]),
    extra_link_args=["-fopenmp"] if unix else [],
)

setup(ext_modules=[core], cmdclass={"build_ext": OptionalBuild})

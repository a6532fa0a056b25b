"""What a lane of the maths library costs: glibc's scalar ``exp``, ``expm1``, ``tanh``, ``log`` and ``pow`` against
its 4-lane AVX2 versions (libmvec), per value.

    python benchmarks/vector_math.py

A core that steps 4 cars in the lanes of AVX2 registers (docs/PERFORMANCE.md, "Cars side by side in lanes")
calls the vector versions where today's core calls the scalar ones (the right-hand sides, these calls with
them, are 40 % of an attempt's time).
This compiles ``benchmarks/vector_math/vector_math.c`` with the machine's C compiler (``cc``, or ``$CC``) at
the core's floating-point flags (``-O2 -fno-fast-math -ffp-contract=off``, plus ``-mavx2``), runs it and prints
its table: the best of 7 passes over 1,024 arguments, 2,000 times, each. The vector versions round
differently from the scalar ones (libmvec: within 4 ulp), which is why such a core could not be the numba
kernels' twin to the bit.
"""

from __future__ import annotations

import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SOURCE = Path(__file__).with_name("vector_math") / "vector_math.c"


def main() -> int:
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        raise SystemExit("vector_math: no C compiler found (set CC)")
    if platform.machine() not in ("x86_64", "AMD64"):
        raise SystemExit(f"vector_math: needs an x86_64 machine with AVX2, not {platform.machine()}")
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "vector_math"
        build = subprocess.run([cc, "-O2", "-mavx2", "-fno-fast-math", "-ffp-contract=off", str(SOURCE), "-o",
                                str(exe), "-lmvec", "-lm"], capture_output=True, text=True)
        if build.returncode != 0:
            raise SystemExit(f"vector_math: {cc} could not build it (glibc's libmvec is needed):\n{build.stderr}")
        run = subprocess.run([str(exe)], capture_output=True, text=True)
        if run.returncode != 0:
            raise SystemExit(f"vector_math: the program failed (does this CPU have AVX2?):\n{run.stderr}")
    print(run.stdout.rstrip())
    print(f"\n`python benchmarks/vector_math.py`, {time.strftime('%Y-%m-%d')}, {platform.machine()}, "
          f"{platform.libc_ver()[0]} {platform.libc_ver()[1]}, one core.")
    return 0


if __name__ == "__main__":
    sys.exit(main())

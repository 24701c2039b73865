"""BLAS runs on one thread in cosim's processes unless the user says otherwise: its matrices are
small, and an idle BLAS thread spins on a core another campaign worker needs."""

import os
import subprocess
import sys

import pytest

# the thread count of each OpenBLAS that numpy's and SciPy's wheels bundle, as each reports it
READ = """
import ctypes, glob, os
import cosim, numpy, scipy.linalg
site = os.path.dirname(os.path.dirname(numpy.__file__))
for lib in sorted(glob.glob(os.path.join(site, "*.libs", "libscipy_openblas*.so"))):
    h = ctypes.CDLL(lib)
    for name in ("scipy_openblas_get_num_threads64_", "scipy_openblas_get_num_threads"):
        if hasattr(h, name):
            print(getattr(h, name)())
            break
"""


@pytest.mark.parametrize(("given", "expected"), [(None, "1"), ("2", "2")])
def test_openblas_runs_on_one_thread_unless_set(given: str | None, expected: str) -> None:
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    if given is not None:
        env["OPENBLAS_NUM_THREADS"] = given
    out = subprocess.run([sys.executable, "-c", READ], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    counts = out.stdout.split()
    if not counts:
        pytest.skip("numpy and SciPy do not bundle OpenBLAS here")
    assert counts == [expected] * len(counts)

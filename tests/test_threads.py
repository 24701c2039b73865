"""BLAS runs on one thread in cosim's processes unless the user says otherwise: its matrices are
small, and an idle BLAS thread spins on a core another campaign worker needs."""

import os
import subprocess
import sys

import pytest

READ = "import cosim, numpy, os; print(os.environ['OPENBLAS_NUM_THREADS'])"


@pytest.mark.parametrize(("given", "expected"), [(None, "1"), ("2", "2")])
def test_openblas_threads_set_before_numpy_loads(given: str | None, expected: str) -> None:
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    if given is not None:
        env["OPENBLAS_NUM_THREADS"] = given
    out = subprocess.run([sys.executable, "-c", READ], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == expected

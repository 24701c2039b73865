"""cosim: JSBSim-in-the-loop co-simulation for flight-simulator motion cueing."""

import os

# cosim's matrices are small (the MPC's QP, the filters' state spaces): BLAS threads never pay
# there, and each idle one spins on a core another campaign worker needs (on 2 cores a campaign
# took 10 % longer). Read by OpenBLAS when numpy first loads it; a value already set is kept.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

__version__ = "0.2.0"

#!/usr/bin/env python3
"""ANDES comparison run for the gridfmu IEEE 39-bus benchmark.

Loads ANDES's own bundled case ``ieee39/ieee39_full.xlsx``, adds a bolted
three-phase fault at bus 16 (on at t = 1.0 s, cleared at t = 1.15 s), solves
the power flow and runs a fixed-step time-domain simulation.

Prints ``key value`` lines for the Rust benchmark to parse:

    andes_version X
    andes_states N          # differential states, ss.dae.n
    andes_algebraic M       # algebraic variables, ss.dae.m
    andes_tds_seconds S     # wall time of ss.TDS.run() only, best of reps
    andes_total_seconds T   # load + setup + PFlow + TDS, best of reps
    andes_stable true|false # TDS reached tf and max rotor-angle spread < 180 deg

Each repetition loads a fresh System from the case file. Install with
``pip install -r benches/requirements-andes.txt``.
"""

import argparse
import logging
import math
import sys
import time

import numpy as np

FAULT_BUS = 16
FAULT_ON = 1.0
FAULT_OFF = 1.15


def run_once(case, stop, step, numba=False):
    """One full run on a freshly loaded system.

    Returns (ss, tds_seconds, total_seconds, completed).
    """
    import andes

    t0 = time.perf_counter()
    # setup=False so that a device can be added before System.setup();
    # no_output=True: no .lst/.npz/.txt files written.
    # default_config=True: ignore any ~/.andes/andes.rc on the machine.
    opts = ["Runtime.numba=1"] if numba else None
    ss = andes.load(case, setup=False, no_output=True, default_config=True,
                    config_option=opts)
    # The case ships one Toggler (trip GENROU_1 at t = 12 s) already disabled
    # (u = 0). Make sure no case-supplied event is active, so the bus fault
    # is the only disturbance.
    for name in ("Toggler", "Toggle", "Fault", "Alter"):
        mdl = getattr(ss, name, None)
        if mdl is not None and mdl.n > 0:
            # before setup() parameter values are still plain lists
            for i in range(len(mdl.u.v)):
                mdl.u.v[i] = 0
    ss.add("Fault", {"bus": FAULT_BUS, "tf": FAULT_ON, "tc": FAULT_OFF,
                     "xf": 1e-4, "rf": 0.0})
    ss.setup()

    ss.PFlow.run()
    if not ss.PFlow.converged:
        raise RuntimeError("ANDES power flow did not converge")

    cfg = ss.TDS.config
    cfg.tf = stop
    cfg.tstep = step
    cfg.fixt = 1        # fixed step ...
    cfg.shrinkt = 0     # ... and never shrink it on non-convergence
    cfg.no_tqdm = 1     # no progress bar

    t1 = time.perf_counter()
    c1 = time.process_time()
    ok = ss.TDS.run(no_summary=True)
    t2 = time.perf_counter()
    ss._bench_tds_cpu = time.process_time() - c1
    completed = bool(ok) and not ss.TDS.busted and \
        ss.dae.t >= stop - 0.5 * step
    return ss, t2 - t1, t2 - t0, completed


def max_angle_spread_deg(ss):
    """Largest (max - min) GENROU rotor angle over the stored trajectory."""
    ss.dae.ts.unpack()
    x = ss.dae.ts.x
    delta = np.asarray(x[:, ss.GENROU.delta.a])
    spread = delta.max(axis=1) - delta.min(axis=1)
    return math.degrees(float(spread.max())), int(delta.shape[0])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=20.0,
                    help="simulation end time in s (default 20)")
    ap.add_argument("--step", type=float, default=0.01,
                    help="fixed integration step in s (default 0.01)")
    ap.add_argument("--reps", type=int, default=3,
                    help="repetitions, best time reported (default 3)")
    ap.add_argument("--quick", action="store_true",
                    help="one repetition only")
    ap.add_argument("--numba", action="store_true",
                    help="ANDES's optional numba JIT (needs `pip install numba`;"
                         " not the default ANDES setup)")
    ap.add_argument("--verbose", action="store_true",
                    help="keep ANDES's own log output")
    args = ap.parse_args(argv)
    reps = 1 if args.quick else max(1, args.reps)

    import andes
    if not args.verbose:
        # ANDES logs to stdout via its own handler; keep our stdout parseable.
        andes.config_logger(stream_level=logging.ERROR, file=False)

    case = andes.get_case("ieee39/ieee39_full.xlsx")

    best_tds = best_total = best_cpu = math.inf
    stable = True
    spread = 0.0
    for _ in range(reps):
        ss, tds_s, total_s, completed = run_once(case, args.stop, args.step,
                                                 numba=args.numba)
        best_tds = min(best_tds, tds_s)
        best_total = min(best_total, total_s)
        best_cpu = min(best_cpu, ss._bench_tds_cpu)
        spread, npoints = max_angle_spread_deg(ss)
        stable = stable and completed and spread < 180.0
        n, m = ss.dae.n, ss.dae.m

    print(f"andes_version {andes.__version__}")
    print(f"andes_states {n}")
    print(f"andes_algebraic {m}")
    print(f"andes_tds_seconds {best_tds:.4f}")
    print(f"andes_total_seconds {best_total:.4f}")
    print(f"andes_stable {'true' if stable else 'false'}")
    # informational, not required by the parser
    print(f"andes_tds_cpu_seconds {best_cpu:.4f}")
    print(f"andes_max_angle_spread_deg {spread:.2f}")
    print(f"andes_stored_points {npoints}")
    print(f"andes_reps {reps}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

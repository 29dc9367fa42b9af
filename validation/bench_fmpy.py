"""fmpy's FMU2Slave running the same closed loop as gridfmu's master benchmark (benches/fmi.rs):
controller + C first-order lag, Gauss-Seidel, 1 ms. Prints `fmpy_us_per_step X` (best of 3).

Usage: python bench_fmpy.py RobustExcitation.fmu FirstOrderLag.fmu [STEPS]
"""
import shutil
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def slave(path, name):
    md = read_model_description(path)
    d = extract(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr, d


def main():
    ctrl_path, lag_path = sys.argv[1], sys.argv[2]
    steps = int(sys.argv[3]) if len(sys.argv) > 3 else 20000
    best = float("inf")
    for _ in range(3):
        c, cv, cd = slave(ctrl_path, "ctrl")
        l, lv, ld = slave(lag_path, "lag")
        for s in (c, l):
            s.setupExperiment(startTime=0.0)
        l.setReal([lv["K"]], [-0.5])
        for s in (c, l):
            s.enterInitializationMode()
            s.exitInitializationMode()
        dvtr, vc, u, y = [cv["G4.dVtr"]], [cv["G4.Vc"]], [lv["u"]], [lv["y"]]
        yv = l.getReal(y)
        t, h = 0.0, 1e-3
        start = time.perf_counter()
        for _ in range(steps):
            c.setReal(dvtr, yv)
            c.doStep(t, h)
            v = c.getReal(vc)
            l.setReal(u, v)
            l.doStep(t, h)
            yv = l.getReal(y)
            t += h
        best = min(best, (time.perf_counter() - start) * 1e6 / steps)
        for s in (c, l):
            s.terminate()
            s.freeInstance()
        shutil.rmtree(cd, ignore_errors=True)
        shutil.rmtree(ld, ignore_errors=True)
    print(f"fmpy_us_per_step {best:.3f}")


if __name__ == "__main__":
    main()

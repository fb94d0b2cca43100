"""Fly a scenario tick by tick, stop at the dynamic-pressure peak, read the truth and both FDI
channels there, inject a 0.5 mg step on accelerometer 3 at the next tick, and see how the
compensated FDI handles it.
    PYTHONPATH=build/python /usr/bin/python3 step_to_max_q.py [SCENARIO]"""
import sys

import rocketsim

f = rocketsim.Flight(sys.argv[1] if len(sys.argv) > 1 else "paper_no_fault")
qbar_prev = -1.0
while not f.finished:
    f.step()
    qbar = f.truth()["qbar_Pa"]
    if qbar < qbar_prev and qbar_prev > 1000.0:  # past the peak
        break
    qbar_prev = qbar
t = f.truth()
print("max q %.0f Pa at t = %.2f s, altitude %.1f km, Mach %.2f" % (qbar_prev, f.t_s - 0.01, t["alt_m"] / 1e3, t["mach"]))
for ch in ("gyro", "accel"):
    d = f.fdi(ch)
    if d is not None:
        print("%-5s FD %.3g, FD* %.3g, threshold %.4g, trusted %s, %s"
              % (ch, d["fd"], d["fd_star"], d["threshold"], d["trusted"], d["state"]))

f.inject_fault("accel", 3, "step", bias_mg=0.5)
onset = f.t_s + 0.01
f.step_until(onset + 10.0)
r = f.fault_results()[0]
comp, iso = r["compensated"], r["isolation"]
print("fault at %.2f s: FD* detected after %s s, isolated sensor %s; trusted now %s"
      % (onset, "%.2f" % comp["delay_s"] if comp["delay_s"] is not None else "never",
         iso["sensor"] if iso else "none", f.fdi("accel")["trusted"]))

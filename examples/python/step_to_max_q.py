"""Fly a scenario tick by tick, stop at the dynamic-pressure peak, and read the truth, the IMU
sample, both FDI channels and the navigation error there.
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
n = f.navigation()
print("navigation position error %.2f m" % (sum(x * x for x in n["position_error_ned_m"]) ** 0.5))

"""The reference paper's accelerometer figure: the detection function without (FD) and with
(FD*) Kalman compensation against time, with the threshold, for the 0.5 mg step on
accelerometer 1 at 30 s.   PYTHONPATH=build/python /usr/bin/python3 paper_accel_figure.py [OUT.png]"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import rocketsim

out = sys.argv[1] if len(sys.argv) > 1 else "paper_accel_figure.png"
r = rocketsim.run("paper_accel_step", overrides={"duration_s": 60})
a = r.fdi["accel"]
fig, ax = plt.subplots(figsize=(9, 4.5))
ax.semilogy(a["t_s"], a["fd"], lw=0.6, color="tab:gray", label="FD (uncompensated)")
ax.semilogy(a["t_s"], a["fd_star"], lw=0.6, color="tab:blue", label="FD* (compensated)")
ax.plot(a["t_s"], a["threshold"], color="k", lw=1.2, label="threshold (pfa 1e-6 per sample)")
onset = r.summary["faults"][0]["onset_s"]
ax.axvline(onset, color="tab:red", ls="--", label="0.5 mg step on accelerometer 1")
ax.set(xlabel="time [s]", ylabel="detection function [-]", xlim=(0, 60),
       title="paper_accel_step: detection with and without compensation")
ax.legend(loc="upper right", fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=110)
print(out, "peak FD* after onset %.0f" % a["fd_star"][a["t_s"] >= onset].max())

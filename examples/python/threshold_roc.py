"""A ROC from one campaign: every run of fdi_rates records, per FDI configuration, the peak of
its deciding statistic over threshold in a 10 s fault-free window and in the 10 s after its
fault's onset; sweeping a threshold scale k over those peaks gives the probability of
detection against the probability of a false alarm per 10 s window, without flying again.
    PYTHONPATH=build/python /usr/bin/python3 threshold_roc.py [RUNS] [OUT.png]"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import rocketsim

runs = int(sys.argv[1]) if len(sys.argv) > 1 else 40
out = sys.argv[2] if len(sys.argv) > 2 else "threshold_roc.png"
c = rocketsim.montecarlo("fdi_rates", runs=runs)
t = c.runs
scales = np.logspace(-1, 3, 200)  # threshold = k x the configured one
fig, ax = plt.subplots(figsize=(6, 5))
for name in dict.fromkeys(t["config"]):
    rows = (t["config"] == name) & (t["status"] == "ok")
    free = t["peak_fault_free"][rows & (t["excluded_at_onset"] != 1)]
    hit = t["peak_after_fault"][rows & np.isfinite(t["peak_after_fault"]) & (t["excluded_at_onset"] != 1)]
    pfa = [(free > k).mean() for k in scales]
    pd = [(hit > k).mean() for k in scales]
    ax.plot(pfa, pd, drawstyle="steps-post", label="%s (%d faults, %d windows)" % (name, hit.size, free.size))
    print("%-6s P_D at the configured threshold %.2f, P_FA per 10 s window %.2f"
          % (name, (hit > 1).mean(), (free > 1).mean()))
ax.set(xlabel="P(false alarm) per 10 s fault-free window", ylabel="P(detection) within 10 s of onset",
       xlim=(-0.02, 1), ylim=(0, 1.02), title="fdi_rates, %d runs: ROC per FDI configuration" % runs)
ax.legend(fontsize=8, loc="lower right")
fig.tight_layout()
fig.savefig(out, dpi=110)
print(out)

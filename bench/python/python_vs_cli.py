"""The cost of a flight returned to Python against the same flight from the command line.

    PYTHONPATH=build/python /usr/bin/python3 bench/python/python_vs_cli.py [PAIRS]

Scenario: paper_accel_step (380 s) with the outputs the Python user asks for and the CLI
writes: trajectory at 10 Hz (`output.files: [trajectory]`), and, as a second case, as
shipped (trajectory, navigation, both per-tick FDI tables). Each pair times one in-process
rocketsim.run() (tables handed to NumPy) and one `rocketsim run` process (files written,
process start included), in alternating order; prints the median of the per-pair ratios.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

import rocketsim

BINARY = os.environ.get("ROCKETSIM_BINARY", os.path.join(os.path.dirname(__file__), "..", "..", "build", "apps", "rocketsim"))
pairs = int(sys.argv[1]) if len(sys.argv) > 1 else 9

cases = [("trajectory only", ["output.files=[trajectory]"], {"output.files": ["trajectory"]}),
         ("as shipped", [], {})]
with tempfile.TemporaryDirectory() as tmp:
    for name, sets, over in cases:
        s = rocketsim.load("paper_accel_step", overrides=over)
        cmd = [BINARY, "run", "paper_accel_step", "--quiet", "--out", os.path.join(tmp, "cli")]
        for x in sets:
            cmd += ["--set", x]
        rocketsim.run(s)  # warm-up
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        ratios, py_t, cli_t = [], [], []
        for i in range(pairs):
            order = (0, 1) if i % 2 == 0 else (1, 0)
            t = [0.0, 0.0]
            for which in order:
                t0 = time.perf_counter()
                if which == 0:
                    rocketsim.run(s)
                else:
                    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
                t[which] = time.perf_counter() - t0
            py_t.append(t[0])
            cli_t.append(t[1])
            ratios.append(t[0] / t[1])
        print("%-16s python %.3f s, cli %.3f s (medians of %d), python/cli median ratio %.3f"
              % (name, statistics.median(py_t), statistics.median(cli_t), pairs, statistics.median(ratios)))

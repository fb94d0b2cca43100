#!/usr/bin/python3
"""Tests for plots/plot_montecarlo.py (self-contained; standard library only).

Run:  /usr/bin/python3 tests/plots/test_plot_montecarlo.py [-v]
Builds synthetic Monte Carlo output directories (runs.csv as docs/montecarlo.md
specifies it, optionally summary.json) with known rates in a temporary directory, runs the
plot script as a subprocess with /usr/bin/python3 (as a file, and on stdin the way the
rocketsim binary runs its embedded scripts) and checks exit codes, stderr, the PNGs written
and the PNG paths on stdout; the per-configuration figures
they draw from are checked through the script's own functions.
Prints a final line "N passed, M failed" and exits non-zero on any failure.
"""

import importlib.util
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True   # no __pycache__ in the source tree
from embedded_script import stdin_program   # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.normpath(os.path.join(HERE, "..", "..", "plots",
                                       "plot_montecarlo.py"))
PYTHON = "/usr/bin/python3"
BINARY = os.environ.get("ROCKETSIM_BINARY", "")   # `rocketsim plot` is checked when set
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 20000   # a 10x6.5 in, 120 dpi figure with curves and labels is far larger
STATS_KEYS = ["config", "runs", "faulty", "detection", "isolation_ok", "fa_mission",
              "median_delay_s"]
COLUMNS = ["run", "config", "seed", "flown", "fault", "fault_channel", "fault_sensor",
           "fault_type", "fault_size", "fault_unit", "onset_s", "detected", "detected_s",
           "delay_s", "isolated_sensor", "isolation_correct", "fa_samples", "samples",
           "mission_false_alarm", "peak_fault_free", "peak_after_fault", "nav_error_end_m",
           "status"]
UNITS = {("gyro", "step"): "deg_h", ("accel", "step"): "mg",
         ("gyro", "ramp"): "deg_h_per_s", ("accel", "ramp"): "mg_per_s"}
N_RUNS = 40
ONSET = 20.0


def g(x):
    return "%.6g" % x


def campaign_rows(n_runs=N_RUNS, with_faults=True, ramp=False, jitter=False):
    """Rows (dicts) of a campaign with three configurations and known rates.

    Even runs are fault-free, odd runs faulty (i = (run - 1) / 2 = 0 .. 19): gyro when i is
    even, accel when odd; a step fault, or with ramp=True a ramp for i % 4 in (2, 3). Sizes:
    5 levels (1, 2, 5, 10, 20); with jitter=True every run's size differs a little.
      A: detects every fault (delay 0.1 (i + 1) s), isolates all correctly; mission false
         alarm in the runs 0, 10, 20, 30 (4 of 40).
      B: detects the faults with i % 4 in (0, 1) (half: 5 gyro, 5 accel), delay 2 + 0.1 i s;
         isolates correctly 8 of them (not i = 0, 1); no false alarm.
      C: every faulty row has status failed (so C has no faulty runs); mission false alarm
         in the runs 0 and 2 (2 of the 20 fault-free runs).
    """
    rows = []
    for run in range(n_runs):
        faulty = with_faults and run % 2 == 1
        i = (run - 1) // 2
        channel = ("gyro" if i % 2 == 0 else "accel") if faulty else ""
        ftype = ("ramp" if ramp and i % 4 >= 2 else "step") if faulty else ""
        size = ([1.0, 2.0, 5.0, 10.0, 20.0][(i // 2) % 5] * (1.0 + 0.01 * run if jitter else 1.0)
                if faulty else 0.0)
        for config in ("A", "B", "C"):
            if config == "A":
                det = faulty
                delay = 0.1 * (i + 1)
                iso_ok = faulty
                mfa = run % 10 == 0
            elif config == "B":
                det = faulty and i % 4 in (0, 1)
                delay = 2.0 + 0.1 * i
                iso_ok = det and i not in (0, 1)
                mfa = False
            else:
                det = faulty
                delay = 0.5
                iso_ok = faulty
                mfa = run in (0, 2)
            sensor = 1 + run % 6 if faulty else 0
            r = {"run": str(run), "config": config, "seed": str(1000 + run),
                 "flown": "1" if config == "A" else "0", "fault": "1" if faulty else "0",
                 "fault_channel": channel, "fault_sensor": str(sensor), "fault_type": ftype,
                 "fault_size": g(size), "fault_unit": UNITS.get((channel, ftype), ""),
                 "onset_s": g(ONSET) if faulty else "",
                 "detected": "1" if det else "0",
                 "detected_s": g(ONSET + delay) if det else "",
                 "delay_s": g(delay) if det else "",
                 "isolated_sensor": str(sensor if iso_ok else (0 if not det else 1 + (run + 1) % 6)),
                 "isolation_correct": "1" if iso_ok else "0",
                 "fa_samples": "3" if mfa else "0", "samples": "12000",
                 "mission_false_alarm": "1" if mfa else "0",
                 "peak_fault_free": g(1.5 + 0.1 * run if mfa else 0.2 + 0.015 * run),
                 "peak_after_fault": (g((5.0 + run) if det else 0.4 + 0.01 * run)
                                      if faulty else ""),
                 "nav_error_end_m": g(12.5 + run),
                 "status": "failed" if config == "C" and faulty else "ok"}
            rows.append(r)
    return rows


def write_runs(d, rows, columns=COLUMNS, tail=""):
    with open(os.path.join(d, "runs.csv"), "w") as f:
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(r.get(c, "") for c in columns) + "\n")
        f.write(tail)


def run_script(args, env=None, stdin_script=False):
    if stdin_script:   # as `rocketsim` runs its embedded scripts: python3 - ARGS < script
        src = stdin_program(SCRIPT)
        return subprocess.run([PYTHON, "-"] + list(args), input=src, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, universal_newlines=True, env=env,
                              timeout=300)
    return subprocess.run([PYTHON, SCRIPT] + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True, env=env, timeout=300)


def output_paths(stdout):
    """The PNG paths the script printed, one a line."""
    return [x for x in stdout.splitlines() if x]


def script_figures(d):
    """What the figures are drawn from, per configuration, as the script computes it from
    d's runs.csv and summary.json: ({config: {STATS_KEYS: text}}, [config order]); rates as
    fractions with three decimals, "-" where there is nothing to take them of."""
    m = load_module()
    rows, _, _ = m.read_runs(os.path.join(d, "runs.csv"))
    rows.sort(key=lambda r: m.run_key(r.run))
    order = m.config_order(rows, m.read_summary(os.path.join(d, "summary.json")))
    frac = lambda k, n: "%.3f" % (k / n) if n > 0 else "-"
    out = {}
    for c in order:
        s = m.config_stats([r for r in rows if r.config == c])
        med = m.percentile(s["delays"], 50.0)
        out[c] = dict(zip(STATS_KEYS, [c, str(s["runs"]), str(s["faulty"]),
                                       frac(s["detected"], s["faulty"]),
                                       frac(s["iso_ok"], s["faulty"]),
                                       frac(s["mission_fa"], s["runs"]),
                                       "%.3f" % med if math.isfinite(med) else "-"]))
    return out, order


def load_module():
    sys.dont_write_bytecode = True   # no __pycache__ in the source tree
    if os.path.dirname(SCRIPT) not in sys.path:
        sys.path.insert(0, os.path.dirname(SCRIPT))   # plot_common, beside the script
    spec = importlib.util.spec_from_file_location("plot_montecarlo", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


class PlotMonteCarloTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="rocketsim_mcplot_test_")

    @classmethod
    def tearDownClass(cls):
        if os.environ.get("ROCKETSIM_KEEP_PLOT_TEST"):
            sys.stderr.write("kept %s\n" % cls.tmp)
        else:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def make_dir(self, name, rows=None, summary=None, **kw):
        d = os.path.join(self.tmp, name)
        os.makedirs(d)
        if rows is not None:
            write_runs(d, rows, **kw)
        if summary is not None:
            with open(os.path.join(d, "summary.json"), "w") as f:
                if isinstance(summary, str):
                    f.write(summary)
                else:
                    json.dump(summary, f, indent=2)
        return d

    def assert_png(self, path):
        self.assertTrue(os.path.isfile(path), "missing %s" % path)
        with open(path, "rb") as f:
            data = f.read()
        self.assertEqual(data[:8], PNG_SIGNATURE, "%s is not a PNG" % path)
        self.assertGreater(len(data), MIN_PNG_BYTES, "%s is trivially small" % path)

    def assert_one_line_error(self, r, *fragments):
        self.assertEqual(r.returncode, 2, r.stderr)
        lines = r.stderr.strip("\n").split("\n")
        self.assertEqual(len(lines), 1, "stderr is not one line: %r" % r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        for frag in fragments:
            self.assertIn(frag, lines[0])
        self.assertEqual(r.stdout, "")

    def assert_known_rates(self, rows):
        self.assertEqual(rows["A"], {"config": "A", "runs": "40", "faulty": "20",
                                     "detection": "1.000", "isolation_ok": "1.000",
                                     "fa_mission": "0.100", "median_delay_s": "1.050"})
        self.assertEqual(rows["B"], {"config": "B", "runs": "40", "faulty": "20",
                                     "detection": "0.500", "isolation_ok": "0.400",
                                     "fa_mission": "0.000", "median_delay_s": "2.850"})
        # C: its faulty rows failed -> 20 fault-free runs, no detection statistics.
        self.assertEqual(rows["C"], {"config": "C", "runs": "20", "faulty": "0",
                                     "detection": "-", "isolation_ok": "-",
                                     "fa_mission": "0.100", "median_delay_s": "-"})

    def test_faults_on_sensors_excluded_at_onset_are_not_scored(self):
        # B's undetected faults (i % 4 in (2, 3): 10 of its 20) marked as on a sensor B had
        # already excluded at the onset: B is then scored on the 10 others, all detected.
        rows = campaign_rows()
        for r in rows:
            r["excluded_at_onset"] = "1" if (r["config"] == "B" and r["fault"] == "1"
                                             and r["detected"] == "0") else "0"
        d = self.make_dir("excluded", rows, columns=COLUMNS + ["excluded_at_onset"])
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        table, _ = script_figures(d)
        self.assertEqual(table["B"], {"config": "B", "runs": "40", "faulty": "10",
                                      "detection": "1.000", "isolation_ok": "0.800",
                                      "fa_mission": "0.000", "median_delay_s": "2.850"})
        self.assertEqual(table["A"]["faulty"], "20")   # A's rows are all scored

    def test_mission_columns_give_the_insertion_scatter(self):
        # Mission columns on A's and B's rows (C's are empty: a monitor): the scatter is
        # written, with each flying configuration's success count in its legend; without the
        # columns (the test above) it is not.
        rows = campaign_rows()
        mission = ["inserted", "insertion_by", "perigee_err_m", "apogee_err_m",
                   "inclination_err_deg", "margin_dv_m_s", "mission_success"]
        for r in rows:
            run = int(r["run"])
            if r["config"] == "C":
                r.update({k: "" for k in mission})
                continue
            inserted = run % 10 != 9
            err = (run - 20) * 500.0 if r["config"] == "A" else (run - 20) * 3000.0
            r.update({"inserted": "1" if inserted else "0",
                      "insertion_by": "guidance" if inserted else "",
                      "perigee_err_m": g(-err) if inserted else "",
                      "apogee_err_m": g(err) if inserted else "",
                      "inclination_err_deg": "0.001" if inserted else "",
                      "margin_dv_m_s": "100" if inserted else "",
                      "mission_success": "1" if inserted and abs(err) <= 5000.0 else "0"})
        summary = {"campaign": "m", "configurations": [{"name": c} for c in "ABC"],
                   "mission_tolerances": {"perigee_alt_m": 5000.0, "apogee_alt_m": 5000.0,
                                          "inclination_deg": 0.05}}
        d = self.make_dir("mission", rows, summary=summary, columns=COLUMNS + mission)
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        self.assert_png(os.path.join(d, "plots", "mc_insertion_scatter.png"))
        paths = output_paths(r.stdout)
        self.assertIn(os.path.join(d, "plots", "mc_insertion_scatter.png"), paths)

    def test_full_campaign_default_out_dir(self):
        d = self.make_dir("full", campaign_rows())
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        self.assertIn("20 row(s) with status != ok ignored (failed: 20)", r.stderr)
        self.assertIn("without faulty runs", r.stderr)
        out = os.path.join(d, "plots")
        expected = ["mc_detection_vs_size_gyro_step.png", "mc_detection_vs_size_accel_step.png",
                    "mc_delay_hist.png", "mc_roc.png"]
        self.assertEqual(sorted(os.listdir(out)), sorted(expected))
        for name in expected:
            self.assert_png(os.path.join(out, name))
        rows, order = script_figures(d)
        paths = output_paths(r.stdout)
        self.assertEqual(order, ["A", "B", "C"])   # campaign (first-appearance) order
        self.assert_known_rates(rows)
        self.assertEqual(sorted(paths), sorted(os.path.join(out, n) for n in expected))

    def test_binary_plot_of_a_campaign_directory(self):
        # `rocketsim plot` on a directory with runs.csv runs its embedded copy of the script
        # (and of plot_common.py), here from a directory without plots/: the same PNGs and
        # messages as the script run from its file.
        if not BINARY:
            self.skipTest("ROCKETSIM_BINARY not set")
        d = self.make_dir("binary", campaign_rows(ramp=True))
        file_out, bin_out = os.path.join(self.tmp, "binary_file"), os.path.join(self.tmp,
                                                                             "binary_bin")
        f = run_script([d, "--out", file_out])
        cwd = os.path.join(self.tmp, "binary_cwd")
        os.makedirs(cwd)
        r = subprocess.run([BINARY, "plot", d, "--out", bin_out], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, universal_newlines=True, cwd=cwd, timeout=300)
        self.assertEqual((r.returncode, f.returncode), (0, 0), r.stderr + f.stderr)
        self.assertTrue(r.stderr.endswith(f.stderr), r.stderr)   # after rocketsim's own notes
        # The PNG paths follow the last blank line.
        self.assertEqual(r.stdout.rsplit("\n\n", 1)[-1],
                         f.stdout.rsplit("\n\n", 1)[-1].replace(file_out, bin_out))
        self.assertEqual(sorted(os.listdir(bin_out)), sorted(os.listdir(file_out)))
        for name in os.listdir(bin_out):
            self.assert_png(os.path.join(bin_out, name))
            with open(os.path.join(bin_out, name), "rb") as a, \
                    open(os.path.join(file_out, name), "rb") as b:
                self.assertTrue(a.read() == b.read(), "%s differs" % name)
        self.assertEqual(os.listdir(cwd), [])

    def test_stdin_out_option_summary_order_and_ramps(self):
        # As `rocketsim` would run it: /usr/bin/python3 - DIR --out OUT, script on stdin.
        rows = campaign_rows(ramp=True)
        rows.sort(key=lambda x: (x["config"] != "C", -int(x["run"])))   # streamed out of order
        summary = {"campaign": "synthetic", "runs": N_RUNS,
                   "configurations": [{"name": "C"}, {"name": "B"}, {"name": "A"}]}
        d = self.make_dir("stdin", rows, summary=summary,
                          tail="41,A,1041,1,0,,0,,0")   # a row being written: no newline
        out = os.path.join(self.tmp, "stdin_out", "nested")
        r = run_script([d, "--out", out], stdin_script=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("unterminated last line", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(d, "plots")))
        expected = ["mc_detection_vs_size_%s.png" % k for k in
                    ("gyro_step", "gyro_ramp", "accel_step", "accel_ramp")]
        expected += ["mc_delay_hist.png", "mc_roc.png"]
        self.assertEqual(sorted(os.listdir(out)), sorted(expected))
        for name in expected:
            self.assert_png(os.path.join(out, name))
        table, order = script_figures(d)
        paths = output_paths(r.stdout)
        self.assertEqual(order, ["C", "B", "A"])   # summary.json's configuration order
        self.assertEqual(len(paths), len(expected))
        self.assert_known_rates(table)   # the rates do not depend on the fault types

    def test_continuous_sizes_and_bins_option(self):
        rows = campaign_rows(jitter=True)   # 10 runs, 10 sizes per channel: 4 log bins
        d = self.make_dir("bins", rows, summary="{ not json")
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("warning: cannot read", r.stderr)   # a broken summary.json is ignored
        self.assert_png(os.path.join(d, "plots", "mc_detection_vs_size_gyro_step.png"))
        self.assert_known_rates(script_figures(d)[0])
        out = os.path.join(self.tmp, "bins_out")
        r = run_script([d, "--bins", "3", "--out", out])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_png(os.path.join(out, "mc_detection_vs_size_accel_step.png"))
        r = run_script([d, "--bins", "0"])
        self.assert_one_line_error(r, "--bins")

    def test_fault_free_campaign(self):
        d = self.make_dir("fault_free", campaign_rows(with_faults=False))
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("no faulty runs", r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        out = os.path.join(d, "plots")
        self.assertEqual(os.listdir(out), [])   # size, delay and ROC figures all skipped
        rows, order = script_figures(d)
        paths = output_paths(r.stdout)
        self.assertEqual(paths, [])
        self.assertEqual(order, ["A", "B", "C"])
        self.assertEqual([rows["A"][k] for k in STATS_KEYS[1:]],
                         ["40", "0", "-", "-", "0.100", "-"])
        self.assertEqual(rows["C"]["fa_mission"], "0.050")   # runs 0 and 2 of 40
        self.assertEqual(rows["B"]["fa_mission"], "0.000")

    def test_empty_cells_and_wrong_width_lines(self):
        rows = campaign_rows()
        for x in rows:
            if x["config"] == "B":
                x["peak_fault_free"] = ""            # missing peaks: left out of the ROC
                x["peak_after_fault"] = ""
        d = self.make_dir("cells", rows)
        with open(os.path.join(d, "runs.csv"), "a") as f:
            f.write("99,A,1\n")                       # too few fields
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("wrong field count", r.stderr)
        self.assert_png(os.path.join(d, "plots", "mc_roc.png"))
        self.assert_known_rates(script_figures(d)[0])

    def test_missing_runs_csv(self):
        d = self.make_dir("no_runs")
        r = run_script([d])
        self.assert_one_line_error(r, "runs.csv", d)
        self.assertFalse(os.path.exists(os.path.join(d, "plots")))
        r = run_script([d], stdin_script=True)
        self.assert_one_line_error(r, "runs.csv")

    def test_missing_dir(self):
        missing = os.path.join(self.tmp, "does_not_exist")
        r = run_script([missing])
        self.assert_one_line_error(r, missing)

    def test_unusable_runs_csv(self):
        d = self.make_dir("empty")
        open(os.path.join(d, "runs.csv"), "w").close()
        self.assert_one_line_error(run_script([d]), "empty")
        d = self.make_dir("header_only", [])
        self.assert_one_line_error(run_script([d]), "no data rows")
        d = self.make_dir("no_config_col", campaign_rows(), columns=[c for c in COLUMNS
                                                                     if c != "config"])
        self.assert_one_line_error(run_script([d]), "config")
        rows = campaign_rows()
        for x in rows:
            x["status"] = "failed"
        d = self.make_dir("all_failed", rows)
        self.assert_one_line_error(run_script([d]), "no usable rows")
        self.assertFalse(os.path.exists(os.path.join(d, "plots")))

    def test_missing_matplotlib(self):
        d = self.make_dir("nompl", campaign_rows())
        fake = os.path.join(self.tmp, "fake_site")
        os.makedirs(fake, exist_ok=True)
        with open(os.path.join(fake, "matplotlib.py"), "w") as f:
            f.write("raise ImportError('No module named matplotlib (test stub)')\n")
        env = dict(os.environ)
        env["PYTHONPATH"] = fake + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH")
                                    else "")
        r = run_script([d], env=env)
        self.assert_one_line_error(r, "matplotlib is not available to /usr/bin/python3")
        self.assertFalse(os.path.exists(os.path.join(d, "plots")))

    def test_wilson_and_percentile(self):
        m = load_module()
        p, lo, hi = m.wilson(5, 10)
        self.assertEqual(p, 0.5)
        self.assertAlmostEqual(lo, 0.236593, places=6)
        self.assertAlmostEqual(hi, 0.763407, places=6)
        p, lo, hi = m.wilson(0, 20)
        self.assertEqual((p, lo), (0.0, 0.0))
        self.assertAlmostEqual(hi, 0.161125, places=6)
        p, lo, hi = m.wilson(20, 20)
        self.assertEqual((p, hi), (1.0, 1.0))
        self.assertAlmostEqual(lo, 0.838875, places=6)
        for n in range(1, 201):   # the interval holds the rate exactly (no rounding past it)
            for k in range(n + 1):
                p, lo, hi = m.wilson(k, n)
                self.assertTrue(0.0 <= lo <= p <= hi <= 1.0, (k, n, lo, p, hi))
                self.assertEqual(lo == 0.0, k == 0, (k, n))
                self.assertEqual(hi == 1.0, k == n, (k, n))
        p, lo, hi = m.wilson(0, 0)
        self.assertTrue(p != p and lo == 0.0 and hi == 1.0)
        self.assertAlmostEqual(m.percentile([4, 1, 3, 2], 50), 2.5)
        self.assertAlmostEqual(m.percentile(list(range(1, 21)), 95), 19.05)
        self.assertTrue(m.percentile([], 50) != m.percentile([], 50))

    def test_outcomes_against_size_in_min_step_from_the_summary(self):
        # summary.json's by_fault_size: three bins, A with a POD fit and mission outcomes, B
        # without a fit. One figure per type, three panels on log x axes, one marker series
        # per configuration with Wilson error bars, the fit curve for A only.
        def rate(k, n):
            p, lo, hi = load_module().wilson(k, n)
            return {"k": k, "n": n, "rate": p if n else None, "ci95": [lo, hi]}
        edges = [0.3, 1.0, 3.0, 10.0]

        def bins(ks, with_mission):
            return [{"size_min_step": [edges[i], edges[i + 1]], "detected": rate(k, 10),
                     "correct_isolation": rate(max(k - 1, 0), 10),
                     "mission_success": rate(k, 10) if with_mission else None,
                     "detection_delay_median_s": 0.5} for i, k in enumerate(ks)]
        pod_a = {"defined": True, "why": None, "n": 30, "hits": 17, "b0": 0.0, "b1": 2.0,
                 "a50_min_step": 1.0, "a50_ci95_min_step": [0.7, 1.4],
                 "a90_min_step": 3.0, "a90_ci95_min_step": [2.0, 4.5]}
        pod_b = {"defined": False, "why": "all hits", "n": 30, "hits": 30}
        summary = {"campaign": "sizes", "mission_tolerances": {"perigee_alt_m": 5000.0},
                   "configurations": [
                       {"name": "A", "by_fault_size": [{"fault_type": "step",
                                                        "bins": bins([2, 6, 9], True),
                                                        "pod": pod_a}]},
                       {"name": "B", "by_fault_size": [{"fault_type": "step",
                                                        "bins": bins([10, 10, 10], False),
                                                        "pod": pod_b}]}]}
        d = self.make_dir("sizes", campaign_rows(), summary=summary)
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        png = os.path.join(d, "plots", "mc_outcomes_vs_size_min_step_step.png")
        self.assertIn(png, output_paths(r.stdout))
        self.assert_png(png)
        m = load_module()
        np_, plt = m.import_plotting()
        figs = []
        m.save = lambda fig, path, plt_, written: (figs.append(fig), written.append(path))
        written = []
        entries = m.size_figures(summary)["step"]
        self.assertTrue(m.plot_outcomes_vs_size(d, summary, "step", entries, np_, plt, written))
        axes = figs[0].axes
        self.assertEqual([a.get_title() for a in axes],
                         ["P(detect)", "P(correct isolation)", "P(mission success)"])
        for a in axes:
            self.assertEqual(a.get_xscale(), "log")
            self.assertEqual(a.get_xlabel(), "fault size [min_step]")
        self.assertEqual(len(axes[0].containers), 2)   # A's and B's error bars
        self.assertEqual(len(axes[2].containers), 1)   # only A has mission outcomes
        markers = {c.lines[0].get_marker() for c in axes[0].containers}
        self.assertEqual(len(markers), 2)              # distinct markers
        curves = [ln for ln in axes[0].get_lines() if len(ln.get_xdata()) >= 100]
        self.assertEqual(len(curves), 1)               # the POD fit of A only
        y = curves[0].get_ydata()
        x = curves[0].get_xdata()
        self.assertAlmostEqual(float(np_.interp(1.0, x, y)), 0.5, places=2)  # a50 = 1
        labels = [c.get_label() for c in axes[0].containers]
        self.assertIn("a50 1 [0.7, 1.4]", labels[0])
        plt.close("all")


def main():
    verbosity = 2 if "-v" in sys.argv[1:] else 1
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(PlotMonteCarloTest)
    result = unittest.TextTestRunner(stream=sys.stdout, verbosity=verbosity).run(suite)
    failed = len(result.failures) + len(result.errors) + len(result.unexpectedSuccesses)
    passed = result.testsRun - failed - len(result.skipped)
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 and result.testsRun > 0 else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Tests for plots/compare_runs.py and `rocketsim compare` (standard library only).

Run:  /usr/bin/python3 tests/plots/test_compare_runs.py [-v]
Builds synthetic run directories (small fdi_<channel>.csv, summary.json, events.csv) in a
temporary directory, runs the compare script as a subprocess with /usr/bin/python3 and
checks exit codes, stderr, the PNGs written and the table on stdout. With the environment
variable ROCKETSIM_BINARY (ctest sets it) the `rocketsim compare` subcommand is checked too.
Prints a final line "N passed, M failed" and exits non-zero on any failure.
"""

import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.normpath(os.path.join(HERE, "..", "..", "plots", "compare_runs.py"))
PYTHON = "/usr/bin/python3"
BINARY = os.environ.get("ROCKETSIM_BINARY", "")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 20000   # an 11x6.5 in, 120 dpi figure with several noisy curves is far larger
MISSING_MPL_MSG = ("rocketsim compare: matplotlib is not available to /usr/bin/python3: "
                   "apt-get install python3-matplotlib")
TABLE_HEADER = ["run", "channel", "onset_s", "detected_s", "delay_s", "isolated",
                "peak_fd_star"]
ONSET = 30.0
RATE_HZ = 20.0
DURATION_S = 60.0


def fmt(x):
    return "nan" if isinstance(x, float) and math.isnan(x) else "%.10g" % x


def write_fdi(run_dir, channel, fault=None, detected=None, seed=1, n=6):
    """fdi_<channel>.csv with the columns the monitor writes (FD* chi-square noise; with a
    fault FD* jumps at the onset and drops after the detection, when the sensor is
    isolated). Returns (t, fd_star) as written (after the %.10g round trip)."""
    rng = random.Random(seed)
    m = n - 3
    header = (["t_s"] + ["p_%d" % i for i in range(1, m + 1)]
              + ["p_star_%d" % i for i in range(1, m + 1)] + ["fd", "fd_star", "threshold"]
              + ["fi_%d" % j for j in range(1, n + 1)] + ["fi_star_%d" % j for j in range(1, n + 1)]
              + ["alarm_raw", "alarm_comp", "alarm", "isolated_sensor", "n_trusted",
                 "trusted_mask", "e_hat_norm", "state"])
    ts, fds = [], []
    lines = [",".join(header)]
    for k in range(int(DURATION_S * RATE_HZ)):
        t = k / RATE_HZ
        faulty = fault is not None and t >= ONSET and (detected is None or t <= detected)
        isolated = fault is not None and detected is not None and t > detected
        mm = m - 1 if isolated else m
        fd_star = sum(rng.gauss(0, 1) ** 2 for _ in range(mm))
        if faulty:
            fd_star += 40.0 + 400.0 * (seed % 5 + 1) * math.exp(-(t - ONSET))
        fd = fd_star + 20.0 * (1.0 + math.sin(t / 3.0))
        thr = 13.82 if isolated else 16.27
        fd_star = float(fmt(fd_star))
        ts.append(t)
        fds.append(fd_star)
        p = [rng.gauss(0, 1) for _ in range(m)]
        ps = [rng.gauss(0, 1) for _ in range(m)]
        fi = [rng.random() * fd for _ in range(n)]
        fis = [rng.random() * fd_star for _ in range(n)]
        alarm = int(fd_star > thr)
        iso = fault if detected is not None and abs(t - detected) < 0.5 / RATE_HZ else 0
        row = ([t] + p + ps + [fd, fd_star, thr] + fi + fis
               + [int(fd > thr), alarm, alarm, iso, n - (1 if isolated else 0), 63, 1e-4,
                  1 if isolated else 0])
        lines.append(",".join(fmt(v) for v in row))
    with open(os.path.join(run_dir, "fdi_%s.csv" % channel), "w") as f:
        f.write("\n".join(lines) + "\n")
    return ts, fds


def write_summary(run_dir, fault_channel="accel", sensor=1, detected=None, regressors=None,
                  channels=("accel",), scenario="synthetic_step"):
    """summary.json as scenarios/runner.cpp writes it (fault spec under imu.faults, the
    FDI scoring under faults[], the channel end states under fdi.<channel>)."""
    s = {"scenario": scenario, "status": "ok", "duration_s": DURATION_S,
         "imu": {"rate_hz": RATE_HZ, "faults": []}}
    if fault_channel:
        s["imu"]["faults"].append({"channel": fault_channel, "sensor": sensor, "type": "step",
                                   "onset_s": ONSET, "end_s": None, "magnitude_si": 0.0049})
        det = ({"detected_s": detected, "delay_s": detected - ONSET, "isolated_sensor": sensor}
               if detected is not None else
               {"detected_s": None, "delay_s": None, "isolated_sensor": None})
        s["faults"] = [{"channel": fault_channel, "sensor": sensor, "type": "step",
                        "onset_s": ONSET, "raw": det, "compensated": det,
                        "isolation": ({"t_s": detected, "sensor": sensor}
                                      if detected is not None else None)}]
    if regressors is not None:
        s["fdi"] = {}
        for c in channels:
            s["fdi"][c] = {"state": "nominal", "n_trusted": 6, "excluded_sensors": [],
                           "decide": "compensated"}
            if regressors.get(c):
                s["fdi"][c]["regressor"] = regressors[c]
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(s, f, indent=2)


def write_events(run_dir, channel="accel", sensor=1):
    with open(os.path.join(run_dir, "events.csv"), "w") as f:
        f.write("t_s,event,detail\n0,ignition,stage1\n%g,fault_start,%s %d step\n"
                % (ONSET, channel, sensor))


def parse_output(stdout):
    """(table rows as dicts, PNG paths). The table ends at the first blank line."""
    lines = stdout.splitlines()
    blank = lines.index("")
    table, paths = lines[:blank], [x for x in lines[blank + 1:] if x]
    assert table[0].split() == TABLE_HEADER, table[0]
    rows = []
    for line in table[1:]:
        w = line.split()
        rows.append(dict(zip(TABLE_HEADER, [" ".join(w[:-6])] + w[-6:])))
    return rows, paths


def run_script(args, env=None, cwd=None):
    return subprocess.run([PYTHON, SCRIPT] + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True, env=env, cwd=cwd,
                          timeout=300)


class CompareRunsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="rocketsim_compare_test_")

    @classmethod
    def tearDownClass(cls):
        if os.environ.get("ROCKETSIM_KEEP_PLOT_TEST"):
            sys.stderr.write("kept %s\n" % cls.tmp)
        else:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def make_run(self, name, detected, regressor=None, seed=1, gyro=False, fault=True):
        """A run of the accelerometer step at 30 s; returns (dir, t, fd_star of accel)."""
        d = os.path.join(self.tmp, name)
        os.makedirs(d)
        channels = ("gyro", "accel") if gyro else ("accel",)
        regs = {c: regressor for c in channels} if regressor is not None else None
        write_summary(d, fault_channel="accel" if fault else None, detected=detected,
                      regressors=regs, channels=channels)
        write_events(d)
        t, fds = write_fdi(d, "accel", fault=1 if fault else None, detected=detected, seed=seed)
        if gyro:
            write_fdi(d, "gyro", seed=seed + 100)
        return d, t, fds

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

    @staticmethod
    def peak(t, fds):
        return max(v for ti, v in zip(t, fds) if ti >= ONSET)

    def test_three_regressors_default_out_dir(self):
        delays = {"ls": 0.45, "model": 1.1, "truth": 0.05}
        runs = {}
        for i, reg in enumerate(("ls", "model", "truth")):
            runs[reg] = self.make_run("reg_%s" % reg, ONSET + delays[reg], regressor=reg,
                                      seed=i + 1)
        r = run_script([runs[k][0] for k in ("ls", "model", "truth")])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stderr, "")
        out = os.path.join(runs["ls"][0], "compare")   # default: FIRST_RUN_DIR/compare
        self.assertEqual(os.listdir(out), ["compare_accel.png"])   # no gyro file: no gyro PNG
        self.assert_png(os.path.join(out, "compare_accel.png"))
        rows, paths = parse_output(r.stdout)
        self.assertEqual(paths, [os.path.join(out, "compare_accel.png")])
        self.assertEqual([x["run"] for x in rows],
                         ["reg_ls (ls)", "reg_model (model)", "reg_truth (truth)"])
        for row, reg in zip(rows, ("ls", "model", "truth")):
            self.assertEqual(row["channel"], "accel")
            self.assertEqual(row["onset_s"], "30.000")
            self.assertEqual(row["detected_s"], "%.3f" % (ONSET + delays[reg]))
            self.assertAlmostEqual(float(row["delay_s"]), delays[reg], places=6)
            self.assertEqual(row["delay_s"], "%.3f" % delays[reg])
            self.assertEqual(row["isolated"], "1")
            _, t, fds = runs[reg]
            self.assertEqual(row["peak_fd_star"], "%.4g" % self.peak(t, fds))

    def test_both_channels_raw_out_option_and_missing_channel(self):
        a, _, _ = self.make_run("both_a", ONSET + 0.3, regressor="ls", gyro=True)
        b, _, _ = self.make_run("both_b", None, regressor="truth", seed=7)   # no gyro file
        out = os.path.join(self.tmp, "both_out", "nested")
        r = run_script([a, b, "--out", out, "--raw"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("fdi_gyro.csv", r.stderr)   # b is left out of the gyro comparison
        self.assertEqual(sorted(os.listdir(out)), ["compare_accel.png", "compare_gyro.png"])
        for name in ("compare_accel.png", "compare_gyro.png"):
            self.assert_png(os.path.join(out, name))
        self.assertFalse(os.path.exists(os.path.join(a, "compare")))
        rows, paths = parse_output(r.stdout)
        self.assertEqual(len(paths), 2)
        by = {(x["run"], x["channel"]): x for x in rows}
        self.assertEqual(sorted(by), sorted([("both_a (ls)", "gyro"), ("both_a (ls)", "accel"),
                                             ("both_b (truth)", "accel")]))
        gyro = by[("both_a (ls)", "gyro")]   # no gyro fault: fault columns empty
        self.assertEqual([gyro[k] for k in TABLE_HEADER[2:]], ["-"] * 5)
        self.assertEqual(by[("both_a (ls)", "accel")]["delay_s"], "0.300")
        undetected = by[("both_b (truth)", "accel")]
        self.assertEqual(undetected["onset_s"], "30.000")
        self.assertEqual([undetected[k] for k in ("detected_s", "delay_s", "isolated")],
                         ["-", "-", "-"])
        self.assertNotEqual(undetected["peak_fd_star"], "-")

    def test_labels_without_regressor_and_same_names(self):
        d1 = os.path.join(self.tmp, "lab1", "run")
        d2 = os.path.join(self.tmp, "lab2", "run")
        for d, det in ((d1, ONSET + 0.2), (d2, ONSET + 0.7)):
            os.makedirs(d)
            write_summary(d, detected=det)            # no fdi section: label = directory name
            write_fdi(d, "accel", fault=1, detected=det)
        r = run_script([d1, d2, "--out", os.path.join(self.tmp, "lab_out")])
        self.assertEqual(r.returncode, 0, r.stderr)
        rows, _ = parse_output(r.stdout)
        self.assertEqual([x["run"] for x in rows], ["lab1/run", "lab2/run"])
        self.assertEqual([x["delay_s"] for x in rows], ["0.200", "0.700"])

    def test_time_window(self):
        d, _, _ = self.make_run("window", ONSET + 0.5, regressor="ls")
        out = os.path.join(self.tmp, "window_out")
        r = run_script([d, "--tmin", "28", "--tmax", "33", "--out", out])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_png(os.path.join(out, "compare_accel.png"))
        r = run_script([d, "--tmin", "33", "--tmax", "28", "--out", out])
        self.assert_one_line_error(r, "--tmax")

    def test_missing_run_dir(self):
        d, _, _ = self.make_run("present", ONSET + 0.1)
        missing = os.path.join(self.tmp, "does_not_exist")
        r = run_script([d, missing])
        self.assert_one_line_error(r, "run directory not found", missing)
        self.assertFalse(os.path.exists(os.path.join(d, "compare")))

    def test_dir_without_summary(self):
        d, _, _ = self.make_run("has_summary", ONSET + 0.1)
        bare = os.path.join(self.tmp, "no_summary")
        os.makedirs(bare)
        write_fdi(bare, "accel")
        r = run_script([d, bare])
        self.assert_one_line_error(r, "summary.json", bare)
        self.assertFalse(os.path.exists(os.path.join(d, "compare")))

    def test_bad_summary_json(self):
        d = os.path.join(self.tmp, "bad_json")
        os.makedirs(d)
        with open(os.path.join(d, "summary.json"), "w") as f:
            f.write("{ not json")
        write_fdi(d, "accel")
        r = run_script([d])
        self.assert_one_line_error(r, "summary.json")

    def test_no_fdi_files(self):
        d = os.path.join(self.tmp, "no_fdi")
        os.makedirs(d)
        write_summary(d, fault_channel=None)
        r = run_script([d])
        self.assert_one_line_error(r, "fdi_gyro.csv")
        self.assertFalse(os.path.exists(os.path.join(d, "compare")))

    def test_files_of_another_run_are_refused(self):
        d, _, _ = self.make_run("mixed", detected=30.0)
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        s["run"] = {"id": "0123456789abcdef"}
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump(s, f)
        for name in ("events.csv",):
            p = os.path.join(d, name)
            with open(p) as f:
                t = f.read()
            with open(p, "w") as f:
                f.write("# rocketsim run_id=0123456789abcdef\n" + t)
        path = os.path.join(d, "fdi_accel.csv")
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write("# rocketsim run_id=fedcba9876543210 scenario=synthetic_step seed=1\n" + text)
        r = run_script([d])
        self.assert_one_line_error(r, "fdi_accel.csv: run id fedcba9876543210, but summary.json has 0123456789abcdef")
        # The same id everywhere: accepted, and the comment line is not read as the header.
        with open(path, "w") as f:
            f.write("# rocketsim run_id=0123456789abcdef scenario=synthetic_step seed=1\n" + text)
        r = run_script([d, "--out", os.path.join(self.tmp, "mixed_ok")])
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_missing_matplotlib(self):
        d, _, _ = self.make_run("nompl", ONSET + 0.1)
        fake = os.path.join(self.tmp, "fake_site")
        os.makedirs(fake, exist_ok=True)
        with open(os.path.join(fake, "matplotlib.py"), "w") as f:
            f.write("raise ImportError('No module named matplotlib (test stub)')\n")
        env = dict(os.environ)
        env["PYTHONPATH"] = fake + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH")
                                    else "")
        r = run_script([d], env=env)
        self.assert_one_line_error(r)
        self.assertEqual(r.stderr.strip(), MISSING_MPL_MSG)
        self.assertFalse(os.path.exists(os.path.join(d, "compare")))

    # `rocketsim compare` (the embedded copy of the script and of its helper modules behind
    # the CLI11 subcommand), run from the temporary directory: no plots/ there.
    def binary(self, args):
        if not BINARY:
            self.skipTest("ROCKETSIM_BINARY not set")
        return subprocess.run([BINARY, "compare"] + list(args), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, universal_newlines=True, cwd=self.tmp,
                              timeout=300)

    def test_binary_compare(self):
        a, _, _ = self.make_run("bin a", ONSET + 0.25, regressor="ls")   # a space in the path
        b, _, _ = self.make_run("bin'b", ONSET + 0.6, regressor="truth", seed=3)
        out = os.path.join(self.tmp, "bin_out")
        r = self.binary([a, b, "--out", out, "--raw"])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_png(os.path.join(out, "compare_accel.png"))
        rows, _ = parse_output(r.stdout)
        self.assertEqual([(x["run"], x["delay_s"]) for x in rows],
                         [("bin a (ls)", "0.250"), ("bin'b (truth)", "0.600")])

    def test_binary_bad_inputs(self):
        d, _, _ = self.make_run("bin_ok", ONSET + 0.1)
        missing = os.path.join(self.tmp, "bin_missing")
        r = self.binary([d, missing])
        self.assert_one_line_error(r, "rocketsim compare", missing)
        bare = os.path.join(self.tmp, "bin_bare")
        os.makedirs(bare)
        r = self.binary([bare])
        self.assert_one_line_error(r, "summary.json", bare)
        r = self.binary([])
        self.assertEqual(r.returncode, 2)   # CLI11: run_dirs is required
        self.assertFalse(os.path.exists(os.path.join(d, "compare")))


def main():
    verbosity = 2 if "-v" in sys.argv[1:] else 1
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(CompareRunsTest)
    result = unittest.TextTestRunner(stream=sys.stdout, verbosity=verbosity).run(suite)
    failed = len(result.failures) + len(result.errors) + len(result.unexpectedSuccesses)
    passed = result.testsRun - failed - len(result.skipped)
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 and result.testsRun > 0 else 1


if __name__ == "__main__":
    sys.exit(main())

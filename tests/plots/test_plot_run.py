#!/usr/bin/python3
"""Tests for plots/plot_run.py (self-contained; standard library only).

Run:  /usr/bin/python3 tests/plots/test_plot_run.py [-v]
Builds synthetic run directories in a temporary directory, runs the plot script as a
subprocess with /usr/bin/python3 and checks exit codes, stderr and the PNGs written. The
script fed on stdin as the rocketsim binary feeds it, and, with the environment variable
ROCKETSIM_BINARY (ctest sets it), `rocketsim plot` on a run the binary flies, must write
the same PNGs as the script run from its file.
Prints a final line "N passed, M failed" and exits non-zero on any failure.
"""

import csv
import json
import math
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

sys.dont_write_bytecode = True   # no __pycache__ in the source tree
from embedded_script import stdin_program   # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.normpath(os.path.join(HERE, "..", "..", "plots", "plot_run.py"))
PYTHON = "/usr/bin/python3"
BINARY = os.environ.get("ROCKETSIM_BINARY", "")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 20000   # a 10x7 in, 120 dpi figure with curves is far larger
MISSING_MPL_MSG = ("rocketsim plot: matplotlib is not available to /usr/bin/python3: "
                   "apt-get install python3-matplotlib")

TRAJ_COLUMNS = ["t_s", "alt_m", "speed_m_s", "mach", "qbar_Pa", "yaw_deg", "pitch_deg",
                "roll_deg", "omega_x_rad_s", "omega_y_rad_s", "omega_z_rad_s", "f_imu_x_m_s2",
                "f_imu_y_m_s2", "f_imu_z_m_s2", "f_imu_g", "mass_kg", "thrust_N",
                "alpha_total_deg", "lat_deg"]  # plus one column the script does not use


def fmt(x):
    return "nan" if isinstance(x, float) and math.isnan(x) else "%.10g" % x


RUN_ID_LINE = "# rocketsim run_id=0123456789abcdef scenario=synthetic seed=1 version=0.1.0"


def write_csv(path, header, rows, run_id=True):
    with open(path, "w") as f:
        if run_id:  # what rocketsim writes first
            f.write(RUN_ID_LINE + "\n")
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(fmt(v) for v in r) + "\n")


def write_trajectory(run_dir, n_rows=400, dt=0.5):
    rows = []
    for k in range(n_rows):
        t = k * dt
        burn1 = t < 100.0
        thrust = 1.2e6 if burn1 else (2.0e5 if t > 105.0 else 0.0)
        mass = (8.0e4 - 600.0 * t) if burn1 else max(1.5e4 - 50.0 * (t - 105.0), 6.0e3)
        alt = 0.5 * 15.0 * t * t if t < 60 else 27000.0 + 900.0 * (t - 60.0)
        speed = 15.0 * t if t < 60 else 900.0 + 25.0 * (t - 60.0)
        sound = 340.0 - 0.003 * min(alt, 11000.0)
        rho = 1.225 * math.exp(-alt / 8500.0)
        pitch = 90.0 - min(t, 150.0) * 0.45
        roll = ((t * 3.0 + 180.0) % 360.0) - 180.0  # wraps at +-180 deg
        wx = math.radians(3.0)
        wy = math.radians(-0.45 + 0.3 * math.sin(t / 7.0))
        wz = math.radians(0.2 * math.sin(t / 11.0))
        fx = thrust / mass
        fy = 0.05 * math.sin(t / 5.0)
        fz = 0.1 * math.cos(t / 9.0)
        g = math.sqrt(fx * fx + fy * fy + fz * fz) / 9.80665
        alpha = 2.0 * math.exp(-((t - 55.0) / 15.0) ** 2)
        rows.append([t, alt, speed, speed / sound, 0.5 * rho * speed * speed, 90.0, pitch, roll,
                     wx, wy, wz, fx, fy, fz, g, mass, thrust, alpha, 28.5])
    write_csv(os.path.join(run_dir, "trajectory.csv"), TRAJ_COLUMNS, rows)


def write_events(run_dir, faults=()):
    lines = [RUN_ID_LINE, "t_s,event,detail", "0,ignition,stage1", "100,burnout,stage1",
             "101,separation,stage1", "105,ignition,stage2"]
    for channel, sensor, onset in faults:
        lines.append("%g,fault_start,%s %d step" % (onset, channel, sensor))
        lines.append("%g,fdi_alarm,\"%s, FD* above threshold\"" % (onset + 0.2, channel))
        lines.append("%g,fdi_isolation,%s %d" % (onset + 0.5, channel, sensor))
    with open(os.path.join(run_dir, "events.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")


def write_summary(run_dir, faults=(), decide=None):
    """decide: {channel: 'raw' | 'compensated'} for summary.json fdi.<channel>.decide."""
    s = {"run": {"id": "0123456789abcdef", "scenario": "synthetic", "seed": 1},
         "scenario": "synthetic", "status": "ok",
         "imu": {"rate_hz": 100.0,
                 "faults": [{"channel": c, "sensor": j, "type": "step", "onset_s": onset,
                             "end_s": None, "magnitude_si": 0.0049}
                            for c, j, onset in faults]}}
    if decide:
        s["fdi"] = {c: {"state": "Reconfigured", "decide": d, "regressor": "ls"}
                    for c, d in decide.items()}
    with open(os.path.join(run_dir, "summary.json"), "w") as f:
        json.dump(s, f, indent=2)


def chi2(rng, dof):
    return sum(rng.gauss(0.0, 1.0) ** 2 for _ in range(dof))


def write_fdi(run_dir, channel, n_sensors=6, fault_sensor=None, onset=30.0, rate_hz=20.0,
              duration_s=60.0, seed=1, faults=None, settle_s=1.0):
    """A per-tick FDI file. Each fault (sensor, onset) makes FD* step ~20x the threshold
    at its onset (decaying), the alarm follows within 0.2 s, the isolation of the sensor
    0.5 s after the onset (then n_trusted - 1, the last p and its FI NaN). FD* is large
    during the first settle_s (the filter converging, settling = 1). faults defaults to
    [(fault_sensor, onset)] when fault_sensor is given."""
    if faults is None:
        faults = [(fault_sensor, onset)] if fault_sensor is not None else []
    rng = random.Random(seed)
    n = n_sensors
    header = (["t_s"] + ["p_%d" % i for i in (1, 2, 3)] + ["p_star_%d" % i for i in (1, 2, 3)]
              + ["fd", "fd_star", "threshold"] + ["fi_%d" % j for j in range(1, n + 1)]
              + ["fi_star_%d" % j for j in range(1, n + 1)]
              + ["alarm_raw", "alarm_comp", "alarm", "isolated_sensor", "n_trusted",
                 "trusted_mask", "e_hat_norm", "state", "settling"])
    sigma = 5e-6 * 9.80665 if channel == "accel" else 4.8e-8
    rows = []
    trusted = list(range(1, n + 1))
    alarm_hist = 0
    isolated = set()
    for k in range(int(duration_s * rate_hz)):
        t = k / rate_hz
        active = [(j, t0) for j, t0 in faults if t >= t0 and j not in isolated]
        m = len(trusted) - 3
        motion = 3.0 * (1.0 + math.sin(t / 4.0)) ** 2   # manoeuvre-dependent term
        p = [sigma * (rng.gauss(0, 1) + motion * (0.5 if i == 0 else 0.2)) for i in range(3)]
        ps = [sigma * rng.gauss(0, 1) for _ in range(3)]
        settling = int(t < settle_s)
        if settling:
            ps[0] += sigma * 40.0   # larger than any fault below: must not count
        for j, t0 in active:
            decay = math.exp(-(t - t0) / 8.0)
            ps[0] += sigma * (17.0 + j) * decay
            p[0] += sigma * 17.0
        for i in range(m, 3):
            p[i] = ps[i] = math.nan
        fd = sum(x * x for x in p[:m]) / sigma ** 2
        fds = sum(x * x for x in ps[:m]) / sigma ** 2
        thr = {3: 16.27, 2: 13.82}.get(m, math.nan)
        fi = [math.nan] * n
        fis = [math.nan] * n
        bad = {j for j, _ in active}
        for j in trusted:
            fi[j - 1] = chi2(rng, 1) + (0.3 * fd if j in bad else 0.1 * fd)
            fis[j - 1] = (0.9 * fds if j in bad else chi2(rng, 1) * 0.5)
        a_raw = int(fd > thr)
        a_comp = int(fds > thr)
        alarm_hist = ((alarm_hist << 1) | (a_comp and not settling)) & 0xF
        alarm = int(bin(alarm_hist).count("1") >= 3)
        iso = 0
        due = [(j, t0) for j, t0 in active if t >= t0 + 0.5]
        if alarm and due:
            iso = min(due, key=lambda f: f[1])[0]
            trusted.remove(iso)
            isolated.add(iso)
        mask = sum(1 << (j - 1) for j in trusted)
        state = 0 if len(trusted) == n else 1
        rows.append([t] + p + ps + [fd, fds, thr] + fi + fis
                    + [a_raw, a_comp, alarm, iso, len(trusted), mask, 1e-4 * (1 + t), state,
                       settling])
    write_csv(os.path.join(run_dir, "fdi_%s.csv" % channel), header, rows)


def read_csv_columns(path):
    """{column: [float]} of a csv written above ('#' lines skipped), independently of the
    script's reader."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header, data = rows[0], rows[1:]
    return {name: [float(r[i]) for r in data] for i, name in enumerate(header)}


def expected_fault_numbers(fdi_path, onset, stat="fd_star", pre_s=10.0):
    """Peak of stat over [onset, first isolation at or after onset] (settling rows left
    out) divided by the threshold, and by its maximum in the pre_s before the onset."""
    c = read_csv_columns(fdi_path)
    t, v, thr, st = c["t_s"], c[stat], c["threshold"], c["settling"]
    iso = [ti for ti, j in zip(t, c["isolated_sensor"]) if ti >= onset and j > 0.5]
    t_end = iso[0] if iso else onset + 10.0
    ok = [i for i in range(len(t)) if not (stat == "fd_star" and st[i] > 0.5)
          and math.isfinite(v[i])]
    after = [i for i in ok if onset <= t[i] <= t_end]
    before = [i for i in ok if onset - pre_s <= t[i] < onset]
    peak = max(v[i] for i in after)
    return {"peak_over_threshold": max(v[i] / thr[i] for i in after),
            "peak_over_pre": peak / max(v[i] for i in before), "isolated_s": t_end}


def png_description(path):
    """The JSON of a PNG's tEXt 'Description' chunk (what the figure says), or None."""
    with open(path, "rb") as f:
        data = f.read()
    pos = 8
    while pos + 8 <= len(data):
        length, ctype = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if ctype == b"tEXt":
            key, _, value = body.partition(b"\0")
            if key == b"Description":
                return json.loads(value.decode("latin-1"))
        elif ctype == b"iTXt":
            key, _, rest = body.partition(b"\0")
            if key == b"Description":
                flag, rest = rest[0], rest[2:]
                _, _, rest = rest.partition(b"\0")  # language
                _, _, text = rest.partition(b"\0")  # translated keyword
                return json.loads(zlib.decompress(text) if flag else text.decode("utf-8"))
        pos += 12 + length
    return None


def all_text(desc):
    out = [desc["suptitle"]] + desc["texts"] + desc["legend"]
    for ax in desc["axes"]:
        out += [ax["title"], ax["ylabel"], ax["xlabel"]] + ax["texts"]
    return "\n".join(out)


def printed_ratio(text, pattern):
    """(value, half a unit of its last printed digit) of the first 'pattern = Nx'."""
    m = re.search(pattern + r" = ([0-9]+(?:\.[0-9]+)?)x", text)
    if not m:
        return None, None
    s = m.group(1)
    decimals = len(s.split(".")[1]) if "." in s else 0
    return float(s), 0.5 * 10.0 ** -decimals


def panel(desc, stat):
    """The axes of a detection/zoom figure whose y label names stat ('FD' or 'FD*')."""
    for ax in desc["axes"]:
        if ax["ylabel"].split(" ")[0] == stat:
            return ax
    raise AssertionError("no %s panel in %r" % (stat, [a["ylabel"] for a in desc["axes"]]))


def run_script(args, env=None, cwd=None, stdin_script=False):
    if stdin_script:   # as `rocketsim` runs its embedded scripts: python3 - ARGS < program
        return subprocess.run([PYTHON, "-"] + list(args), input=stdin_program(SCRIPT),
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              universal_newlines=True, env=env, cwd=cwd, timeout=300)
    return subprocess.run([PYTHON, SCRIPT] + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, universal_newlines=True, env=env, cwd=cwd,
                          timeout=300)


class PlotRunTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="rocketsim_plot_test_")

    @classmethod
    def tearDownClass(cls):
        if os.environ.get("ROCKETSIM_KEEP_PLOT_TEST"):
            sys.stderr.write("kept %s\n" % cls.tmp)
        else:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def make_run(self, name, fdi=True, gyro=False, summary_faults=True, accel_faults=None,
                 gyro_faults=(), decide="compensated"):
        """accel_faults / gyro_faults: [(sensor, onset_s)]; decide: the summary's
        fdi.<channel>.decide (None: no fdi section, as older runs)."""
        d = os.path.join(self.tmp, name)
        os.makedirs(d)
        if accel_faults is None:
            accel_faults = [(1, 30.0)] if fdi else []
        faults = ([("accel", j, t0) for j, t0 in accel_faults]
                  + [("gyro", j, t0) for j, t0 in gyro_faults])
        write_trajectory(d)
        write_events(d, faults)
        channels = (["accel"] if fdi else []) + (["gyro"] if gyro else [])
        write_summary(d, faults if summary_faults else [],
                      {c: decide for c in channels} if decide else None)
        if fdi:
            write_fdi(d, "accel", faults=list(accel_faults))
        if gyro:   # N detected from the header
            write_fdi(d, "gyro", n_sensors=5, seed=2, faults=list(gyro_faults))
        return d

    def zoom(self, out, channel, k):
        path = os.path.join(out, "fdi_%s_fault%d_zoom.png" % (channel, k))
        self.assert_png(path)
        desc = png_description(path)
        self.assertIsNotNone(desc, "%s has no Description text chunk" % path)
        return desc

    def assert_not_shaded(self, desc, monitor):
        """No threshold-exceedance shading of the monitor statistic (its legend entry
        would name its flag column or read 'FD > threshold')."""
        flag = "alarm_raw" if monitor == "FD" else "alarm_comp"
        bad = [e for e in desc["legend"] if flag in e or e.startswith(monitor + " >")]
        self.assertEqual(bad, [], "monitor statistic %s shaded as alarms" % monitor)

    def check_zoom(self, d, out, channel, k, sensor, onset, stat="FD*", monitor="FD"):
        """The zoom figure of fault k: window around the onset up to past the isolation,
        the printed ratios equal to the ones computed here from the csv, the other
        statistic labelled monitor only."""
        desc = self.zoom(out, channel, k)
        fdi_path = os.path.join(d, "fdi_%s.csv" % channel)
        exp = expected_fault_numbers(fdi_path, onset, "fd_star" if stat == "FD*" else "fd")
        for ax in desc["axes"]:
            lo, hi = ax["xlim"]
            self.assertLess(lo, onset - 1.0, "zoom starts too late: %r" % ax["xlim"])
            self.assertGreater(hi, exp["isolated_s"] + 1.0, "zoom ends before the isolation")
            self.assertLess(hi - lo, 20.0, "not a zoom: %r" % ax["xlim"])
        text = all_text(desc)
        self.assertIn("%s %d step, onset %.2f s" % (channel, sensor, onset), text)
        self.assertIn("isolated %.2f s" % exp["isolated_s"], text)
        q = re.escape(stat)
        got, tol = printed_ratio(text, r"peak %s / threshold(?: [0-9.e+-]+)?" % q)
        self.assertIsNotNone(got, "no peak/threshold ratio in %r" % text)
        self.assertAlmostEqual(got, exp["peak_over_threshold"], delta=tol + 1e-9,
                               msg="peak %s / threshold" % stat)
        got, tol = printed_ratio(text, r"peak %s / max %s in [0-9.]+ s before onset" % (q, q))
        self.assertIsNotNone(got, "no before-onset ratio in %r" % text)
        self.assertAlmostEqual(got, exp["peak_over_pre"], delta=tol + 1e-9,
                               msg="peak %s / max before onset" % stat)
        mon = panel(desc, monitor)
        self.assertIn("monitor only: decisions use %s" % stat, mon["title"])
        self.assertIn("monitor only", mon["ylabel"])
        dec = panel(desc, stat)
        self.assertNotIn("monitor only", dec["title"] + dec["ylabel"])
        self.assertIn("decides", dec["title"])
        self.assert_not_shaded(desc, monitor)
        return desc

    def assert_png(self, path):
        self.assertTrue(os.path.isfile(path), "missing %s" % path)
        with open(path, "rb") as f:
            data = f.read()
        self.assertEqual(data[:8], PNG_SIGNATURE, "%s is not a PNG" % path)
        self.assertGreater(len(data), MIN_PNG_BYTES, "%s is trivially small" % path)

    def assert_one_line_error(self, r):
        self.assertEqual(r.returncode, 2, r.stderr)
        lines = r.stderr.strip("\n").split("\n")
        self.assertEqual(len(lines), 1, "stderr is not one line: %r" % r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        self.assertTrue(lines[0].strip())

    def test_full_run_default_out_dir(self):
        d = self.make_run("full")
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(d, "plots")
        expected = ["trajectory.png", "fdi_accel_detection.png", "fdi_accel_fault1_zoom.png",
                    "fdi_accel_isolation.png", "fdi_accel_parity.png"]
        for name in expected:
            self.assert_png(os.path.join(out, name))
            self.assertIn(name, r.stdout)
        self.assertEqual(sorted(os.listdir(out)), sorted(expected))
        self.assertEqual(len(r.stdout.strip().splitlines()), len(expected))

    def test_both_channels_out_option(self):
        d = self.make_run("both", gyro=True)
        out = os.path.join(self.tmp, "both_out", "nested")
        r = run_script([d, "--out", out])
        self.assertEqual(r.returncode, 0, r.stderr)
        expected = ["trajectory.png", "fdi_accel_fault1_zoom.png"] + [
            "fdi_%s_%s.png" % (c, k) for c in ("gyro", "accel")
            for k in ("detection", "isolation", "parity")]
        for name in expected:
            self.assert_png(os.path.join(out, name))
        self.assertEqual(sorted(os.listdir(out)), sorted(expected))
        self.assertFalse(os.path.exists(os.path.join(d, "plots")))

    def test_fault_zoom_step(self):
        d = self.make_run("zoom_step")
        out = os.path.join(d, "plots")
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(os.path.join(out, "fdi_accel_fault1_zoom.png"), r.stdout.splitlines())
        self.check_zoom(d, out, "accel", 1, 1, 30.0)

    def test_fault_zoom_each_fault(self):
        # Two faults on the accelerometers (isolated one after the other), one on the gyros
        # close to the start: the settling samples (FD* large while the filter converges)
        # fall in its before-onset window and must not count.
        d = self.make_run("zoom_each", accel_faults=[(1, 20.0), (2, 40.0)], gyro=True,
                          gyro_faults=[(3, 5.0)])
        out = os.path.join(self.tmp, "zoom_each_out")
        r = run_script([d, "--out", out])
        self.assertEqual(r.returncode, 0, r.stderr)
        zooms = sorted(n for n in os.listdir(out) if n.endswith("_zoom.png"))
        self.assertEqual(zooms, ["fdi_accel_fault1_zoom.png", "fdi_accel_fault2_zoom.png",
                                 "fdi_gyro_fault1_zoom.png"])
        self.check_zoom(d, out, "accel", 1, 1, 20.0)
        self.check_zoom(d, out, "accel", 2, 2, 40.0)
        desc = self.check_zoom(d, out, "gyro", 1, 3, 5.0)
        self.assertIn("in 4 s before onset", all_text(desc))   # 1 s settling left out

    def test_detection_figure_labels(self):
        d = self.make_run("labels")
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        desc = png_description(os.path.join(d, "plots", "fdi_accel_detection.png"))
        self.assertIsNotNone(desc)
        mon, dec = panel(desc, "FD"), panel(desc, "FD*")
        self.assertIn("monitor only: decisions use FD*", mon["title"])
        self.assertIn("monitor only", mon["ylabel"])
        self.assertIn("decides", dec["title"])
        self.assert_not_shaded(desc, "FD")
        self.assertIn("FD* > threshold (per sample)", desc["legend"])
        text = all_text(desc)
        # the before/after box names what it compares (no bare "ratio")
        self.assertNotIn("ratio", text)
        exp = expected_fault_numbers(os.path.join(d, "fdi_accel.csv"), 30.0)
        got, tol = printed_ratio(text, r"peak FD\* / threshold(?: [0-9.e+-]+)?")
        self.assertAlmostEqual(got, exp["peak_over_threshold"], delta=tol + 1e-9)
        self.assertIn("zoom: fdi_accel_fault1_zoom.png", text)
        self.assertLess(desc["axes"][1]["xlim"][0], 1.0)   # the whole flight
        self.assertGreater(desc["axes"][1]["xlim"][1], 59.0)

    def test_decisions_on_raw_statistic(self):
        d = self.make_run("raw_decides", decide="raw")
        out = os.path.join(d, "plots")
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.check_zoom(d, out, "accel", 1, 1, 30.0, stat="FD", monitor="FD*")
        desc = png_description(os.path.join(out, "fdi_accel_detection.png"))
        self.assertIn("monitor only: decisions use FD", panel(desc, "FD*")["title"])

    def test_decision_statistic_from_events(self):
        # No summary.json: the fdi_alarm events ("accel, FD* above threshold") say FD*.
        d = self.make_run("events_decide", decide=None)
        os.remove(os.path.join(d, "summary.json"))
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.check_zoom(d, os.path.join(d, "plots"), "accel", 1, 1, 30.0)

    def test_onset_outside_record(self):
        d = self.make_run("late_fault", accel_faults=[(1, 30.0), (2, 90.0)])
        r = run_script([d])
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("outside the FDI record", r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        out = os.path.join(d, "plots")
        self.assert_png(os.path.join(out, "fdi_accel_fault1_zoom.png"))
        self.assertFalse(os.path.exists(os.path.join(out, "fdi_accel_fault2_zoom.png")))
        self.assert_png(os.path.join(out, "fdi_accel_parity.png"))

    def test_faults_from_events_only(self):
        d = self.make_run("events_only", summary_faults=False)
        os.remove(os.path.join(d, "summary.json"))
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_png(os.path.join(d, "plots", "fdi_accel_detection.png"))

    def test_no_fdi_files_only_trajectory(self):
        d = self.make_run("nofdi", fdi=False)
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(d, "plots")
        self.assertEqual(os.listdir(out), ["trajectory.png"])
        self.assert_png(os.path.join(out, "trajectory.png"))

    def test_trajectory_only_directory(self):
        d = os.path.join(self.tmp, "bare")
        os.makedirs(d)
        write_trajectory(d, n_rows=300)
        r = run_script([d])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_png(os.path.join(d, "plots", "trajectory.png"))

    def test_missing_run_dir(self):
        r = run_script([os.path.join(self.tmp, "does_not_exist")])
        self.assert_one_line_error(r)
        self.assertEqual(r.stdout, "")

    def test_run_dir_without_trajectory(self):
        d = os.path.join(self.tmp, "empty")
        os.makedirs(d)
        r = run_script([d])
        self.assert_one_line_error(r)
        self.assertIn("trajectory.csv", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(d, "plots")))

    def test_files_of_another_run_are_refused(self):
        d = self.make_run("mixed")
        path = os.path.join(d, "fdi_accel.csv")
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(text.replace("run_id=0123456789abcdef", "run_id=fedcba9876543210", 1))
        r = run_script([d])
        self.assert_one_line_error(r)
        self.assertIn("fdi_accel.csv: run id fedcba9876543210, but summary.json has 0123456789abcdef", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(d, "plots")))

    def assert_same_outputs(self, a, a_out, b, b_out, cwd=""):
        """Two runs of the plot script (results a and b, from cwd into a_out and b_out) wrote
        the same PNGs, byte for byte, and printed the same (but for the output directory)."""
        self.assertEqual((a.returncode, a.stderr), (b.returncode, b.stderr))
        self.assertEqual(a.stdout.replace(a_out, b_out), b.stdout)
        names = sorted(os.listdir(os.path.join(cwd, a_out)))
        self.assertEqual(names, sorted(os.listdir(os.path.join(cwd, b_out))))
        self.assertGreater(len(names), 0)
        for name in names:
            with open(os.path.join(cwd, a_out, name), "rb") as fa, \
                    open(os.path.join(cwd, b_out, name), "rb") as fb:
                self.assertTrue(fa.read() == fb.read(), "%s differs" % name)

    def test_script_on_stdin_from_another_directory(self):
        d = self.make_run("stdin", gyro=True)
        cwd = os.path.join(self.tmp, "stdin_cwd")   # no plots/ here: the helpers come inline
        os.makedirs(cwd)
        file_out, stdin_out = os.path.join(self.tmp, "stdin_file"), os.path.join(cwd, "out")
        f = run_script([d, "--out", file_out])
        r = run_script([d, "--out", stdin_out], cwd=cwd, stdin_script=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assert_same_outputs(f, file_out, r, stdin_out)

    def test_binary_plot_of_a_flown_run(self):
        # `rocketsim plot` runs its embedded copies of the script and of its helper modules:
        # from a directory without plots/, on a run the binary flew.
        if not BINARY:
            self.skipTest("ROCKETSIM_BINARY not set")
        cwd = os.path.join(self.tmp, "binary_cwd")
        os.makedirs(cwd)

        def binary(*args):
            return subprocess.run([BINARY] + list(args), stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, universal_newlines=True, cwd=cwd,
                                  timeout=300)

        r = binary("run", "paper_accel_step", "--out", "run", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        r = binary("plot", "run", "--out", "bin_plots")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("fdi_accel_fault1_zoom.png", r.stdout)
        f = run_script(["run", "--out", "file_plots"], cwd=cwd)
        self.assertEqual(f.returncode, 0, f.stderr)
        self.assert_same_outputs(f, "file_plots", r, "bin_plots", cwd=cwd)

    def test_missing_matplotlib(self):
        d = self.make_run("nompl", fdi=False)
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
        self.assertFalse(os.path.exists(os.path.join(d, "plots", "trajectory.png")))


def main():
    verbosity = 2 if "-v" in sys.argv[1:] else 1
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(PlotRunTest)
    result = unittest.TextTestRunner(stream=sys.stdout, verbosity=verbosity).run(suite)
    failed = len(result.failures) + len(result.errors) + len(result.unexpectedSuccesses)
    passed = result.testsRun - failed - len(result.skipped)
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 and result.testsRun > 0 else 1


if __name__ == "__main__":
    sys.exit(main())

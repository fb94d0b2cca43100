#!/usr/bin/python3
"""summary.json against docs/summary.schema.json, and docs/outputs.md against the files.

Run:  ROCKETSIM_BINARY=build/apps/rocketsim /usr/bin/python3 tests/output/test_summary_schema.py \
          [SCHEMA [OUTPUTS_MD]] [-v]
(SCHEMA defaults to docs/summary.schema.json, OUTPUTS_MD to docs/outputs.md.)

Flies the real binary on short flights into a temporary directory (FDI with a fault and
navigation, an IMU without FDI, no IMU, a runtime failure, a ground impact, a campaign run,
an interrupted run) and validates each summary.json with Debian's python3-jsonschema
(Draft202012Validator; the schema itself with check_schema). Checks that the schema
rejects an undocumented key and wrong types, that every CSV column the tables of
docs/outputs.md list is in the files' headers and vice versa, the run id line of every
file, and the output selection. Exits non-zero on any failure.
"""

import copy
import csv
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import jsonschema

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SCHEMA_PATH = os.path.join(ROOT, "docs", "summary.schema.json")
REPLAY_SCHEMA_PATH = os.path.join(ROOT, "docs", "replay_summary.schema.json")
OUTPUTS_MD = os.path.join(ROOT, "docs", "outputs.md")
BINARY = os.environ.get("ROCKETSIM_BINARY", "")

RUN_ID_LINE = re.compile(
    r"^rocketsim run_id=(?P<id>[0-9a-f]{16}) scenario=(?P<scenario>\S+) seed=(?P<seed>[0-9]+) "
    r"version=(?P<version>\S+) start_utc=(?P<start_utc>[0-9T:.\-]+Z) "
    r"scenario_hash=(?P<scenario_hash>[0-9a-f]{16})$")
ALL_CSVS = ["trajectory.csv", "events.csv", "navigation.csv", "imu.csv", "fdi_gyro.csv",
            "fdi_accel.csv"]

# name: (arguments after `rocketsim`, expected exit status)
RUNS = {
    "fdi_fault": (["run", "paper_accel_step", "--set", "duration_s=40", "--set", "imu.csv=true"], 0),
    "imu_no_fdi": (["run", "ascent_nominal", "--set", "duration_s=5"], 0),
    "no_imu": (["run", "nesc_02", "--set", "duration_s=2"], 0),
    "failed": (["run", "ascent_nominal", "--set", "duration_s=5",
                "--set", "vehicle.stages[0].aero.damping.Cmq_per_rad=1e7",
                "--set", "vehicle.stages[0].aero.damping.Cnr_per_rad=1e7"], 3),
    "impact": (["run", "nesc_01", "--set", "duration_s=60"], 0),
    "campaign": (["run", "--campaign", "fdi_rates", "--index", "0", "--set", "duration_s=260"], 0),
    "selected": (["run", "paper_accel_step", "--set", "duration_s=2", "--outputs", "trajectory,fdi"], 0),
    "orbit": (["run", "orbit_insertion", "--set", "duration_s=400", "--outputs", "events"], 0),
    "analytic": (["run", "paper_accel_step", "--set", "duration_s=20", "--set", "fdi.gyro.analytic=isolate",
                  "--set", "fdi.accel.analytic=isolate"], 0),
}


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def split_row(line):
    """Cells of a Markdown table row (a '\\|' inside a cell does not split)."""
    cells = re.split(r"(?<!\\)\|", line.strip())
    return [c.strip() for c in cells[1:-1]]


def documented_columns(md_text):
    """{csv file name: [column pattern, ...]} from the tables whose first header cell is
    'column', under headings that name the files ('## fdi_gyro.csv and fdi_accel.csv')."""
    out = {}
    files = []
    lines = md_text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        m = re.match(r"^#{1,6}\s+(.*)$", line)
        if m:
            files = re.findall(r"[A-Za-z0-9_]+\.csv", m.group(1))
        elif (line.startswith("|") and i + 1 < len(lines) and re.match(r"^\|[\s:|-]+\|$", lines[i + 1])
              and split_row(line)[:1] == ["column"]):
            cols = []
            i += 2
            while i < len(lines) and lines[i].startswith("|"):
                first = split_row(lines[i])[0]
                name = re.fullmatch(r"`([^`]+)`", first)
                if name is None:
                    raise AssertionError("outputs.md: column cell is not `name`: %r" % first)
                cols.append(name.group(1))
                i += 1
            for f in files:
                out.setdefault(f, []).extend(cols)
            continue
        i += 1
    return out


def pattern(col):
    """A documented column name as a regex: <i>, <j>, <k> stand for 1-based indices."""
    return re.compile("".join("[1-9][0-9]*" if re.fullmatch(r"<[a-z]>", p) else re.escape(p)
                              for p in re.split(r"(<[a-z]>)", col)))


def csv_comment_and_header(path):
    with open(path, newline="", encoding="utf-8") as f:
        first = f.readline().rstrip("\n")
        header = next(csv.reader([f.readline()]))
    return first, header


class SummarySchemaTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.schema = read_json(SCHEMA_PATH)
        cls.validator = jsonschema.Draft202012Validator(cls.schema)
        with open(OUTPUTS_MD, encoding="utf-8") as f:
            cls.doc = f.read()
        cls.tmp = tempfile.TemporaryDirectory(prefix="rocketsim_summary_schema_")
        cls.dirs, cls.results = {}, {}
        if not BINARY:
            return
        for name, (args, _) in RUNS.items():
            out = os.path.join(cls.tmp.name, name)
            r = subprocess.run([BINARY] + args + ["--out", out, "--quiet"], capture_output=True, text=True,
                               timeout=120)
            cls.dirs[name], cls.results[name] = out, r
        # Replays of the FDI run's imu.csv: with its scenario, and with the example replay
        # configuration (as rates and, converted, as increments).
        imu_csv = os.path.join(cls.dirs["fdi_fault"], "imu.csv")
        rig = os.path.join(ROOT, "examples", "replay", "table1_rig.yaml")
        increments = os.path.join(cls.tmp.name, "increments.csv")
        if os.path.exists(imu_csv):
            with open(imu_csv, encoding="utf-8") as f, open(increments, "w", encoding="utf-8") as g:
                rows = csv.reader(line for line in f if not line.startswith("#"))
                header = next(rows)
                g.write(",".join(re.sub(r"_(rad_s|m_s2)$", lambda m: "_rad" if m.group(1) == "rad_s" else "_m_s", h)
                                 if re.match(r"(gyro|accel)_[0-9]+_", h) else h for h in header) + "\n")
                for r in rows:
                    g.write(",".join(repr(float(v) * 0.01) if re.match(r"(gyro|accel)_[0-9]+_(rad_s|m_s2)$", h) else v
                                     for h, v in zip(header, r)) + "\n")
        cls.replays, cls.replay_dirs = {}, {}
        for name, args in {
                "replay_scenario": [imu_csv, "--config", "paper_accel_step", "--set", "duration_s=40"],
                "replay_rig": [imu_csv, "--config", rig],
                "replay_increments": [increments, "--config", rig, "--set", "samples=increment"]}.items():
            out = os.path.join(cls.tmp.name, name)
            r = subprocess.run([BINARY, "fdi", "replay"] + args + ["--out", out, "--quiet"], capture_output=True,
                               text=True, timeout=120)
            cls.replay_dirs[name], cls.replays[name] = out, r
        # Interrupted: a long flight, SIGINT once the run has started (summary.json's
        # reservation exists from the run's start).
        out = os.path.join(cls.tmp.name, "interrupted")
        p = subprocess.Popen([BINARY, "run", "paper_accel_step", "--set", "duration_s=5000", "--outputs", "events",
                              "--out", out, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 30
        while not os.path.exists(os.path.join(out, "summary.json.tmp")) and time.monotonic() < deadline:
            if p.poll() is not None:
                break
            time.sleep(0.01)
        time.sleep(0.05)
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
        stdout, stderr = p.communicate(timeout=60)
        cls.dirs["interrupted"] = out
        cls.results["interrupted"] = subprocess.CompletedProcess(p.args, p.returncode, stdout, stderr)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def need_binary(self):
        if not BINARY:
            self.skipTest("ROCKETSIM_BINARY is not set")

    def summary(self, name):
        return read_json(os.path.join(self.dirs[name], "summary.json"))

    def assert_valid(self, doc, what):
        errors = sorted(self.validator.iter_errors(doc), key=lambda e: list(e.absolute_path))
        self.assertEqual([], ["%s: %s: %s" % (what, "/".join(map(str, e.absolute_path)), e.message[:300])
                              for e in errors])

    def assert_invalid(self, doc, what):
        self.assertFalse(self.validator.is_valid(doc), "the schema accepts " + what)

    # -- the schema ---------------------------------------------------------------------

    def test_schema_is_valid_draft_2020_12(self):
        self.assertEqual(self.schema["$schema"], "https://json-schema.org/draft/2020-12/schema")
        jsonschema.Draft202012Validator.check_schema(self.schema)

    def test_every_top_level_key_described(self):
        props = self.schema["properties"]
        self.assertFalse(self.schema.get("additionalProperties", True))
        for key, sub in props.items():
            self.assertTrue(sub.get("description"), "top-level key %s has no description" % key)
        for key in self.schema["required"]:
            self.assertIn(key, props)

    # -- real runs ----------------------------------------------------------------------

    def test_exit_status(self):
        self.need_binary()
        for name, (_, code) in list(RUNS.items()) + [("interrupted", (None, 130))]:
            r = self.results[name]
            self.assertEqual(r.returncode, code, "%s: exit %d, stderr: %s" % (name, r.returncode, r.stderr[-800:]))

    def test_summaries_validate(self):
        self.need_binary()
        for name in self.dirs:
            self.assert_valid(self.summary(name), name)

    def test_summary_content_per_kind_of_run(self):
        self.need_binary()
        s = self.summary("fdi_fault")
        self.assertEqual((s["status"], s["terminated_by"]), ("ok", "duration"))
        for key in ("imu", "navigation", "faults", "false_alarms", "fdi"):
            self.assertIn(key, s)
        self.assertEqual(set(s["fdi"]), {"gyro", "accel"})
        self.assertEqual(len(s["faults"]), 1)
        self.assertIsNotNone(s["faults"][0]["compensated"]["detected_s"])
        self.assertIn("fdi_isolation", [e["event"] for e in s["events"]])

        s = self.summary("imu_no_fdi")
        self.assertIn("imu", s)
        self.assertIn("navigation", s)
        for key in ("faults", "false_alarms", "fdi"):
            self.assertNotIn(key, s)

        s = self.summary("no_imu")
        for key in ("imu", "navigation", "faults", "false_alarms", "fdi"):
            self.assertNotIn(key, s)

        s = self.summary("failed")
        self.assertEqual((s["status"], s["terminated_by"]), ("failed", "failure"))
        self.assertTrue(s["failure"]["reason"])
        self.assertLess(s["sim_time_s"], s["duration_s"])

        s = self.summary("impact")
        self.assertEqual((s["status"], s["terminated_by"]), ("ok", "impact"))
        self.assertEqual(s["events"][-1]["event"], "impact")
        self.assertLess(s["sim_time_s"], s["duration_s"])

        s = self.summary("campaign")
        self.assertEqual(s["status"], "ok")
        self.assertEqual(s["duration_s"], 260)
        self.assertIn("fdi", s)
        # Without guidance.orbit the orbit is null; with it, the insertion and its errors.
        for name in ("fdi_fault", "imu_no_fdi", "no_imu", "impact"):
            self.assertIsNone(self.summary(name)["orbit"], name)
        o = self.summary("orbit")["orbit"]
        self.assertEqual((o["stage"], o["state_source"]), ("stage2", "navigation"))
        self.assertEqual(o["insertion"]["by"], "guidance")
        self.assertTrue(o["guidance"]["cutoff_commanded"])
        self.assertIn("cutoff", [e["event"] for e in self.summary("orbit")["events"]])

        s = self.summary("interrupted")
        self.assertEqual((s["status"], s["terminated_by"]), ("interrupted", "interrupt"))
        self.assertIn("interrupted_at_s", s)

    def test_run_id_line_of_every_file(self):
        self.need_binary()
        for name, d in self.dirs.items():
            run = self.summary(name)["run"]
            expect = dict(run, seed=str(run["seed"]))
            files = [f for f in ALL_CSVS if os.path.exists(os.path.join(d, f))]
            self.assertTrue(files, name)
            lines = [csv_comment_and_header(os.path.join(d, f))[0] for f in files]
            kml = os.path.join(d, "trajectory.kml")
            if os.path.exists(kml):
                with open(kml, encoding="utf-8") as f:
                    head = f.read(4096).splitlines()
                self.assertTrue(head[1].startswith("<!-- ") and head[1].endswith(" -->"), head[1])
                lines.append("# " + head[1][5:-4])
            for line in lines:
                self.assertTrue(line.startswith("# "), "%s: %r" % (name, line))
                m = RUN_ID_LINE.match(line[2:])
                self.assertIsNotNone(m, "%s: %r" % (name, line))
                self.assertEqual(m.groupdict(), {k: expect[k] for k in m.groupdict()}, name)

    def test_output_selection(self):
        self.need_binary()
        self.assertEqual(sorted(os.listdir(self.dirs["selected"])),
                         ["fdi_accel.csv", "fdi_gyro.csv", "summary.json", "trajectory.csv"])
        full = set(os.listdir(self.dirs["fdi_fault"]))
        self.assertEqual(full, {"summary.json", "trajectory.kml"} | set(ALL_CSVS))
        # The valid names the program states are the ones outputs.md states.
        r = subprocess.run([BINARY, "check", "ascent_nominal", "--set", "output.files=[nonsense]"],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 2, r.stderr)
        names = re.search(r"must be one of: ([a-z, ]+?), found", r.stderr)
        self.assertIsNotNone(names, r.stderr)
        program = {n.strip() for n in names.group(1).split(",")}
        doc = re.search(r"^Valid names: (.*?)\. `summary\.json`", self.doc, re.M | re.S)
        self.assertIsNotNone(doc, "outputs.md has no 'Valid names: ...' sentence")
        self.assertEqual(program, set(re.findall(r"`([a-z]+)`", doc.group(1))))

    # -- the schema rejects what it does not document -------------------------------------

    def test_schema_rejects_undocumented_and_wrong(self):
        self.need_binary()
        good = self.summary("fdi_fault")
        self.assert_valid(good, "fdi_fault")
        cases = []

        def case(what, change):
            doc = copy.deepcopy(good)
            change(doc)
            cases.append((what, doc))

        case("an undocumented top-level key", lambda d: d.update(new_key=1))
        case("a string seed", lambda d: d.update(seed="1"))
        case("an unknown status", lambda d: d.update(status="done"))
        case("an unknown terminated_by", lambda d: d.update(terminated_by="apogee"))
        case("a missing final_state", lambda d: d.pop("final_state"))
        case("an undocumented final_state key", lambda d: d["final_state"].update(q=1.0))
        case("a string in final_state", lambda d: d["final_state"].update(alt_m="high"))
        case("a run id of the wrong form", lambda d: d["run"].update(id="xyz"))
        case("an undocumented run key", lambda d: d["run"].update(host="a"))
        case("an unknown event type", lambda d: d["events"].append({"t_s": 1.0, "event": "boom", "detail": ""}))
        case("an undocumented extremes key", lambda d: d["extremes"].update(max_g=1.0))
        case("an undocumented integrator key", lambda d: d["integrator"].update(jac_evals=1))
        case("a fractional step count", lambda d: d["integrator"].update(steps=1.5))
        case("an unknown FDI state", lambda d: d["fdi"]["accel"].update(state="broken"))
        case("an undocumented channel", lambda d: d["fdi"].update(baro=d["fdi"]["accel"]))
        case("an undocumented fault key", lambda d: d["faults"][0].update(extra=True))
        case("status failed without failure", lambda d: d.update(status="failed"))
        case("failure with status ok", lambda d: d.update(failure={"t_s": 1.0, "reason": "x"}))
        case("interrupted_at_s with status ok", lambda d: d.update(interrupted_at_s=1.0))
        case("a 2-vector", lambda d: d["final_state"].update(v_ned_m_s=[0.0, 1.0]))
        for what, doc in cases:
            self.assert_invalid(doc, what)

    # -- outputs.md against the real files ------------------------------------------------

    def test_documented_columns_match_headers(self):
        self.need_binary()
        documented = documented_columns(self.doc)
        self.assertEqual(set(documented), set(ALL_CSVS), "CSV files with a column table in outputs.md")
        d = self.dirs["fdi_fault"]
        problems = []
        for name, cols in documented.items():
            _, header = csv_comment_and_header(os.path.join(d, name))
            if len(set(header)) != len(header):
                problems.append("%s: duplicate header columns" % name)
            if len(set(cols)) != len(cols):
                problems.append("%s: a column documented twice" % name)
            pats = {c: pattern(c) for c in cols}
            for h in header:
                if not any(p.fullmatch(h) for p in pats.values()):
                    problems.append("%s: column %s is not documented in outputs.md" % (name, h))
            for c, p in pats.items():
                if not any(p.fullmatch(h) for h in header):
                    problems.append("%s: documented column %s is not in the file" % (name, c))
        self.assertEqual([], problems)

    def test_analytic_columns_documented(self):
        """With analytic redundancy on, the FDI files add exactly the columns of outputs.md's
        'With analytic redundancy' table, after the others."""
        self.need_binary()
        section = self.doc.split("### With analytic redundancy", 1)[1].split("\n#", 1)[0]
        extra = [m.group(1) for m in re.finditer(r"^\| `([^`]+)` \|", section, re.M)]
        self.assertTrue(extra, "no analytic column table in outputs.md")
        base = documented_columns(self.doc)["fdi_gyro.csv"]
        for name in ("fdi_gyro.csv", "fdi_accel.csv"):
            _, plain = csv_comment_and_header(os.path.join(self.dirs["fdi_fault"], name))
            _, header = csv_comment_and_header(os.path.join(self.dirs["analytic"], name))
            self.assertEqual(header[:len(plain)], plain, name)
            added = header[len(plain):]
            pats = {c: pattern(c) for c in extra}
            for h in added:
                self.assertTrue(any(p.fullmatch(h) for p in pats.values()), "%s: %s undocumented" % (name, h))
            for c, p in pats.items():
                self.assertTrue(any(p.fullmatch(h) for h in added), "%s: documented %s missing" % (name, c))
            self.assertTrue(all(not any(pattern(b).fullmatch(h) for b in base) for h in added), name)

    # -- fdi replay -----------------------------------------------------------------------

    def test_replay_summaries_validate(self):
        self.need_binary()
        replay_schema = read_json(REPLAY_SCHEMA_PATH)
        jsonschema.Draft202012Validator.check_schema(replay_schema)
        resolver = jsonschema.RefResolver.from_schema(replay_schema, store={self.schema["$id"]: self.schema})
        validator = jsonschema.Draft202012Validator(replay_schema, resolver=resolver)
        for name, r in self.replays.items():
            self.assertEqual(r.returncode, 0, "%s: %s" % (name, r.stderr))
            doc = read_json(os.path.join(self.replay_dirs[name], "summary.json"))
            errors = ["%s: %s: %s" % (name, "/".join(map(str, e.absolute_path)), e.message[:300])
                      for e in validator.iter_errors(doc)]
            self.assertEqual([], errors)
            # The replayed fault is scored: detected and isolated at its onset.
            self.assertEqual(doc["channels"]["accel"]["isolations"], [{"t_s": 30.0, "sensor": 1}], name)
        # An undocumented key and a wrong type are refused.
        doc = read_json(os.path.join(self.replay_dirs["replay_rig"], "summary.json"))
        bad = copy.deepcopy(doc)
        bad["channels"]["accel"]["extra"] = 1
        self.assertFalse(validator.is_valid(bad))
        bad = copy.deepcopy(doc)
        bad["data"]["rows"] = "many"
        self.assertFalse(validator.is_valid(bad))

    def test_replay_keys_documented(self):
        replay_schema = read_json(REPLAY_SCHEMA_PATH)
        section = self.doc.split("## summary.json of a replay", 1)[1].split("\n## ", 1)[0]
        keys = set()
        for line in section.splitlines():
            cells = split_row(line) if line.startswith("|") else []
            if cells and re.fullmatch(r"`[a-z_]+`", cells[0]):
                keys.add(cells[0].strip("`"))
        self.assertEqual(keys, set(replay_schema["properties"]))
        for key, sub in replay_schema["properties"].items():
            self.assertTrue(sub.get("description"), "replay key %s has no description" % key)

    def test_replay_files_are_a_runs(self):
        """The same fdi_*.csv columns and rows as the flight's, the events' header."""
        self.need_binary()
        flight = self.dirs["fdi_fault"]
        for name in ("replay_scenario", "replay_rig"):
            for f in ("fdi_accel.csv", "fdi_gyro.csv"):
                with open(os.path.join(flight, f), encoding="utf-8") as a, \
                        open(os.path.join(self.replay_dirs[name], f), encoding="utf-8") as b:
                    self.assertEqual(a.read().split("\n", 1)[1], b.read().split("\n", 1)[1], "%s %s" % (name, f))
        _, header = csv_comment_and_header(os.path.join(self.replay_dirs["replay_rig"], "events.csv"))
        self.assertEqual(header, ["t_s", "event", "detail"])

    def test_documented_event_types_match_schema(self):
        section = self.doc.split("## events.csv", 1)[1].split("\n## ", 1)[0]
        events = set()
        header = None
        for line in section.splitlines():
            if line.startswith("|"):
                cells = split_row(line)
                if header is None:
                    header = cells
                elif header[0] == "event" and not re.match(r"^-+$", cells[0]):
                    events.add(cells[0].strip("`"))
            else:
                header = None
        enum = self.schema["properties"]["events"]["items"]["properties"]["event"]["enum"]
        self.assertEqual(events, set(enum))


def main():
    global SCHEMA_PATH, OUTPUTS_MD
    args = [a for a in sys.argv[1:] if not a.startswith("-")]
    if args:
        SCHEMA_PATH = os.path.abspath(args[0])
    if len(args) > 1:
        OUTPUTS_MD = os.path.abspath(args[1])
    verbosity = 2 if "-v" in sys.argv[1:] else 1
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(SummarySchemaTest)
    result = unittest.TextTestRunner(stream=sys.stdout, verbosity=verbosity).run(suite)
    failed = len(result.failures) + len(result.errors)
    print("%d passed, %d failed, %d skipped" % (result.testsRun - failed - len(result.skipped), failed,
                                                 len(result.skipped)))
    return 1 if failed or (BINARY and result.skipped) else 0


if __name__ == "__main__":
    sys.exit(main())

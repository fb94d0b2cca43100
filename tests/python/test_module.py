"""The Python module against the command line: the same scenario and seed give the same
numbers (the CLI's CSVs hold the shortest text that reads back to the same double, so the
comparison is exact), errors carry the CLI's message, Flight stepping equals run, two
flights in two threads equal the same flights in turn, and the shipped example runs.
Run by ctest with PYTHONPATH=<build>/python and ROCKETSIM_BINARY set."""
import csv
import json
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import rocketsim

BINARY = os.environ["ROCKETSIM_BINARY"]
SOURCE = os.environ["ROCKETSIM_SOURCE_DIR"]


def cli(*args, cwd=None):
    return subprocess.run([BINARY] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, cwd=cwd, timeout=300)


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def test_version_and_shipped_names():
    out = cli("--version").stdout
    assert out.startswith("rocketsim %s " % rocketsim.__version__)
    names = cli("list").stdout.split()
    assert rocketsim.shipped_scenarios() == [n for n in names if not n.startswith("campaigns/")]
    assert ["campaigns/" + c for c in rocketsim.shipped_campaigns()] == [n for n in names if n.startswith("campaigns/")]


def test_load_with_overrides():
    s = rocketsim.load("paper_accel_step", overrides={"duration_s": 12.5, "fdi.accel.pfa": None,
                                                      "fdi.accel.threshold": 40, "seed": 3})
    assert (s.name, s.duration_s, s.seed) == ("paper_accel_step", 12.5, 3)
    assert "threshold: 40" in s.yaml and "duration_s: 12.5" in s.yaml
    assert rocketsim.load(s) is s


def test_scenario_error_is_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("base: ascent_nominal\nduration_s: -3\n")
    with pytest.raises(rocketsim.ScenarioError) as e:
        rocketsim.load(str(bad))
    c = cli("check", str(bad))
    assert c.returncode == 2
    assert c.stderr == "rocketsim: error: %s\n" % e.value
    assert (e.value.file, e.value.line, e.value.key) == (str(bad), 2, "duration_s")
    assert e.value.rule.startswith("must be in (0, 1000000)")
    assert isinstance(e.value, ValueError)
    with pytest.raises(rocketsim.ScenarioError) as e2:
        rocketsim.load("paper_accel_step", overrides={"fdi.accel.pfaa": 1e-6})
    assert e2.value.key == "fdi.accel.pfaa" and "did you mean 'pfa'" in e2.value.rule


def test_run_equals_the_cli_files(tmp_path):
    scen = dict(duration_s=40)
    r = rocketsim.run("paper_accel_step", overrides=scen, seed=5)
    c = cli("run", "paper_accel_step", "--set", "duration_s=40", "--seed", "5", "--out", "cli", "--quiet",
            cwd=str(tmp_path))
    assert c.returncode == 0, c.stderr
    d = tmp_path / "cli"
    for table, name in ((r.trajectory, "trajectory.csv"), (r.navigation, "navigation.csv"),
                        (r.fdi["gyro"], "fdi_gyro.csv"), (r.fdi["accel"], "fdi_accel.csv")):
        f = read_csv(d / name)
        assert list(table) == list(f), name
        for k in f:
            assert table[k].dtype == np.float64
            np.testing.assert_array_equal(table[k], f[k], err_msg="%s %s" % (name, k))
    with open(d / "summary.json") as fh:
        js = json.load(fh)
    for k in ("run", "wall_time_s", "real_time_factor"):
        js.pop(k), r.summary.pop(k)
    assert r.summary == js
    assert r.ok and r.failure is None
    assert r.events[0][1] == "ignition"
    assert any(e[1] == "fdi_isolation" for e in r.events)


def test_run_writes_nothing_unless_out(tmp_path):
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        r = rocketsim.run("ascent_nominal", overrides={"duration_s": 2})
        assert os.listdir(tmp_path) == []
        r2 = rocketsim.run("ascent_nominal", overrides={"duration_s": 2}, out=str(tmp_path / "o"))
    finally:
        os.chdir(cwd)
    assert sorted(os.listdir(tmp_path / "o")) == ["events.csv", "navigation.csv", "summary.json",
                                                  "trajectory.csv", "trajectory.kml"]
    np.testing.assert_array_equal(r.trajectory["alt_m"], r2.trajectory["alt_m"])
    assert r.fdi == {} and r.imu == {}


def test_arrays_are_not_copies_of_python_objects():
    r = rocketsim.run("ascent_nominal", overrides={"duration_s": 5})
    a = r.trajectory["t_s"]
    assert a.flags["C_CONTIGUOUS"] and not a.flags["OWNDATA"]  # held by the C++ vector
    np.testing.assert_allclose(a, np.arange(51) * 0.1, rtol=0, atol=1e-12)
    assert r.trajectory.rows == 51


def test_tables_to_pandas():
    r = rocketsim.run("paper_accel_step", overrides={"duration_s": 3})
    df = r.fdi["accel"].to_pandas()
    assert list(df.columns) == list(r.fdi["accel"]) and len(df) == r.fdi["accel"].rows == 300
    assert df["fd_star"].to_numpy().tolist() == r.fdi["accel"]["fd_star"].tolist()
    c = rocketsim.montecarlo("fdi_rates", runs=2, jobs=1)
    assert c.runs.to_pandas().groupby("config").size().to_dict() == {"ls": 2, "model": 2, "raw": 2, "truth": 2}


def test_runtime_failure_keeps_the_tables():
    r = rocketsim.run("ascent_nominal", overrides={"duration_s": 5,
                                                   "vehicle.stages[0].aero.damping.Cmq_per_rad": 1e7,
                                                   "vehicle.stages[0].aero.damping.Cnr_per_rad": 1e7})
    assert not r.ok and r.summary["status"] == "failed" and r.failure
    assert 0 < r.trajectory.rows < 51


def test_flight_stepping_equals_run():
    over = {"duration_s": 35}
    r = rocketsim.run("paper_accel_step", overrides=over)
    f = rocketsim.Flight("paper_accel_step", overrides=over)
    assert f.t_s == 0.0 and f.imu_sample() is None
    f.step()
    assert f.tick == 1 and abs(f.t_s - 0.01) < 1e-12
    assert f.step_until(29.99) == 2998
    assert f.step_until(29.99) == 0
    assert abs(f.t_s - 29.99) < 1e-9
    fd = f.fdi("accel")
    k = int(np.argmin(np.abs(r.fdi["accel"]["t_s"] - f.t_s)))
    assert fd["fd_star"] == r.fdi["accel"]["fd_star"][k]
    assert fd["trusted"] == [1, 2, 3, 4, 5, 6] and fd["isolated_sensor"] == 0
    f.step()  # 30.00 s: the step on accelerometer 1
    fd = f.fdi("accel")
    assert fd["alarm"] and fd["isolated_sensor"] == 1 and fd["trusted"] == [2, 3, 4, 5, 6]
    assert fd["fd_star"] == r.fdi["accel"]["fd_star"][k + 1]
    assert f.imu_sample()["accel_fault_mask"] == 1
    ev = [e[1] for e in f.events()]
    assert "fault_start" in ev and "fdi_isolation" in ev and f.events() == []
    f.step_until(1e9)
    assert f.finished
    with pytest.raises(ValueError):
        f.step()
    fs = r.summary["final_state"]
    t = f.truth()
    assert t["alt_m"] == fs["alt_m"] and t["mass_kg"] == fs["mass_kg"]
    assert f.navigation()["position_error_ned_m"].shape == (3,)


def test_two_flights_in_two_threads_equal_them_in_turn():
    seeds = (11, 12)
    alone = [rocketsim.run("paper_accel_step", overrides={"duration_s": 30}, seed=s) for s in seeds]
    out = [None, None]

    def fly(i):
        out[i] = rocketsim.run("paper_accel_step", overrides={"duration_s": 30}, seed=seeds[i])

    threads = [threading.Thread(target=fly, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, out):
        for k in a.fdi["accel"]:
            np.testing.assert_array_equal(a.fdi["accel"][k], b.fdi["accel"][k])
        np.testing.assert_array_equal(a.trajectory["alt_m"], b.trajectory["alt_m"])
    assert not np.array_equal(out[0].fdi["accel"]["fd_star"], out[1].fdi["accel"]["fd_star"])


def test_example_paper_accel_figure(tmp_path):
    png = tmp_path / "fig.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "paper_accel_figure.py"), str(png)],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20000
    peak = float(p.stdout.split()[-1])
    assert peak > 1000  # FD* peaks at about 4700 on the onset tick (docs/verification/paper_reproduction.md)


def test_example_step_to_max_q():
    p = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "step_to_max_q.py")],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=300)
    assert p.returncode == 0, p.stderr
    first = p.stdout.splitlines()[0].split()
    qbar, t = float(first[2]), float(first[7])
    # The same peak from a whole run's trajectory (10 Hz rows): within a row of it.
    r = rocketsim.run("paper_no_fault", overrides={"duration_s": 90})
    k = int(np.argmax(r.trajectory["qbar_Pa"]))
    assert abs(t - r.trajectory["t_s"][k]) <= 0.1 + 1e-9
    assert abs(qbar - r.trajectory["qbar_Pa"][k]) / qbar < 1e-3
    assert "accel FD" in p.stdout and "nominal" in p.stdout
    # The 0.5 mg step injected at max q: detected and isolated at once (as at 30 s in
    # paper_accel_step), sensor 3 out of the trusted set.
    assert "detected after 0.00 s, isolated sensor 3; trusted now [1, 2, 4, 5, 6]" in p.stdout


def test_inject_fault_between_ticks_equals_the_same_fault_in_the_scenario():
    over = {"duration_s": 40, "imu.faults": []}
    f = rocketsim.Flight("paper_accel_step", overrides=over)
    f.step_until(25.0)
    with pytest.raises(ValueError):
        f.inject_fault("accel", 2, "step", onset_s=20.0, bias_mg=0.5)  # in the past
    with pytest.raises(rocketsim.ScenarioError) as e:
        f.inject_fault("accel", 2, "step", onset_s=30.0, bias_g=0.5)
    assert e.value.file == "inject_fault" and "needs one of: bias_mg, bias_m_s2" in e.value.rule
    with pytest.raises(rocketsim.ScenarioError) as e:
        f.inject_fault("accel", 2, "step", onset_s=30.0, bias_mg=0.5, colour="red")
    assert e.value.key == "colour" and "unknown key" in e.value.rule
    f.inject_fault("accel", 2, "step", onset_s=30.0, bias_mg=0.5)
    f.step_until(40.0)
    got = f.fault_results()
    # The same fault written into the scenario.
    ref = rocketsim.run("paper_accel_step", overrides=dict(over, **{"imu.faults": [
        {"channel": "accel", "sensor": 2, "type": "step", "onset_s": 30.0, "bias_mg": 0.5}]}))
    assert len(got) == 1
    assert got[0]["sensor"] == 2 and got[0]["onset_s"] == 30.0
    assert got[0]["compensated"] == ref.summary["faults"][0]["compensated"]
    assert got[0]["isolation"] == ref.summary["faults"][0]["isolation"]
    assert got[0]["isolation"]["sensor"] == 2
    # At the next tick by default, e.g. when the dynamic pressure peaks.
    g = rocketsim.Flight("paper_no_fault", overrides={"duration_s": 20})
    g.step_until(10.0)
    g.inject_fault("gyro", 3, "step", bias_deg_h=50)
    g.step()
    assert g.imu_sample()["gyro_fault_mask"] == 1 << 2
    assert ("fault_start" in [e[1] for e in g.events()])


def test_montecarlo_equals_the_cli_campaign(tmp_path):
    seen = []
    r = rocketsim.montecarlo("fdi_rates", runs=6, jobs=2, out=str(tmp_path / "py"),
                             progress=lambda done, total: seen.append((done, total)))
    c = cli("montecarlo", "fdi_rates", "--runs", "6", "--jobs", "1", "--out", "cli", cwd=str(tmp_path))
    assert c.returncode == 0, c.stderr
    with open(tmp_path / "cli" / "summary.json") as f:
        assert r.summary == json.load(f)
    assert r.table == c.stdout.split("outputs in")[0]
    # The same rows (completion order may differ with the job count).
    def rows(p):
        with open(p) as f:
            return sorted(f.read().splitlines()[1:])
    assert rows(tmp_path / "py" / "runs.csv") == rows(tmp_path / "cli" / "runs.csv")
    assert r.runs.rows == 6 * 4 and set(r.runs["config"]) == {"raw", "ls", "model", "truth"}
    assert r.runs["seed"].dtype == np.float64
    assert seen[-1] == (6, 6) and all(a <= b for (a, _), (b, _) in zip(seen, seen[1:]))
    # The command line continues a campaign the module started.
    c2 = cli("montecarlo", "fdi_rates", "--runs", "8", "--jobs", "2", "--out", str(tmp_path / "py"), "--resume")
    assert c2.returncode == 0, c2.stderr
    with open(tmp_path / "py" / "summary.json") as f:
        assert json.load(f)["runs_completed"] == 8
    with pytest.raises(ValueError):
        rocketsim.montecarlo("fdi_rates", runs=2, out=str(tmp_path / "py"))  # runs.csv exists


def test_calibrated_montecarlo_equals_the_cli_campaign(tmp_path):
    # A campaign whose thresholds are calibrated to a false-alarm budget: the module flies the
    # same calibration flights and runs at the same thresholds as the command line.
    campaign = os.path.join(SOURCE, "tests", "montecarlo", "data", "small_calibrated.yaml")
    r = rocketsim.montecarlo(campaign, runs=4, jobs=2, out=str(tmp_path / "py"))
    c = cli("montecarlo", campaign, "--runs", "4", "--jobs", "1", "--out", "cli", cwd=str(tmp_path))
    assert c.returncode == 0, c.stderr
    with open(tmp_path / "cli" / "summary.json") as f:
        assert r.summary == json.load(f)
    cal = {k["name"]: k["calibration"] for k in r.summary["configurations"]}
    assert cal["raw"]["budget"] == "per_mission" and cal["ls"]["budget"] == "per_sample"
    assert cal["truth"] is None  # calibrate: false
    assert all(t["threshold"] > 0 for t in cal["raw"]["thresholds"] + cal["ls"]["thresholds"])
    def rows(p):
        with open(p) as f:
            return sorted(f.read().splitlines()[1:])
    assert rows(tmp_path / "py" / "calibration.csv") == rows(tmp_path / "cli" / "calibration.csv")
    assert len(rows(tmp_path / "py" / "calibration.csv")) == 40


def test_montecarlo_stops_on_ctrl_c(tmp_path):
    import signal
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        rocketsim.montecarlo("fdi_rates", runs=400, jobs=2, out=str(tmp_path / "stop"))
    timer.cancel()
    with open(tmp_path / "stop" / "summary.json") as f:
        s = json.load(f)
    assert 0 < s["runs_completed"] < 400
    with open(tmp_path / "stop" / "runs.csv") as f:
        assert len(f.read().splitlines()) == 1 + 4 * s["runs_completed"]  # whole runs only


def test_example_threshold_roc(tmp_path):
    png = tmp_path / "roc.png"
    p = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "python", "threshold_roc.py"), "12", str(png)],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=300,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    lines = {l.split()[0]: l for l in p.stdout.splitlines()[:-1]}
    assert set(lines) == {"raw", "ls", "model", "truth"}
    # The compensated (ls) configuration raises no false alarm at its own threshold where the
    # raw GLT does in most fault-free windows (docs/verification/montecarlo.md).
    assert "P_FA per 10 s window 0.00" in lines["ls"]


def test_one_campaign_table_from_the_module_montecarlo_and_plot(tmp_path):
    small = os.path.join(SOURCE, "tests", "montecarlo", "data", "small.yaml")
    r = rocketsim.montecarlo(small, runs=6, jobs=2, out=str(tmp_path / "py"))
    c = cli("montecarlo", small, "--runs", "6", "--jobs", "2", "--out", str(tmp_path / "cli"))
    assert c.returncode == 0, c.stderr
    p = cli("plot", str(tmp_path / "py"), "--out", str(tmp_path / "png"))
    assert p.returncode == 0, p.stderr
    table = c.stdout.split("outputs in")[0]
    assert r.table == table
    assert p.stdout.startswith(table + "\n")  # then the PNGs written
    with open(tmp_path / "cli" / "summary.json") as f:
        assert r.summary == json.load(f)
    # Each figure of the table is the summary's, under the table's column names.
    lines = table.splitlines()
    head = lines[0].split()
    rows = {}
    for line in lines[1:]:
        cells = line.split()
        if len(cells) != len(head):
            break
        rows[cells[0]] = dict(zip(head, cells))
    fixed = lambda v, d: "-" if v is None else "%.*f" % (d, v)
    configs = r.summary["configurations"]
    assert len(rows) == len(configs) == 3
    for cfg in configs:
        row = rows[cfg["name"] + ("*" if cfg["flies"] else "")]
        delay = cfg["detection_delay_s"]
        assert row == {
            "config": cfg["name"] + ("*" if cfg["flies"] else ""),
            "runs": str(cfg["runs"]),
            "failed": str(cfg["failed_runs"]),
            "faulty": str(cfg["faulty_runs"]),
            "excl": str(cfg["excluded_at_onset"]["k"]),
            "missed": fixed(cfg["missed_detection"]["rate"], 4),
            "correct_iso": fixed(cfg["correct_isolation"]["rate"], 4),
            "mission_FA": fixed(cfg["per_mission_false_alarm"]["rate"], 4),
            "sample_FA": fixed(cfg["per_sample_false_alarm"]["rate"], 4),
            "delay_med": fixed(delay and delay["median"], 2),
            "delay_p95": fixed(delay and delay["p95"], 2),
        }
    assert sum(cfg["faulty_runs"] for cfg in configs) > 0

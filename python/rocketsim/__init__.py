"""rocketsim from Python: load and fly launch-vehicle scenarios with redundant-IMU FDI, and
read every table of a run as NumPy arrays.

    import rocketsim
    s = rocketsim.load("paper_accel_step", overrides={"duration_s": 60})
    r = rocketsim.run(s)
    r.fdi["accel"]["fd_star"]      # NumPy float64 array, one value per tick
    r.summary["faults"]            # summary.json as a dict

Units are SI inside and named in every key, as in the scenario files and the CSV outputs
(docs/outputs.md). Bad input raises ScenarioError with the command line's message
(FILE:LINE: key 'K': rule) and the attributes file, line, key and rule.
"""
import json as _json

from . import _rocketsim
from ._rocketsim import Scenario, ScenarioError

__version__ = _rocketsim.__version__
__all__ = ["load", "run", "montecarlo", "Flight", "Result", "CampaignResult", "Table", "Scenario", "ScenarioError",
           "shipped_scenarios", "shipped_campaigns", "__version__"]


def shipped_scenarios():
    """Names of the scenarios embedded in rocketsim (what `rocketsim list` prints first)."""
    return list(_rocketsim._shipped_scenarios())


def shipped_campaigns():
    """Names of the shipped Monte Carlo campaigns."""
    return list(_rocketsim._shipped_campaigns())


def _yaml_value(v):
    """A Python value as the YAML text of a --set override."""
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return v
    return _json.dumps(v)  # lists and dicts: JSON is YAML


def load(scenario, overrides=None):
    """A validated Scenario.

    scenario: the name of a shipped scenario ("paper_accel_step") or a path to a YAML file.
    overrides: {key path: value} applied before validation, as `rocketsim run --set`:
        {"duration_s": 60, "guidance.phases[1].angle_deg": 2, "fdi.accel.pfa": None}
        (None removes a key, e.g. one inherited from base:).
    Raises ScenarioError (file, line, key, rule) on bad input.
    """
    if isinstance(scenario, Scenario):
        if overrides:
            raise TypeError("overrides apply when loading: pass the name or path, not a Scenario")
        return scenario
    sets = ["%s=%s" % (k, _yaml_value(v)) for k, v in (overrides or {}).items()]
    return _rocketsim._load(str(scenario), sets)


class Table(dict):
    """One table of a run: {column name: NumPy float64 array}, the columns of the CSV file of
    the same name (docs/outputs.md), all of one length."""

    def to_pandas(self):
        """The table as a pandas DataFrame (needs pandas)."""
        import pandas
        return pandas.DataFrame(dict(self))

    @property
    def rows(self):
        return len(next(iter(self.values()))) if self else 0


class Result:
    """What a run produced.

    trajectory, navigation, imu: Table (empty when the scenario does not produce it);
    fdi: {"gyro": Table, "accel": Table} for the enabled FDI channels; summary: the
    summary.json dict; events: list of (t_s, event, detail); digest: the lines `rocketsim
    run` prints; ok / failure: whether the flight completed (a runtime failure keeps the
    tables up to the failing tick; summary["status"] says "failed").
    """

    def __init__(self, tables, summary_text, digest, ok, reason):
        self.trajectory = Table(tables["trajectory"])
        self.navigation = Table(tables["navigation"])
        self.imu = Table(tables["imu"])
        self.fdi = {c: Table(tables["fdi_" + c]) for c in ("gyro", "accel") if tables["fdi_" + c]}
        self.summary = _json.loads(summary_text)
        self.events = [(e["t_s"], e["event"], e["detail"]) for e in self.summary.get("events", [])]
        self.digest = digest
        self.ok = ok
        self.failure = None if ok else reason

    def __repr__(self):
        return "<rocketsim.Result %s: %s, %d trajectory rows, FDI %s>" % (
            self.summary.get("scenario"), self.summary.get("status"), self.trajectory.rows,
            ", ".join(self.fdi) or "none")


def run(scenario, out=None, seed=None, overrides=None):
    """Flies a scenario (a Scenario, or a name or path loaded with `overrides`) and returns
    a Result. Nothing is written unless `out` names a directory, which then receives the
    same files as `rocketsim run --out`. `seed` replaces the scenario's seed. The GIL is
    released while flying, so flights in several threads run in parallel."""
    s = load(scenario, overrides)
    if seed is not None and not (0 <= int(seed) <= 2000000000):
        raise ValueError("seed must be in [0, 2000000000]")
    return Result(*_rocketsim._run(s, "" if out is None else str(out), -1 if seed is None else int(seed)))


class Flight:
    """The closed loop one tick at a time.

        f = rocketsim.Flight("paper_accel_step")
        f.step_until(30.0)
        f.fdi("accel")["fd_star"], f.truth()["qbar_Pa"]

    step() flies one tick (1 / tick_rate_hz); step_until(t_s) flies until the tick time
    reaches t_s (the first tick at or after it) or the flight ends (the GIL is released
    meanwhile). The views (truth(),
    imu_sample(), fdi(channel), navigation()) are copies of the state after the last tick;
    events() returns the events of the ticks flown since the previous call.
    """

    def __init__(self, scenario, overrides=None):
        self.scenario = load(scenario, overrides)
        self._f = _rocketsim._Flight(self.scenario)

    def step(self):
        """One tick; ValueError once the flight has ended."""
        self._f.step()

    def step_until(self, t_s):
        """Ticks until the time reaches t_s [s] or the flight ends; returns the ticks flown."""
        return self._f.step_until(float(t_s))

    @property
    def t_s(self):
        """Time of the current tick [s]."""
        return self._f.t_s

    @property
    def tick(self):
        return self._f.tick

    @property
    def finished(self):
        """Duration reached or ground impact."""
        return self._f.finished

    def truth(self):
        """The true state now: omega_IB_B_rad_s, specific_force_imu_B_m_s2 (instantaneous),
        omega_avg_B_rad_s and specific_force_avg_B_m_s2 (the last tick's averages the IMU
        measures), p_IB_I_m, v_IB_I_m_s, v_ned_m_s, lat_deg, lon_deg, alt_m, q_IB (w, x, y,
        z), yaw_deg, pitch_deg, roll_deg, mass_kg, qbar_Pa, mach."""
        return self._f.truth()

    def imu_sample(self):
        """The last tick's IMU sample (gyro_rad_s, accel_m_s2: one value per sensor; the fault
        bit masks), or None without an IMU or before the first tick."""
        return self._f.imu_sample()

    def fdi(self, channel):
        """The last tick's output of the FDI channel 'gyro' or 'accel' (p, p_star, fd,
        fd_star, threshold, fi, fi_star, alarms, isolated_sensor (1-based, 0 none),
        n_trusted, trusted (1-based sensor numbers), state, e_hat, w_ls), or None when that
        channel is off."""
        return self._f.fdi(channel)

    def navigation(self):
        """The navigation solution and its error against the truth, or None without an IMU."""
        return self._f.navigation()

    def events(self):
        """Events of the ticks flown since the previous call: [(t_s, event, detail)]."""
        return self._f.take_events()

    def inject_fault(self, channel, sensor, type, onset_s=None, end_s=None, **magnitude):
        """Adds a fault between ticks, with the fields of a scenario's imu.faults entry:
        channel 'gyro' | 'accel', sensor (1-based), type ('step', 'ramp', 'stuck', 'zero',
        'noise', 'scale_factor'), onset_s (default: the next tick; not earlier), end_s
        (default: never) and the magnitude key in its unit (bias_mg=0.5, bias_deg_h=10,
        rate_mg_per_s=0.1, factor=3, delta_ppm=100, ...). The FDI channels score it like the
        scenario's faults (fault_results()). Raises ScenarioError for a bad field,
        ValueError for a fault this IMU cannot take or that starts before the next tick."""
        spec = {"channel": channel, "sensor": sensor, "type": type,
                "onset_s": self._f.next_tick_time if onset_s is None else onset_s}
        if end_s is not None:
            spec["end_s"] = end_s
        spec.update(magnitude)
        self._f.inject_fault(_json.dumps(spec))

    def fault_results(self):
        """summary.json's "faults" for the flight so far: per fault of an FDI channel, when
        the raw and the compensated statistic detected it, the isolation, ..."""
        return _json.loads(self._f.fault_results())


def _read_runs(path):
    """runs.csv as a Table: numeric columns as float64 arrays, the others as str arrays."""
    import csv
    import numpy
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    table = Table()
    for i, name in enumerate(header):
        col = [r[i] for r in body]
        try:
            table[name] = numpy.array([float(x) if x not in ("", "-") else numpy.nan for x in col], dtype=float)
        except ValueError:
            table[name] = numpy.array(col, dtype=str)
    return table


class CampaignResult:
    """What a Monte Carlo campaign produced: summary (its summary.json: rates with Wilson
    intervals per FDI configuration, delays, ROC), runs (runs.csv as a Table: one row per run
    and configuration), table (the campaign table `rocketsim montecarlo` and `rocketsim plot`
    print, each figure one of summary's: docs/montecarlo.md), out (the directory, or None
    when it was temporary)."""

    def __init__(self, summary, runs, table, out):
        self.summary, self.runs, self.table, self.out = summary, runs, table, out

    def __repr__(self):
        return "<rocketsim.CampaignResult %s: %s runs, %d configurations>" % (
            self.summary.get("campaign"), self.summary.get("runs_completed"), len(self.summary.get("configurations", [])))


def montecarlo(campaign, runs=None, jobs=None, out=None, progress=None):
    """Runs a Monte Carlo campaign (a shipped name such as "fdi_rates", or a campaign YAML
    file) and returns a CampaignResult. runs: the number of runs (default: the campaign's);
    jobs: threads (default: every core); out: a directory that receives runs.csv,
    campaign.json and summary.json as `rocketsim montecarlo --out` writes them (so that
    `rocketsim montecarlo --resume` and `rocketsim plot` work on it; default: a temporary
    one, removed); progress: called as progress(done, total) from the calling thread.
    Ctrl-C stops it: no new flight starts, those in flight finish, summary.json covers the
    runs done, and KeyboardInterrupt is raised. Results are the same for any jobs."""
    import tempfile
    if runs is not None and not (1 <= int(runs) <= 1000000):
        raise ValueError("runs must be in [1, 1000000]")
    tmp = tempfile.TemporaryDirectory(prefix="rocketsim_campaign_") if out is None else None
    try:
        d = tmp.name if tmp else str(out)
        summary_text, table = _rocketsim._montecarlo(str(campaign), 0 if runs is None else int(runs),
                                                     0 if jobs is None else int(jobs), d, progress)
        import os
        return CampaignResult(_json.loads(summary_text), _read_runs(os.path.join(d, "runs.csv")), table,
                              None if tmp else str(out))
    finally:
        if tmp:
            tmp.cleanup()

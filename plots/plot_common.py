"""Helpers shared by the rocketsim plot scripts (plot_run.py, compare_runs.py,
plot_montecarlo.py): messages, reading a run directory, thinning dense records for drawing,
and importing matplotlib/numpy.

Each script sets PROG (the name its messages start with) before using the helpers. The
`rocketsim` binary embeds this file with the scripts and makes it importable as
`plot_common` when it feeds a script to python3 on stdin; run from its file, a script finds
it beside itself. Standard library only; numpy is passed in as `np` where it is needed.
"""

import csv
import json
import math
import os
import sys

PROG = "rocketsim"          # set by each script

CHANNELS = ("gyro", "accel")
CHANNEL_TITLE = {"gyro": "gyroscopes", "accel": "accelerometers"}


# --------------------------------------------------------------------------------------
# Messages
# --------------------------------------------------------------------------------------

def fail(msg, code=2):
    """One line "PROG: msg" on stderr, then exit with code."""
    sys.stderr.write("%s: %s\n" % (PROG, " ".join(str(msg).split())))
    sys.exit(code)


def warn(msg):
    sys.stderr.write("%s: warning: %s\n" % (PROG, " ".join(str(msg).split())))


def note(msg):
    sys.stderr.write("%s: note: %s\n" % (PROG, " ".join(str(msg).split())))


def make_out_dir(path):
    """Creates the output directory path (and its parents), or exits 2."""
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        fail("cannot create output directory %s: %s" % (path, e.strerror or e))


def import_plotting():
    """(numpy, pyplot) with the Agg backend, or exit 2 with one line on stderr."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except Exception:  # ImportError, or a broken install: one line, no traceback
        fail("matplotlib is not available to /usr/bin/python3: apt-get install "
             "python3-matplotlib")
    try:
        import numpy as np
    except Exception:
        fail("numpy is not available to /usr/bin/python3: apt-get install python3-numpy")
    return np, plt


# --------------------------------------------------------------------------------------
# Numbers
# --------------------------------------------------------------------------------------

def to_float(s):
    """float(s), NaN when s does not parse."""
    try:
        return float(s)
    except ValueError:
        return math.nan


def is_num(x):
    """A finite JSON number (not a bool)."""
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


# --------------------------------------------------------------------------------------
# A run directory (what `rocketsim run` writes)
# --------------------------------------------------------------------------------------

class RunError(Exception):
    """A file of a run directory is unusable."""


RUN_FILES = ("trajectory.csv", "events.csv", "navigation.csv", "imu.csv", "fdi_gyro.csv",
             "fdi_accel.csv", "trajectory.kml")


def file_run_id(path):
    """The run_id= of a file's comment line (the first line, or the second of a KML file),
    or None when it has none."""
    with open(path, "rb") as f:
        head = [f.readline(4096).decode("utf-8", "replace") for _ in range(2)]
    for line in head:
        if line.startswith("#") or line.startswith("<!--"):
            for tok in line.split():
                if tok.startswith("run_id="):
                    return tok[len("run_id="):]
    return None


def check_run_ids(run_dir, summary):
    """Fails (exit 2) when a file of run_dir comes from another run than its summary.json."""
    run = summary.get("run") if isinstance(summary.get("run"), dict) else {}
    expected = run.get("id")
    for name in RUN_FILES:
        path = os.path.join(run_dir, name)
        if not os.path.isfile(path):
            continue
        rid = file_run_id(path)
        if rid != expected:
            fail("%s: run id %s, but summary.json has %s: %s mixes files of different runs "
                 "(fly the run again into an empty directory)"
                 % (path, rid or "(none)", expected or "(none)", run_dir))


def is_comment(row):
    """'#' lines (the run id line rocketsim writes first) are not data."""
    return bool(row) and row[0].lstrip().startswith("#")


def next_row(reader):
    """The next row that is not a '#' comment line (StopIteration at the end)."""
    for r in reader:
        if not is_comment(r):
            return r
    raise StopIteration


def read_numeric_csv(path, np):
    """Returns {column: numpy array}. Header row required; 'nan'/empty -> NaN; '#'
    comment lines skipped.

    Rows with the wrong field count (e.g. a truncated last line of a run that was
    interrupted) are dropped.
    """
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = [h.strip() for h in next_row(reader)]
        except StopIteration:
            raise RunError("%s is empty" % path)
        n = len(header)
        try:  # fast path: numpy's C parser ("nan" parses as NaN, '#' lines are skipped)
            data = np.loadtxt(f, delimiter=",", ndmin=2, dtype=float, comments="#")
            if data.size == 0:
                data = np.empty((0, n))
            if data.shape[1] == n:
                return {name: data[:, i] for i, name in enumerate(header)}
        except ValueError:
            pass
        f.seek(0)
        reader = csv.reader(f)
        next_row(reader)
        rows = [r for r in reader if len(r) == n and not is_comment(r)]
    if not rows:
        data = np.empty((0, n))
    else:
        try:
            data = np.array(rows, dtype=float)
        except ValueError:  # some non-numeric field: convert one by one
            data = np.array([[to_float(x) for x in r] for r in rows], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def read_events(path):
    """Returns a list of (t_s, event, detail); missing file -> []."""
    events = []
    if not os.path.isfile(path):
        return events
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            next_row(reader)  # header
        except StopIteration:
            return events
        for r in reader:
            if len(r) < 2 or is_comment(r):
                continue
            t = to_float(r[0])
            if math.isfinite(t):
                events.append((t, r[1].strip(), r[2].strip() if len(r) > 2 else ""))
    return events


def read_summary(path, required=False, object_warning=True):
    """summary.json as a dict.

    required: exit 2 when it cannot be read or is not a JSON object. Otherwise {} when it
    is absent or unreadable (with a warning) or not an object (with a warning unless
    object_warning is False)."""
    if not required and not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        if required:
            fail("cannot read %s: %s" % (path, e))
        warn("cannot read %s (%s); ignoring it" % (path, e))
        return {}
    if not isinstance(s, dict):
        if required:
            fail("%s is not a JSON object" % path)
        if object_warning:
            warn("%s is not a JSON object; ignoring it" % path)
        return {}
    return s


def fault_label(channel, f):
    """"accel 1 step": the channel, the sensor (when known) and the fault type."""
    s = channel + (" %d" % f["sensor"] if f["sensor"] is not None else "")
    return ("%s %s" % (s, f["type"])).strip()


# --------------------------------------------------------------------------------------
# Dense records
# --------------------------------------------------------------------------------------

# Long FDI records (e.g. 100 Hz over a whole ascent) are thinned for drawing: per time
# bucket the minimum and the maximum sample are kept, so the visible envelope, the spikes
# and the steps are exactly those of the full record. About 2 points per output pixel.
DRAW_BUCKETS = 2500
# Dense records also get the median of this many time buckets, drawn solid.
MEDIAN_BUCKETS = 600


def positive(v, np):
    """v with the values <= 0 replaced by NaN (for log axes)."""
    v = np.asarray(v, dtype=float)
    return np.where(v > 0, v, np.nan)


def envelope(t, v, np, buckets=DRAW_BUCKETS):
    """(t, v) reduced to the min and max of each bucket (in time order); NaN gaps kept."""
    v = np.asarray(v, dtype=float)
    n = v.size
    if n <= 2 * buckets:
        return t, v
    k = -(-n // buckets)
    nb = -(-n // k)
    pad = nb * k - n
    vv = np.concatenate((v, np.full(pad, np.nan))).reshape(nb, k)
    tt = np.concatenate((t, np.full(pad, t[-1]))).reshape(nb, k)
    finite = np.isfinite(vv)
    imin = np.argmin(np.where(finite, vv, np.inf), axis=1)
    imax = np.argmax(np.where(finite, vv, -np.inf), axis=1)
    idx = np.stack((np.minimum(imin, imax), np.maximum(imin, imax)), axis=1)
    rows = np.arange(nb)[:, None]
    vals = vv[rows, idx]
    vals[~finite.any(axis=1)] = np.nan
    return tt[rows, idx].ravel(), vals.ravel()


def bucket_median(t, v, np, buckets=MEDIAN_BUCKETS):
    """Median of each of ~buckets consecutive time buckets, at the bucket mean time;
    returns (times, medians, samples per bucket)."""
    import warnings
    v = np.asarray(v, dtype=float)
    n = v.size
    k = max(1, -(-n // buckets))
    nb = -(-n // k)
    pad = nb * k - n
    vv = np.concatenate((v, np.full(pad, np.nan))).reshape(nb, k)
    tt = np.concatenate((t, np.full(pad, np.nan))).reshape(nb, k)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN buckets -> NaN
        return np.nanmean(tt, axis=1), np.nanmedian(vv, axis=1), k


def rate_point(r):
    """(rate, lo, hi, n) of a summary.json rate {k, n, rate, ci95}; None without trials."""
    if not isinstance(r, dict) or not r.get("n") or r.get("rate") is None:
        return None
    ci = r.get("ci95") or [0.0, 1.0]
    return float(r["rate"]), float(ci[0]), float(ci[1]), int(r["n"])


def logistic_pod(b0, b1, sizes, np):
    """The hit/miss POD fit of montecarlo/pod.h at the sizes: 1 / (1 + exp(-(b0 + b1 ln a)))."""
    return 1.0 / (1.0 + np.exp(-(b0 + b1 * np.log(sizes))))

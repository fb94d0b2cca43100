"""Helpers of plot_run.py shared by its figure families: units, event styles, the faults
of a channel, drawing dense records, log axes, event marks, saving a figure with its
JSON description."""

import json
import math
import os

from plot_common import DRAW_BUCKETS, bucket_median, envelope


G0 = 9.80665                      # m/s^2 per g
MG = G0 * 1e-3                    # m/s^2 per mg
RAD_S_TO_DEG_H = 180.0 / math.pi * 3600.0
RAD_TO_DEG = 180.0 / math.pi

# Parity components are in sensor units (SI); shown in the units of the paper's Table 1.
PARITY_UNIT = {"gyro": (RAD_S_TO_DEG_H, "deg/h"), "accel": (1.0 / MG, "mg")}

# Event styles: (colour, linestyle, linewidth, legend label).
EVENT_STYLE = {
    "ignition": ("tab:green", "-", 1.2, "ignition"),
    "burnout": ("tab:brown", "-", 1.2, "burnout"),
    "separation": ("tab:blue", "-.", 1.2, "separation"),
    "apogee": ("0.35", ":", 1.4, "apogee"),
    "impact": ("black", "-", 1.4, "impact"),
    "fault_start": ("tab:red", "--", 1.5, "fault onset"),
    "fault_end": ("tab:red", ":", 1.5, "fault end"),
    "fdi_alarm": ("tab:orange", "-", 1.3, "FDI alarm"),
    "fdi_isolation": ("tab:purple", "-", 1.5, "FDI isolation"),
}
OTHER_EVENT_STYLE = ("0.6", ":", 1.0, None)

# tab10 indices for healthy sensors: no red (faulty sensor), purple (isolation), grey first.
SENSOR_COLORS = (0, 1, 2, 5, 6, 8, 9, 7)

FIGSIZE = (10, 7)
DPI = 120


# --------------------------------------------------------------------------------------
# Input
# --------------------------------------------------------------------------------------

def channel_faults(channel, summary, events):
    """Faults on one channel: list of dicts sensor (1-based or None), type, onset_s, end_s.

    summary.json imu.faults is authoritative; events.csv fault_start/fault_end (detail
    "accel 1 step") is the fallback.
    """
    faults = []
    imu = summary.get("imu") if isinstance(summary.get("imu"), dict) else {}
    for f in imu.get("faults") or []:
        if not isinstance(f, dict) or f.get("channel") != channel:
            continue
        onset = f.get("onset_s")
        if not isinstance(onset, (int, float)):
            continue
        end = f.get("end_s")
        sensor = f.get("sensor")
        faults.append({"sensor": int(sensor) if isinstance(sensor, (int, float)) else None,
                       "type": str(f.get("type", "")),
                       "onset_s": float(onset),
                       "end_s": float(end) if isinstance(end, (int, float)) else None})
    if faults:
        return faults
    open_by_key = {}
    for t, ev, detail in events:
        words = detail.split()
        if not words or words[0] != channel or ev not in ("fault_start", "fault_end"):
            continue
        sensor = int(words[1]) if len(words) > 1 and words[1].isdigit() else None
        ftype = " ".join(words[2:])
        key = (sensor, ftype)
        if ev == "fault_start":
            f = {"sensor": sensor, "type": ftype, "onset_s": t, "end_s": None}
            faults.append(f)
            open_by_key[key] = f
        elif key in open_by_key:
            open_by_key.pop(key)["end_s"] = t
    return faults


# --------------------------------------------------------------------------------------
# Figure helpers
# --------------------------------------------------------------------------------------

def col(data, name, np):
    """Column as float array, or None when absent or all-NaN."""
    v = data.get(name)
    if v is None or v.size == 0 or not np.any(np.isfinite(v)):
        return None
    return v


def break_wraps(angle_deg, np):
    """Angles that wrap at +-180 deg: NaN at the wrap so no vertical line is drawn."""
    a = np.array(angle_deg, dtype=float)
    if a.size > 1:
        jump = np.abs(np.diff(a)) > 180.0
        a[1:][jump] = np.nan
    return a


def is_dense(t):
    return t.size > 2 * DRAW_BUCKETS


def bucket_range(t, lo, hi, np, buckets=DRAW_BUCKETS):
    """Per-bucket min of lo and max of hi, stamped at bucket starts (for fill_between)."""
    import warnings
    n = t.size
    k = max(1, -(-n // buckets))
    nb = -(-n // k)
    pad = nb * k - n

    def shape(a):
        return np.concatenate((np.asarray(a, dtype=float), np.full(pad, np.nan))).reshape(nb, k)

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        lo_b = np.nanmin(shape(lo), axis=1)
        hi_b = np.nanmax(shape(hi), axis=1)
    tb = np.append(t[::k][:nb], t[-1])
    return tb, np.append(lo_b, lo_b[-1]), np.append(hi_b, hi_b[-1])


def plot_series(ax, t, v, np, color, label, linewidth=0.8, zorder=2, emph=False, faint=True):
    """A time series. Short records: the samples. Dense records: the min/max envelope
    faint and the bucket median solid (otherwise the noise paints a solid band).
    Returns the median window in seconds, or None."""
    if not is_dense(t):
        ax.plot(t, v, color=color, linewidth=linewidth, zorder=zorder, label=label,
                alpha=0.95 if emph else 0.85)
        return None
    if faint:
        ax.plot(*envelope(t, v, np), color=color, linewidth=0.5, alpha=0.25, zorder=zorder)
    tm, vm, k = bucket_median(t, v, np)
    ax.plot(tm, vm, color=color, linewidth=linewidth + 0.6, zorder=zorder + 0.5, label=label)
    dt = (t[-1] - t[0]) / max(t.size - 1, 1)
    return k * dt


DENSE_NOTE_H = 0.022    # figure fraction kept under the legend for the dense-record note


def dense_note(fig, window_s):
    """The note under the legend of a figure that drew a dense record; returns the
    height (figure fraction) it takes, 0 when there is none."""
    if window_s:
        fig.text(0.995, 0.005, "dense record: faint = per-pixel min/max of every sample; "
                 "solid = median over %.2g s buckets" % window_s, ha="right", va="bottom",
                 fontsize=7, color="0.35")
        return DENSE_NOTE_H
    return 0.0


def envelope_flag(t, flag, np, buckets=DRAW_BUCKETS):
    """A 0/1 column reduced to 'any set' per bucket, stamped at the bucket start."""
    f = np.nan_to_num(np.asarray(flag, dtype=float), nan=0.0) > 0.5
    n = f.size
    if n <= 2 * buckets:
        return t, f
    k = -(-n // buckets)
    nb = -(-n // k)
    pad = nb * k - n
    fb = np.concatenate((f, np.zeros(pad, dtype=bool))).reshape(nb, k).any(axis=1)
    tb = t[::k][:nb]
    # close the last bucket at the final time
    return np.append(tb, t[-1]), np.append(fb, fb[-1])


def spans_decades(v, np, decades=2.0):
    p = v[np.isfinite(v) & (v > 0)]
    return p.size > 1 and np.log10(p.max() / p.min()) >= decades


def set_log_if_useful(ax, arrays, np, force=False):
    vals = [a for a in arrays if a is not None]
    if not vals:
        return False
    allv = np.concatenate(vals)
    has_pos = np.any(np.isfinite(allv) & (allv > 0))
    if has_pos and (force or spans_decades(allv, np)):
        ax.set_yscale("log")
        # Chi-square statistics reach down to ~0 now and then; a handful of deep dips would
        # spend most of the axis on uninteresting decades. Start at the decade of the 0.5th
        # percentile (the threshold and everything above stay in view).
        pos = allv[np.isfinite(allv) & (allv > 0)]
        lo = 10.0 ** np.floor(np.log10(np.percentile(pos, 0.5)))
        hi = pos.max()
        if lo < hi:
            ax.set_ylim(bottom=lo, top=10.0 ** (np.log10(hi) + 0.08 * np.log10(hi / lo)))
        return True
    return False


def rising_edges(t, flag, np):
    """Times where a 0/1 column goes to 1 (first sample counts if already 1)."""
    f = np.nan_to_num(flag, nan=0.0) > 0.5
    if f.size == 0:
        return np.array([])
    starts = np.flatnonzero(f & ~np.concatenate(([False], f[:-1])))
    return t[starts]


def shade_flag(ax, t, flag, np, color, label, alpha=0.15):
    t, f = envelope_flag(t, flag, np)
    if not np.any(f):
        return
    ax.fill_between(t, 0, 1, where=f, step="post", transform=ax.get_xaxis_transform(),
                    color=color, alpha=alpha, linewidth=0, label=label)


def figure_description(fig):
    """What a figure says, as JSON: suptitle, figure texts, legend entries and per axes
    the title, labels, texts, limits and y scale. Stored in the PNG (tEXt chunk
    "Description") so tests and tools can check a figure's content without its pixels."""
    def texts(objs):
        return [o.get_text() for o in objs if o.get_visible() and o.get_text()]

    sup = getattr(fig, "_suptitle", None)
    legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
    d = {"suptitle": sup.get_text() if sup is not None else "",
         "texts": texts(fig.texts),
         "legend": [x for lg in legends for x in texts(lg.get_texts())],
         "axes": [{"title": ax.get_title(), "xlabel": ax.get_xlabel(),
                   "ylabel": ax.get_ylabel(), "texts": texts(ax.texts),
                   "xlim": [float(x) for x in ax.get_xlim()],
                   "ylim": [float(y) for y in ax.get_ylim()], "yscale": ax.get_yscale()}
                  for ax in fig.axes]}
    return json.dumps(d, ensure_ascii=True)


def finish(fig, path, written):
    fig.savefig(path, dpi=DPI, metadata={"Description": figure_description(fig)})
    import matplotlib.pyplot as plt
    plt.close(fig)
    written.append(path)


def run_title(summary, run_dir):
    name = summary.get("scenario") if isinstance(summary.get("scenario"), str) else None
    base = os.path.basename(os.path.normpath(run_dir))
    return "%s (%s)" % (name, base) if name and name != base else (name or base)


# --------------------------------------------------------------------------------------
# trajectory.png
# --------------------------------------------------------------------------------------

def short_numbers(text):
    """Decimal numbers in an event detail to 4 significant figures ("FD* = 4721.363960 >
    30.664850" -> "FD* = 4721 > 30.66")."""
    import re
    return re.sub(r"(?<![\w.])-?\d+\.\d+(?:[eE][-+]?\d+)?",
                  lambda m: "%.4g" % float(m.group(0)), text)


def mark_events(axes, events, tmin, tmax):
    """Vertical lines for events within [tmin, tmax]; returns legend handles."""
    from matplotlib.lines import Line2D
    handles = {}
    for t, ev, detail in events:
        if not (tmin <= t <= tmax):
            continue
        color, ls, lw, label = EVENT_STYLE.get(ev, OTHER_EVENT_STYLE)
        if label is None:
            label = ev
        if ev in ("fault_start", "fault_end", "fdi_isolation", "fdi_alarm") and detail:
            label = "%s: %s" % (label, short_numbers(detail))
        for ax in axes:
            ax.axvline(t, color=color, linestyle=ls, linewidth=lw, alpha=0.8, zorder=1)
        if label not in handles:
            handles[label] = Line2D([], [], color=color, linestyle=ls, linewidth=lw,
                                    label=label)
    return list(handles.values())

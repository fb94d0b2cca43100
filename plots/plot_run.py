#!/usr/bin/python3
"""Plot a rocketsim run directory.

Usage:
    /usr/bin/python3 plots/plot_run.py RUN_DIR [--out DIR]

Reads RUN_DIR/trajectory.csv (required), events.csv, summary.json and, when present,
fdi_gyro.csv / fdi_accel.csv ('#' comment lines such as the run id line are skipped),
and writes PNG figures (default into RUN_DIR/plots/):

    trajectory.png                 flight overview with staging and fault events
    fdi_<channel>_detection.png    FD(t) (uncompensated) above, FD*(t) (compensated) below
    fdi_<channel>_fault<k>_zoom.png  the same two statistics, sample by sample, from 3 s
                                   before the onset of the channel's k-th fault to 3 s
                                   after its isolation (or detection; 10 s after the
                                   onset if never detected)
    fdi_<channel>_isolation.png    FI_j(t) above, FI*_j(t) below, one line per sensor
    fdi_<channel>_parity.png       parity vector p(t) above, compensated p*(t) below

These mirror the paper's Figs. 2-7 (detection and isolation functions against time,
uncompensated vs compensated). The statistic that makes the channel's decisions
(summary.json fdi.<channel>.decide, FD* unless decide: raw) is labelled "decides"; the
other one is labelled monitor only and its threshold exceedances are not drawn as alarms.
For each fault a side box states the detection and isolation times and the peak of the
deciding statistic after the onset divided by the threshold and by its maximum in the
10 s before the onset. Each PNG carries a JSON "Description" text chunk with its titles,
labels, texts and axis limits. Standard library + numpy + matplotlib (Agg) only.

Exit status: 0 all figures written; 1 some optional figure could not be made (reason on
stderr, e.g. a fault whose onset lies outside the FDI record); 2 bad arguments, unusable
run directory or matplotlib/numpy unavailable.
"""

import argparse
import json
import math
import os
import sys

sys.dont_write_bytecode = True   # importing plot_common leaves no __pycache__ beside the scripts
import plot_common  # noqa: E402  (beside this file, or embedded by `rocketsim`)
from plot_common import (CHANNEL_TITLE, CHANNELS, DRAW_BUCKETS, RunError,  # noqa: E402
                         bucket_median, check_run_ids, envelope, fail, fault_label,
                         import_plotting, positive, read_events, read_numeric_csv,
                         read_summary, warn)

PROG = "rocketsim plot"
plot_common.PROG = PROG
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


def plot_trajectory(run_dir, out_dir, traj, events, summary, np, plt, written):
    t = traj["t_s"]
    fig, axs = plt.subplots(4, 2, figsize=(14, 12), sharex=True)
    axs = axs.ravel()
    fig.suptitle("rocketsim flight overview: %s" % run_title(summary, run_dir), fontsize=14)

    def legend(ax, extra=(), **kw):
        h, lab = ax.get_legend_handles_labels()
        for other in extra:
            h2, l2 = other.get_legend_handles_labels()
            h, lab = h + h2, lab + l2
        if h:
            ax.legend(h, lab, loc=kw.get("loc", "best"), fontsize=8, framealpha=0.85)

    # 1 altitude
    ax = axs[0]
    v = col(traj, "alt_m", np)
    if v is not None:
        ax.plot(t, v / 1e3, color="tab:blue")
    ax.set_ylabel("altitude [km]")
    ax.set_title("Altitude")

    # 2 speed and Mach
    ax = axs[1]
    v = col(traj, "speed_m_s", np)
    if v is not None:
        ax.plot(t, v, color="tab:blue", label="speed (Earth-relative)")
    ax.set_ylabel("speed [m/s]")
    ax.set_title("Speed and Mach number")
    m = col(traj, "mach", np)
    if m is not None:
        ax2 = ax.twinx()
        ax2.plot(t, m, color="tab:orange", label="Mach")
        ax2.set_ylabel("Mach [-]")
        legend(ax, [ax2], loc="upper left")
    else:
        legend(ax, loc="upper left")

    # 3 attitude
    ax = axs[2]
    for name, lab, c in (("yaw_deg", "yaw", "tab:blue"), ("pitch_deg", "pitch", "tab:orange"),
                         ("roll_deg", "roll", "tab:green")):
        v = col(traj, name, np)
        if v is not None:
            ax.plot(t, break_wraps(v, np), color=c, label=lab)
    ax.set_ylabel("angle [deg]")
    ax.set_title("Attitude (3-2-1 Euler angles)")
    legend(ax)

    # 4 body rates
    ax = axs[3]
    for name, lab, c in (("omega_x_rad_s", "p (x, roll)", "tab:blue"),
                         ("omega_y_rad_s", "q (y, pitch)", "tab:orange"),
                         ("omega_z_rad_s", "r (z, yaw)", "tab:green")):
        v = col(traj, name, np)
        if v is not None:
            ax.plot(t, v * RAD_TO_DEG, color=c, label=lab, linewidth=1.0)
    ax.set_ylabel("body rate [deg/s]")
    ax.set_title("Body angular rates")
    legend(ax)

    # 5 specific force
    ax = axs[4]
    for name, lab, c in (("f_imu_x_m_s2", "x", "tab:blue"), ("f_imu_y_m_s2", "y", "tab:orange"),
                         ("f_imu_z_m_s2", "z", "tab:green")):
        v = col(traj, name, np)
        if v is not None:
            ax.plot(t, v / G0, color=c, label=lab, linewidth=1.0)
    v = col(traj, "f_imu_g", np)
    if v is not None:
        ax.plot(t, v, color="black", label="|f|", linewidth=1.2)
    ax.set_ylabel("specific force [g]")
    ax.set_title("Specific force at the IMU (body axes)")
    legend(ax)

    # 6 dynamic pressure
    ax = axs[5]
    v = col(traj, "qbar_Pa", np)
    if v is not None:
        ax.plot(t, v / 1e3, color="tab:blue")
    ax.set_ylabel("dynamic pressure [kPa]")
    ax.set_title("Dynamic pressure")

    # 7 total angle of attack
    ax = axs[6]
    v = col(traj, "alpha_total_deg", np)
    if v is not None:
        ax.plot(t, v, color="tab:blue")
    ax.set_ylabel("total angle of attack [deg]")
    ax.set_title("Total angle of attack")

    # 8 thrust and mass
    ax = axs[7]
    v = col(traj, "thrust_N", np)
    if v is not None:
        ax.plot(t, v / 1e3, color="tab:blue", label="thrust")
    ax.set_ylabel("thrust [kN]")
    ax.set_title("Thrust and mass")
    m = col(traj, "mass_kg", np)
    if m is not None:
        ax2 = ax.twinx()
        ax2.plot(t, m / 1e3, color="tab:orange", label="mass")
        ax2.set_ylabel("mass [t]")
        legend(ax, [ax2], loc="upper right")
    else:
        legend(ax, loc="upper right")

    tmin, tmax = float(np.nanmin(t)), float(np.nanmax(t))
    for ax in axs:
        ax.grid(True, alpha=0.3)
        if tmax > tmin:
            ax.set_xlim(tmin, tmax)
    for ax in axs[-2:]:
        ax.set_xlabel("time [s]")
    handles = mark_events(axs, events, tmin, tmax)
    fig.tight_layout(rect=(0, 0.045 if handles else 0, 1, 0.97))
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 5), fontsize=9,
                   title="events", title_fontsize=9, frameon=False)
    finish(fig, os.path.join(out_dir, "trajectory.png"), written)


# --------------------------------------------------------------------------------------
# fdi_<channel>_*.png
# --------------------------------------------------------------------------------------

def sensor_count(fdi):
    n = 0
    while "fi_%d" % (n + 1) in fdi:
        n += 1
    return n


# FDI figures: vertical event lines go under the curves (a one-sample spike at the
# isolation tick must stay visible).
EVENT_Z = 1.5


def mark_faults(ax, channel, faults, first):
    for f in faults:
        lab = "fault onset: %s" % fault_label(channel, f) if first else None
        ax.axvline(f["onset_s"], color="tab:red", linestyle="--", linewidth=1.5, zorder=EVENT_Z,
                   label=lab)
        if f["end_s"] is not None:
            ax.axvline(f["end_s"], color="tab:red", linestyle=":", linewidth=1.5, zorder=EVENT_Z,
                       label="fault end" if first else None)


def isolations(fdi, np):
    """[(t, sensor 1-based)] from the isolated_sensor column."""
    iso = fdi.get("isolated_sensor")
    if iso is None:
        return []
    t = fdi["t_s"]
    k = np.flatnonzero(np.nan_to_num(iso, nan=0.0) > 0.5)
    return [(float(t[i]), int(round(iso[i]))) for i in k]


def mark_isolations(ax, isos, first, span=None):
    """Isolation lines with their sensor; span (tmin, tmax) of the axis puts the labels of
    the last 12 % on the left of their line (inside the axes)."""
    import matplotlib.transforms as mtransforms
    trans = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
    for i, (t, j) in enumerate(isos):
        ax.axvline(t, color="tab:purple", linestyle="-", linewidth=1.4, zorder=EVENT_Z,
                   label="isolation" if first and i == 0 else None)
        left = span is not None and t > span[0] + 0.88 * (span[1] - span[0])
        ax.text(t, 0.98, "isolated %d " % j if left else " isolated %d" % j, transform=trans,
                color="tab:purple", fontsize=8, va="top", ha="right" if left else "left",
                rotation=0, zorder=4,
                bbox=dict(facecolor="white", alpha=0.7, edgecolor="none", pad=1))


def time_span(t, np):
    return (float(np.nanmin(t)), float(np.nanmax(t))) if t.size else None


def shade_states(ax, fdi, np, first):
    """Light background where the channel is detect-only (2) or without redundancy (3)."""
    st = fdi.get("state")
    if st is None:
        return
    t = fdi["t_s"]
    for code, color, lab in ((2, "0.85", "detect-only"), (3, "0.65", "no redundancy")):
        tf, f = envelope_flag(t, np.isfinite(st) & (np.round(st) == code), np)
        if np.any(f):
            ax.fill_between(tf, 0, 1, where=f, step="post", transform=ax.get_xaxis_transform(),
                            color=color, alpha=0.5, linewidth=0, label=lab if first else None)


def figure_legend(fig, axes, ncol_max=5, lift=0.0):
    """One legend below the panels with the unique entries of all axes (keeps the data
    area free), lift (figure fraction) above the bottom edge. Returns the bottom margin
    (figure fraction) to leave for it."""
    handles, labels = [], []
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    if not handles:
        return 0.0
    ncol = min(len(handles), ncol_max)
    rows = (len(handles) + ncol - 1) // ncol
    fig.legend(handles, labels, loc="lower center", ncol=ncol, fontsize=9, frameon=False,
               bbox_to_anchor=(0.5, lift))
    return lift + 0.012 + 0.034 * rows


def finish_fdi(fig, axes, path, written, ncol_max=5, lift=0.0):
    axes[-1].set_xlabel("time [s]")
    bottom = figure_legend(fig, axes, ncol_max, lift)
    fig.tight_layout(rect=(0, bottom, 1, 0.96))
    finish(fig, path, written)


# --------------------------------------------------------------------------------------
# Which statistic decides, what the channel did after each fault, the numbers quoted
# --------------------------------------------------------------------------------------

STAT_NAME = {"raw": "FD", "compensated": "FD*"}
STAT_COLUMN = {"raw": "fd", "compensated": "fd_star"}
FLAG_COLUMN = {"raw": "alarm_raw", "compensated": "alarm_comp"}
PRE_ONSET_S = 10.0      # fault-free reference: this long before an onset
ZOOM_BEFORE_S = 3.0     # fault zoom: from this long before the onset ...
ZOOM_AFTER_S = 3.0      # ... to this long after the isolation (or the detection)
UNDETECTED_S = 10.0     # a fault never detected: zoom and peak over this long after onset
PERSISTENCE_MAX_N = 64  # longest m-of-N persistence window of a channel (fdi/channel.h)
EPS_T = 1e-9


class FigureSkipped(Exception):
    """An optional figure that the data cannot support (warning, exit 1)."""


def decision_statistic(channel, summary, events, fdi, np):
    """'compensated' (the channel decides on FD*), 'raw' (on FD), or None (cannot tell).

    summary.json fdi.<channel>.decide is authoritative; then the fdi_alarm events, whose
    detail names the statistic ("accel FD* = 41.2 > 16.3"); then the data: FD* all NaN
    means no compensation filter, so FD decides; else the statistic whose per-sample
    exceedances (alarm_raw / alarm_comp) precede every sample of the decision column
    alarm within the longest persistence window."""
    s = summary.get("fdi")
    d = s.get(channel) if isinstance(s, dict) else None
    if isinstance(d, dict) and d.get("decide") in STAT_NAME:
        return d["decide"]
    for _, ev, detail in events:
        words = detail.replace(",", " ").split()
        if ev != "fdi_alarm" or not words or words[0] != channel:
            continue
        if "FD*" in words[1:]:
            return "compensated"
        if "FD" in words[1:]:
            return "raw"
    if col(fdi, "fd_star", np) is None and col(fdi, "fd", np) is not None:
        return "raw"
    alarm = fdi.get("alarm")
    if alarm is None:
        return None
    on = np.nan_to_num(alarm, nan=0.0) > 0.5
    if not np.any(on):
        return None
    explaining = []
    k = np.arange(on.size)
    for key, flag in FLAG_COLUMN.items():
        f = fdi.get(flag)
        if f is None:
            continue
        c = np.concatenate(([0], np.cumsum(np.nan_to_num(f, nan=0.0) > 0.5)))
        recent = c[k + 1] - c[np.maximum(k + 1 - PERSISTENCE_MAX_N, 0)]
        if np.all(recent[on] > 0):
            explaining.append(key)
    return explaining[0] if len(explaining) == 1 else None


def fault_outcome(fdi, f, np):
    """What the channel did from the onset of fault f on (from the fdi csv): detected_s,
    the first sample at or after the onset with the decision alarm set; isolated_s and
    isolated_sensor, the first isolation at or after the onset. None if it did not happen."""
    t = fdi["t_s"]
    from_onset = t >= f["onset_s"] - EPS_T
    out = {"detected_s": None, "isolated_s": None, "isolated_sensor": None}
    a = fdi.get("alarm")
    if a is not None:
        k = np.flatnonzero(from_onset & (np.nan_to_num(a, nan=0.0) > 0.5))
        if k.size:
            out["detected_s"] = float(t[k[0]])
    iso = fdi.get("isolated_sensor")
    if iso is not None:
        k = np.flatnonzero(from_onset & (np.nan_to_num(iso, nan=0.0) > 0.5))
        if k.size:
            out["isolated_s"] = float(t[k[0]])
            out["isolated_sensor"] = int(round(float(iso[k[0]])))
    return out


def fault_windows(f, outcome):
    """((peak_t0, peak_t1, what), (zoom_t0, zoom_t1)) in s.

    Peak window: from the onset to the isolation (the tick that isolates is still computed
    with the faulty sensor; after it the parity relation no longer holds that sensor),
    else to ZOOM_AFTER_S after the detection, else UNDETECTED_S after the onset.
    Zoom window: ZOOM_BEFORE_S before the onset to ZOOM_AFTER_S after the isolation, else
    after the detection, else to the end of the peak window."""
    t0 = f["onset_s"]
    if outcome["isolated_s"] is not None:
        p1, what = outcome["isolated_s"], "from onset to isolation"
        z1 = p1 + ZOOM_AFTER_S
    elif outcome["detected_s"] is not None:
        p1 = z1 = outcome["detected_s"] + ZOOM_AFTER_S
        what = "from onset to detection + %g s" % ZOOM_AFTER_S
    else:
        p1 = z1 = t0 + UNDETECTED_S
        what = "in the %g s after onset" % UNDETECTED_S
    return (t0, p1, what), (t0 - ZOOM_BEFORE_S, z1)


def decision_samples(fdi, decide, np):
    """Mask of the samples where the deciding statistic counts: finite and, for FD*, not
    flagged settling (compensated decisions are suppressed while the filter converges)."""
    v = fdi.get(STAT_COLUMN[decide])
    if v is None:
        return None
    ok = np.isfinite(v)
    st = fdi.get("settling")
    if decide == "compensated" and st is not None:
        ok &= ~(np.nan_to_num(st, nan=0.0) > 0.5)
    return ok


def fault_numbers(fdi, f, outcome, decide, np):
    """Numbers of the deciding statistic S around fault f, as a dict:
    peak (max S in the peak window) and t_peak, peak_over_threshold (max of S/threshold
    there) and threshold (at the peak), pre_max (max S in the PRE_ONSET_S before the
    onset) with pre_s (the length of record that window covers), peak_over_pre,
    pre_median and peak_over_pre_median (the same against the median),
    pre_over_threshold (max of S/threshold before the onset), and the peak window itself.
    Values are None when there are no samples."""
    t = fdi["t_s"]
    v = fdi.get(STAT_COLUMN[decide])
    thr = fdi.get("threshold")
    (p0, p1, what), _ = fault_windows(f, outcome)
    out = {"peak": None, "t_peak": None, "peak_over_threshold": None, "threshold": None,
           "pre_max": None, "pre_s": None, "peak_over_pre": None, "pre_over_threshold": None,
           "pre_median": None, "peak_over_pre_median": None,
           "window": (p0, p1), "window_what": what}
    ok = decision_samples(fdi, decide, np)
    if ok is None:
        return out
    after = np.flatnonzero(ok & (t >= p0 - EPS_T) & (t <= p1 + EPS_T))
    if after.size:
        i = after[np.argmax(v[after])]
        out["peak"], out["t_peak"] = float(v[i]), float(t[i])
        if thr is not None:
            ratio = v[after] / np.where(np.isfinite(thr[after]) & (thr[after] > 0),
                                        thr[after], np.nan)
            if np.any(np.isfinite(ratio)):
                out["peak_over_threshold"] = float(np.nanmax(ratio))
            if math.isfinite(thr[i]) and thr[i] > 0:
                out["threshold"] = float(thr[i])
    before = np.flatnonzero(ok & (t >= p0 - PRE_ONSET_S - EPS_T) & (t < p0 - EPS_T))
    if before.size:
        out["pre_max"] = float(np.max(v[before]))
        out["pre_s"] = p0 - float(t[before[0]])
        out["pre_median"] = float(np.median(v[before]))
        if out["peak"] is not None and out["pre_max"] > 0:
            out["peak_over_pre"] = out["peak"] / out["pre_max"]
        if out["peak"] is not None and out["pre_median"] > 0:
            out["peak_over_pre_median"] = out["peak"] / out["pre_median"]
        if thr is not None:
            tb = thr[before]
            r = v[before] / np.where(np.isfinite(tb) & (tb > 0), tb, np.nan)
            if np.any(np.isfinite(r)):
                out["pre_over_threshold"] = float(np.nanmax(r))
    return out


def fmt_ratio(x):
    """3 significant figures without exponents: 1650, 163, 17.8, 1.23, 0.0412."""
    if x >= 100.0:
        return "%.0f" % x
    if x >= 10.0:
        return "%.1f" % x
    if x >= 1.0:
        return "%.2f" % x
    return "%.3g" % x


def fault_stats_text(channel, f, outcome, nums, decide, zoom_name=None):
    """The box that goes with one fault: onset, detection, isolation, and the peak of the
    deciding statistic S after the onset, each ratio saying what it compares."""
    s = STAT_NAME[decide]
    lines = ["%s, onset %.2f s" % (fault_label(channel, f), f["onset_s"])]
    det, iso = outcome["detected_s"], outcome["isolated_s"]
    if det is None:
        lines.append("not detected (no decision alarm on %s)" % s)
    else:
        lines.append("detected %.2f s (+%.2f s after onset)" % (det, det - f["onset_s"]))
    if iso is None:
        lines.append("not isolated")
    else:
        wrong = f["sensor"] is not None and f["sensor"] != outcome["isolated_sensor"]
        lines.append("isolated %.2f s (+%.2f s), sensor %d%s"
                     % (iso, iso - f["onset_s"], outcome["isolated_sensor"],
                        " (WRONG SENSOR)" if wrong else ""))
    if nums["peak"] is None:
        lines.append("no %s samples %s" % (s, nums["window_what"]))
    else:
        lines.append("%s %s: peak %.4g (%.2f s)"
                     % (s, nums["window_what"], nums["peak"], nums["t_peak"]))
        if nums["peak_over_threshold"] is not None:
            lines.append("peak %s / threshold%s = %sx"
                         % (s, " %.4g" % nums["threshold"] if nums["threshold"] else "",
                            fmt_ratio(nums["peak_over_threshold"])))
        if nums["peak_over_pre"] is not None:
            lines.append("peak %s / max %s in %.3g s before onset = %sx"
                         % (s, s, nums["pre_s"], fmt_ratio(nums["peak_over_pre"])))
        if nums["peak_over_pre_median"] is not None:
            lines.append("peak %s / median %s in %.3g s before onset = %sx"
                         % (s, s, nums["pre_s"], fmt_ratio(nums["peak_over_pre_median"])))
        elif nums["pre_max"] is None:
            lines.append("no %s samples in the %g s before onset" % (s, PRE_ONSET_S))
    if zoom_name:
        lines.append("zoom: %s" % zoom_name)
    return "\n".join(lines)


def zoom_name(channel, k):
    return "fdi_%s_fault%d_zoom.png" % (channel, k + 1)


def panel_roles(decide):
    """{'fd': role, 'fd_star': role}: 'decides', 'monitor' or None (unknown)."""
    if decide is None:
        return {"fd": None, "fd_star": None}
    return {key: ("decides" if key == STAT_COLUMN[decide] else "monitor")
            for key in ("fd", "fd_star")}


def exceed_fraction(fdi, key, np):
    """(samples above threshold, samples compared) for column key."""
    v, thr = fdi.get(key), fdi.get("threshold")
    if v is None or thr is None:
        return 0, 0
    ok = np.isfinite(v) & np.isfinite(thr)
    return int(np.count_nonzero(v[ok] > thr[ok])), int(np.count_nonzero(ok))


TEXT_BOX = dict(facecolor="white", alpha=0.9, edgecolor="0.6", boxstyle="round,pad=0.5")
SIDE_TEXT_X = 0.715     # figure fraction where the side column of text starts


def side_text(fig, ax, text, fontsize=8.5):
    """A box of text in the figure's right-hand column, level with the top of ax (keeps
    the data area free whatever the curves do)."""
    fig.text(SIDE_TEXT_X, ax.get_position().y1, text, ha="left", va="top",
             fontsize=fontsize, family="monospace", bbox=TEXT_BOX, wrap=False)


def monitor_note(fdi, key, decide, np):
    n_above, n = exceed_fraction(fdi, key, np)
    s, d = STAT_NAME["raw" if key == "fd" else "compensated"], STAT_NAME[decide]
    lines = ["%s: monitor only" % s, "decisions use %s" % d]
    if n:
        lines.append("%s > threshold in %.1f%%" % (s, 100.0 * n_above / n))
        lines.append("of %d samples: no alarm," % n)
        lines.append("no decision is taken on %s" % s)
    return "\n".join(lines)


def wrap_side(text, width=52):
    """Side-column lines longer than width are broken at spaces (monospace box)."""
    import textwrap
    out = []
    for line in text.split("\n"):
        out.extend(textwrap.wrap(line, width=width, subsequent_indent="  ") or [""])
    return "\n".join(out)


def plot_detection(run_dir, out_dir, channel, fdi, faults, decide, summary, np, plt,
                   written):
    t = fdi["t_s"]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(14, 7.5), sharex=True)
    window = None
    fig.suptitle("FDI detection function, %s: %s" % (CHANNEL_TITLE[channel],
                                                       run_title(summary, run_dir)))
    thr = fdi.get("threshold")
    isos = isolations(fdi, np)
    roles = panel_roles(decide)
    dname = STAT_NAME.get(decide)
    # The statistic the fault numbers are about: the deciding one (FD* when not recorded).
    stat = decide or ("compensated" if col(fdi, "fd_star", np) is not None else "raw")
    per_fault = []
    for f in faults:
        outcome = fault_outcome(fdi, f, np)
        per_fault.append((f, outcome, fault_numbers(fdi, f, outcome, stat, np)))
    alarm_t = rising_edges(t, fdi["alarm"], np) if "alarm" in fdi else np.array([])
    for ax, key, flag, title, lab in (
            (ax1, "fd", "alarm_raw", "uncompensated", "FD"),
            (ax2, "fd_star", "alarm_comp", "compensated", "FD*")):
        v = col(fdi, key, np)
        role = roles[key]
        if key == STAT_COLUMN[stat]:
            for i, (_, _, nums) in enumerate(per_fault):
                if nums["peak"] is not None and nums["peak"] > 0:
                    ax.plot([nums["t_peak"]], [nums["peak"]], linestyle="none", marker="o",
                            markersize=8, markerfacecolor="none", markeredgecolor="tab:red",
                            markeredgewidth=1.5, zorder=6,
                            label="peak %s after onset (see zoom)" % lab if i == 0 else None)
        shade_states(ax, fdi, np, True)
        if flag in fdi and role != "monitor":
            shade_flag(ax, t, fdi[flag], np, "gold",
                       "%s > threshold (per sample)" % lab if role == "decides"
                       else "above threshold (%s)" % flag, alpha=0.3)
        if v is not None:
            window = plot_series(ax, t, positive(v, np), np,
                                 "tab:blue" if role != "monitor" else "tab:cyan",
                                 "detection function" if role is None else
                                 "%s (%s)" % (lab, "decides" if role == "decides"
                                               else "monitor only"),
                                 linewidth=0.9) or window
        if thr is not None and np.any(np.isfinite(thr)):
            ax.plot(t, thr, color="black", linewidth=1.2, linestyle="-", drawstyle="steps-post",
                    label="threshold", zorder=2)
        mark_faults(ax, channel, faults, True)
        for i, ta in enumerate(alarm_t):
            ax.axvline(ta, color="tab:orange", linewidth=1.4, zorder=EVENT_Z,
                       label=("decision alarm (on %s)" % dname if dname else "alarm declared")
                       if i == 0 else None)
        mark_isolations(ax, isos, True, time_span(t, np))
        if v is None or not set_log_if_useful(ax, [v] + ([thr] if thr is not None else []),
                                              np, force=True):
            ax.text(0.5, 0.5, "no positive %s values" % lab, transform=ax.transAxes,
                    ha="center", va="center", color="0.4")
        log = ax.get_yscale() == "log"
        if role == "monitor":
            ax.set_ylabel("%s [-]%s\nmonitor only" % (lab, ", log" if log else ""))
            ax.set_title("%s %s = |%s|^2 / sigma^2 (monitor only: decisions use %s)"
                         % (title.capitalize(), lab, "p" if key == "fd" else "p*", dname),
                         fontsize=11)
        else:
            ax.set_ylabel("%s [-]%s" % (lab, " (chi-square, log)" if log else ""))
            ax.set_title("%s detection function %s = |%s|^2 / sigma^2%s"
                         % (title.capitalize(), lab, "p" if key == "fd" else "p*",
                            ": decides (alarm, isolation)" if role == "decides" else ""),
                         fontsize=11)
        ax.grid(True, which="major", alpha=0.3)
        ax.grid(True, which="minor", alpha=0.1)
    if t.size > 1:
        ax2.set_xlim(float(np.nanmin(t)), float(np.nanmax(t)))
    lift = dense_note(fig, window)
    ax2.set_xlabel("time [s]")
    bottom = figure_legend(fig, (ax1, ax2), 5, lift)
    fig.tight_layout(rect=(0, bottom, SIDE_TEXT_X - 0.01, 0.96))
    # Side column: what each panel is and, for the deciding one, what each fault did.
    dec_ax = ax1 if STAT_COLUMN[stat] == "fd" else ax2
    mon_ax = ax2 if dec_ax is ax1 else ax1
    if decide is not None and col(fdi, STAT_COLUMN["raw" if stat == "compensated"
                                                   else "compensated"], np) is not None:
        side_text(fig, mon_ax, wrap_side(monitor_note(
            fdi, "fd" if mon_ax is ax1 else "fd_star", decide, np)))
    blocks = []
    if decide is None:
        blocks.append("decision statistic not recorded;\nnumbers below are for %s"
                      % STAT_NAME[stat])
    for k, (f, outcome, nums) in enumerate(per_fault[:3]):
        blocks.append(fault_stats_text(channel, f, outcome, nums, stat, zoom_name(channel, k)))
    if len(faults) > 3:
        blocks.append("%d more faults: see the zoom figures" % (len(faults) - 3))
    # Isolations that are no fault's first isolation after its onset (a healthy sensor
    # isolated, or a second one) are decisions too: list them, they are easy to miss.
    attributed = {o["isolated_s"] for _, o, _ in per_fault if o["isolated_s"] is not None}
    faulty = {f["sensor"] for f in faults if f["sensor"] is not None}
    other = [(ti, j) for ti, j in isos if not any(abs(ti - a) < EPS_T for a in attributed)]
    if other:
        lines = ["other isolations:"]
        for ti, j in other[:4]:
            lines.append("  sensor %d at %.2f s%s" % (j, ti, "" if j in faulty
                                                       else " (no fault on it)"))
        if len(other) > 4:
            lines.append("  and %d more" % (len(other) - 4))
        blocks.append("\n".join(lines))
    if not faults:
        n_above, n = exceed_fraction(fdi, STAT_COLUMN[stat], np)
        s = STAT_NAME[stat]
        lines = ["no fault injected on this channel"]
        if n:
            lines.append("%s > threshold: %d of %d samples (%.3g%%)"
                         % (s, n_above, n, 100.0 * n_above / n))
        lines.append("decision alarms: %d" % len(alarm_t))
        blocks.append("\n".join(lines))
    side_text(fig, dec_ax, wrap_side("\n\n".join(blocks)))
    finish(fig, os.path.join(out_dir, "fdi_%s_detection.png" % channel), written)


def label_marks(ax, marks, tol):
    """Names of the vertical marks at the top of ax, the marks less than tol apart
    sharing one label ("onset = detected = isolated")."""
    import matplotlib.transforms as mtransforms
    trans = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
    groups = []
    for t, name in sorted(marks, key=lambda m: m[0]):  # stable: onset first
        if groups and t - groups[-1][0] <= tol:
            groups[-1][1].append(name)
        else:
            groups.append((t, [name]))
    for i, (t, names) in enumerate(groups):
        ax.text(t, 0.97 - 0.09 * (i % 2), " " + " = ".join(names), transform=trans,
                fontsize=8, color="0.15", ha="left", va="top", zorder=7,
                bbox=dict(facecolor="white", alpha=0.8, edgecolor="none", pad=1))


def plot_fault_zoom(run_dir, out_dir, channel, fdi, faults, k, decide, summary, np, plt,
                    written):
    """fdi_<channel>_fault<k>_zoom.png: FD and FD* against the threshold from shortly
    before the onset of fault k to shortly after its isolation, sample by sample."""
    f = faults[k]
    t = fdi["t_s"]
    outcome = fault_outcome(fdi, f, np)
    (p0, p1, _), (z0, z1) = fault_windows(f, outcome)
    tmin, tmax = float(np.nanmin(t)), float(np.nanmax(t))
    x0, x1 = max(z0, tmin), min(z1, tmax)
    if not (tmin - EPS_T <= f["onset_s"] <= tmax + EPS_T) or x1 <= x0:
        raise FigureSkipped("%s onset %.6g s is outside the FDI record (%.6g to %.6g s): "
                            "no %s" % (fault_label(channel, f), f["onset_s"], tmin, tmax,
                                       zoom_name(channel, k)))
    sel = np.flatnonzero((t >= x0 - EPS_T) & (t <= x1 + EPS_T))
    i0, i1 = max(int(sel[0]) - 1, 0), min(int(sel[-1]) + 1, t.size - 1)
    sub = {name: a[i0:i1 + 1] for name, a in fdi.items()}
    ts = sub["t_s"]
    stat = decide or ("compensated" if col(fdi, "fd_star", np) is not None else "raw")
    roles = panel_roles(decide)
    dname = STAT_NAME[stat]
    thr = sub.get("threshold")

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(14, 7.5), sharex=True)
    fig.suptitle("FDI fault %d zoom, %s: %s, %s"
                 % (k + 1, CHANNEL_TITLE[channel], fault_label(channel, f),
                    run_title(summary, run_dir)))
    det, iso = outcome["detected_s"], outcome["isolated_s"]
    markers = ts.size <= 1500
    sample_dt = float(np.median(np.diff(ts))) if ts.size > 1 else 0.0
    for ax, key, flag, title, lab in (
            (ax1, "fd", "alarm_raw", "uncompensated", "FD"),
            (ax2, "fd_star", "alarm_comp", "compensated", "FD*")):
        role = roles[key]
        v = col(sub, key, np)
        shade_states(ax, sub, np, True)
        if flag in sub and role != "monitor":
            shade_flag(ax, ts, sub[flag], np, "gold", "%s > threshold (per sample)" % lab
                       if role == "decides" else "above threshold (%s)" % flag, alpha=0.3)
        if v is not None:
            ax.plot(ts, positive(v, np), color="tab:blue" if role != "monitor" else "tab:cyan",
                    linewidth=0.9, marker="." if markers else None, markersize=4, zorder=3,
                    label="%s samples" % lab if role is None else "%s samples (%s)"
                    % (lab, "decides" if role == "decides" else "monitor only"))
        if thr is not None and np.any(np.isfinite(thr)):
            ax.plot(ts, thr, color="black", linewidth=1.3, drawstyle="steps-post",
                    label="threshold", zorder=2)
        marks = [(f["onset_s"], "onset")]
        ax.axvline(f["onset_s"], color="tab:red", linestyle="--", linewidth=1.6,
                   zorder=EVENT_Z + 0.2, label="fault onset %.2f s" % f["onset_s"])
        if f["end_s"] is not None and x0 <= f["end_s"] <= x1:
            marks.append((f["end_s"], "fault end"))
            ax.axvline(f["end_s"], color="tab:red", linestyle=":", linewidth=1.6,
                       zorder=EVENT_Z + 0.2, label="fault end %.2f s" % f["end_s"])
        if det is not None and det <= x1:
            marks.append((det, "detected"))
            ax.axvline(det, color="tab:orange", linewidth=3.5, alpha=0.7, zorder=EVENT_Z,
                       label="detected %.2f s (decision alarm on %s)" % (det, dname))
        if iso is not None and iso <= x1:
            marks.append((iso, "isolated"))
            ax.axvline(iso, color="tab:purple", linestyle=(0, (2, 2)), linewidth=1.5,
                       zorder=EVENT_Z + 0.1,
                       label="isolated %.2f s (sensor %d)" % (iso, outcome["isolated_sensor"]))
        label_marks(ax, marks, 0.5 * sample_dt)
        if key == STAT_COLUMN[stat]:
            nums = fault_numbers(fdi, f, outcome, stat, np)
            if nums["peak"] is not None and nums["peak"] > 0:
                ax.plot([nums["t_peak"]], [nums["peak"]], linestyle="none", marker="o",
                        markersize=8, markerfacecolor="none", markeredgecolor="tab:red",
                        markeredgewidth=1.5, zorder=6,
                        label="peak %s %.4g = %sx threshold"
                        % (lab, nums["peak"], fmt_ratio(nums["peak_over_threshold"]))
                        if nums["peak_over_threshold"] is not None
                        else "peak %s %.4g" % (lab, nums["peak"]))
        if v is None or not set_log_if_useful(ax, [v] + ([thr] if thr is not None else []),
                                              np, force=True):
            ax.text(0.5, 0.5, "no positive %s values in this window" % lab,
                    transform=ax.transAxes, ha="center", va="center", color="0.4")
        log = ax.get_yscale() == "log"
        if role == "monitor":
            ax.set_ylabel("%s [-]%s\nmonitor only" % (lab, ", log" if log else ""))
            ax.set_title("%s %s (monitor only: decisions use %s)"
                         % (title.capitalize(), lab, dname), fontsize=11)
        else:
            ax.set_ylabel("%s [-]%s" % (lab, ", log" if log else ""))
            ax.set_title("%s %s%s" % (title.capitalize(), lab, ": decides (alarm, isolation)"
                                      if role == "decides" else ""), fontsize=11)
        ax.grid(True, which="major", alpha=0.3)
        ax.grid(True, which="minor", alpha=0.1)
    ax2.set_xlim(x0, x1)
    ax2.set_xlabel("time [s]")
    bottom = figure_legend(fig, (ax1, ax2), 4)
    fig.tight_layout(rect=(0, bottom, SIDE_TEXT_X - 0.01, 0.96))
    dec_ax = ax1 if STAT_COLUMN[stat] == "fd" else ax2
    mon_ax = ax2 if dec_ax is ax1 else ax1
    nums = fault_numbers(fdi, f, outcome, stat, np)
    text = fault_stats_text(channel, f, outcome, nums, stat)
    if decide is None:
        text = "decision statistic not recorded;\nnumbers are for %s\n\n" % dname + text
    side_text(fig, dec_ax, wrap_side(text))
    mstat = "raw" if stat == "compensated" else "compensated"
    if col(fdi, STAT_COLUMN[mstat], np) is not None:
        m = fault_numbers(fdi, f, outcome, mstat, np)
        ms = STAT_NAME[mstat]
        lines = ["%s: %s" % (ms, "monitor only, decisions use %s" % dname if decide
                             else "the other statistic")]
        if m["peak_over_threshold"] is not None:
            lines.append("max %s / threshold %s = %sx" % (ms, m["window_what"],
                                                           fmt_ratio(m["peak_over_threshold"])))
        if m["pre_over_threshold"] is not None:
            lines.append("max %s / threshold in %.3g s before onset = %sx"
                         % (ms, m["pre_s"], fmt_ratio(m["pre_over_threshold"])))
        if decide:
            lines.append("(no decision is taken on %s)" % ms)
        side_text(fig, mon_ax, wrap_side("\n".join(lines)))
    finish(fig, os.path.join(out_dir, zoom_name(channel, k)), written)


def faulty_sensors(faults, isos):
    s = {f["sensor"] for f in faults if f["sensor"] is not None}
    if not s:
        s = {j for _, j in isos}
    return s


def plot_isolation(run_dir, out_dir, channel, fdi, faults, summary, np, plt, written):
    t = fdi["t_s"]
    n = sensor_count(fdi)
    isos = isolations(fdi, np)
    bad = faulty_sensors(faults, isos)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=FIGSIZE, sharex=True)
    window = None
    fig.suptitle("FDI isolation functions, %s: %s" % (CHANNEL_TITLE[channel],
                                                       run_title(summary, run_dir)))
    cmap = plt.get_cmap("tab10")
    for ax, prefix, title, lab in ((ax1, "fi_", "uncompensated", "FI"),
                                   (ax2, "fi_star_", "compensated", "FI*")):
        arrays = []
        healthy = [positive(fdi["%s%d" % (prefix, j)], np) for j in range(1, n + 1)
                   if j not in bad and "%s%d" % (prefix, j) in fdi]
        if is_dense(t) and healthy:
            # Six overlapping noise envelopes are unreadable: one grey band holds every
            # sample of the healthy sensors, each sensor keeps its median line.
            import warnings
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                hs = np.vstack(healthy)
                tb, lo_b, hi_b = bucket_range(t, np.nanmin(hs, axis=0), np.nanmax(hs, axis=0),
                                              np)
            ax.fill_between(tb, lo_b, hi_b, step="post", color="0.55", alpha=0.3, linewidth=0,
                            zorder=1, label="other sensors: all samples (range)")
        for j in range(1, n + 1):
            v = fdi.get("%s%d" % (prefix, j))
            if v is None:
                continue
            arrays.append(v)
            emph = j in bad
            # Faulty sensor: thicker, red, on top; the others thin, colour-cycled (no red,
            # no purple: those mark faults and isolations).
            color = "tab:red" if emph else cmap(SENSOR_COLORS[(j - 1) % len(SENSOR_COLORS)])
            label = "sensor %d%s" % (j, " (faulty)" if emph and faults else
                                     (" (isolated)" if emph else ""))
            window = plot_series(ax, t, positive(v, np), np, color, label,
                                 linewidth=1.6 if emph else 0.7, zorder=3 if emph else 2,
                                 emph=emph, faint=emph) or window
        mark_faults(ax, channel, faults, True)
        mark_isolations(ax, isos, True, time_span(t, np))
        log = set_log_if_useful(ax, arrays, np)
        ax.set_ylabel("%s_j [-]%s" % (lab, " (log)" if log else ""))
        ax.set_title("%s isolation functions %s_j = (v_j . %s)^2 / (sigma^2 |v_j|^2)"
                     % (title.capitalize(), lab, "p" if ax is ax1 else "p*"), fontsize=11)
        ax.grid(True, which="major", alpha=0.3)
    if t.size > 1:
        ax2.set_xlim(float(np.nanmin(t)), float(np.nanmax(t)))
    lift = dense_note(fig, window)
    finish_fdi(fig, (ax1, ax2), os.path.join(out_dir, "fdi_%s_isolation.png" % channel),
               written, ncol_max=6, lift=lift)


def plot_parity(run_dir, out_dir, channel, fdi, faults, summary, np, plt, written):
    t = fdi["t_s"]
    scale, unit = PARITY_UNIT[channel]
    isos = isolations(fdi, np)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=FIGSIZE, sharex=True)
    window = None
    fig.suptitle("FDI parity vector, %s: %s" % (CHANNEL_TITLE[channel],
                                                 run_title(summary, run_dir)))
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink",
              "tab:gray", "tab:olive", "tab:cyan")
    for ax, prefix, title, lab in ((ax1, "p_", "uncompensated", "p"),
                                   (ax2, "p_star_", "compensated", "p*")):
        k = 1
        while "%s%d" % (prefix, k) in fdi:
            v = fdi["%s%d" % (prefix, k)]
            if np.any(np.isfinite(v)):
                window = plot_series(ax, t, v * scale, np, colors[(k - 1) % len(colors)],
                                     "%s_%d" % (lab, k), linewidth=0.8) or window
            k += 1
        ax.axhline(0.0, color="0.5", linewidth=0.6)
        mark_faults(ax, channel, faults, True)
        mark_isolations(ax, isos, True, time_span(t, np))
        ax.set_ylabel("%s [%s]" % (lab, unit))
        ax.set_title("%s parity vector %s (components)" % (title.capitalize(), lab),
                     fontsize=11)
        ax.grid(True, alpha=0.3)
    if t.size > 1:
        ax2.set_xlim(float(np.nanmin(t)), float(np.nanmax(t)))
    lift = dense_note(fig, window)
    finish_fdi(fig, (ax1, ax2), os.path.join(out_dir, "fdi_%s_parity.png" % channel), written,
               lift=lift)


# --------------------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------------------

def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="plot_run.py",
        description="Write PNG figures for a rocketsim run directory (trajectory overview "
                    "and, when fdi_<channel>.csv files are present, FDI detection, "
                    "isolation and parity figures).")
    ap.add_argument("run_dir", metavar="RUN_DIR", help="run directory (with trajectory.csv)")
    ap.add_argument("--out", metavar="DIR", default=None,
                    help="output directory (default RUN_DIR/plots)")
    args = ap.parse_args(argv)

    run_dir = args.run_dir
    if not os.path.isdir(run_dir):
        fail("run directory not found: %s" % run_dir)
    traj_path = os.path.join(run_dir, "trajectory.csv")
    fdi_present = [c for c in CHANNELS if os.path.isfile(os.path.join(run_dir, "fdi_%s.csv" % c))]
    has_traj = os.path.isfile(traj_path)
    if not has_traj and not fdi_present:
        fail("no trajectory.csv or fdi_<channel>.csv in %s (not a rocketsim run directory?)"
             % run_dir)
    summary_path = os.path.join(run_dir, "summary.json")
    if os.path.isfile(summary_path):
        check_run_ids(run_dir, read_summary(summary_path, object_warning=False))

    np, plt = import_plotting()

    out_dir = args.out if args.out is not None else os.path.join(run_dir, "plots")
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        fail("cannot create output directory %s: %s" % (out_dir, e.strerror or e))

    traj = None
    if has_traj:
        try:
            traj = read_numeric_csv(traj_path, np)
        except (OSError, RunError) as e:
            fail("cannot read %s: %s" % (traj_path, e))
        if "t_s" not in traj:
            fail("%s has no t_s column" % traj_path)
        if traj["t_s"].size == 0:
            fail("%s has no data rows" % traj_path)
    events = read_events(os.path.join(run_dir, "events.csv"))
    summary = read_summary(summary_path, object_warning=False)

    written = []
    status = 0
    if traj is None:
        warn("no trajectory.csv in %s (not among the run's outputs): no trajectory figure" % run_dir)
    else:
        try:
            plot_trajectory(run_dir, out_dir, traj, events, summary, np, plt, written)
        except OSError as e:
            fail("cannot write %s: %s" % (os.path.join(out_dir, "trajectory.png"), e))

    for channel in CHANNELS:
        path = os.path.join(run_dir, "fdi_%s.csv" % channel)
        if not os.path.isfile(path):
            continue
        try:
            fdi = read_numeric_csv(path, np)
        except (OSError, RunError) as e:
            warn("cannot read %s: %s; skipped" % (path, e))
            status = 1
            continue
        if "t_s" not in fdi or fdi["t_s"].size == 0:
            warn("%s has no t_s column or no rows; skipped" % path)
            status = 1
            continue
        faults = channel_faults(channel, summary, events)
        decide = decision_statistic(channel, summary, events, fdi, np)
        figures = [(plot_detection, (decide,))]
        figures += [(plot_fault_zoom, (k, decide)) for k in range(len(faults))]
        figures += [(plot_isolation, ()), (plot_parity, ())]
        for fn, extra in figures:
            try:
                if extra:
                    fn(run_dir, out_dir, channel, fdi, faults, *extra, summary, np, plt,
                       written)
                else:
                    fn(run_dir, out_dir, channel, fdi, faults, summary, np, plt, written)
            except FigureSkipped as e:
                warn(e)
                status = 1
            except OSError as e:
                warn("cannot write a %s figure: %s" % (channel, e))
                status = 1
            plt.close("all")

    for p in written:
        print(p)
    return status


if __name__ == "__main__":
    sys.exit(main())

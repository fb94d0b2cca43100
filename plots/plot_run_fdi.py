"""plot_run.py's FDI figures of a channel: fdi_<channel>_detection.png (FD and FD*),
_isolation.png (FI_j and FI*_j) and _parity.png (p and p*), and what they share with the
fault zooms: which statistic decides, what the channel did after each fault, the numbers
quoted, the side texts and the legends."""

import math
import os

from plot_common import CHANNEL_TITLE, fault_label, positive
from plot_run_helpers import (FIGSIZE, PARITY_UNIT, SENSOR_COLORS, bucket_range, col, dense_note,
                              envelope_flag, finish, is_dense, plot_series, rising_edges, run_title,
                              set_log_if_useful, shade_flag)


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

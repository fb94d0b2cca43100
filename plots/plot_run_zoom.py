"""plot_run.py's fault zooms: fdi_<channel>_fault<k>_zoom.png, FD and FD* sample by
sample around the k-th fault of a channel."""

import os

from plot_common import CHANNEL_TITLE, fault_label, positive
from plot_run_helpers import col, finish, run_title, set_log_if_useful, shade_flag
from plot_run_fdi import (EPS_T, EVENT_Z, SIDE_TEXT_X, STAT_COLUMN, STAT_NAME, FigureSkipped,
                          fault_numbers, fault_outcome, fault_stats_text, fault_windows,
                          figure_legend, fmt_ratio, panel_roles, shade_states, side_text,
                          wrap_side, zoom_name)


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

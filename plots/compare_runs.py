#!/usr/bin/python3
"""Compare the FDI detection of several rocketsim runs of the same fault scenario.

Usage:
    /usr/bin/python3 plots/compare_runs.py RUN_DIR [RUN_DIR ...] [--out DIR]
                                                  [--raw] [--tmin T] [--tmax T]

Typically the runs fly one fault scenario with different FDI settings, e.g. the
compensation regressor (fdi.<channel>.regressor = ls / model / truth). For each FDI
channel present in at least one run (fdi_gyro.csv, fdi_accel.csv) it writes one figure,

    compare_<channel>.png   FD*(t) (compensated detection function) of every run on one
                            log-scale axes, with the threshold, the fault onset(s) and each
                            run's detection time (vertical dash-dot line and a diamond on
                            its curve, in the run's colour); --raw adds the uncompensated
                            FD(t) of the first run in grey

into --out (default: RUN_DIR_1/compare/, next to RUN_DIR_1/plots/ of `rocketsim plot`),
and prints a table to stdout, one row per run, channel and fault of that channel:

    run  channel  onset_s  detected_s  delay_s  isolated  peak_fd_star

- run: the run label, the directory name plus " (REGRESSOR)" when summary.json has
  fdi.<channel>.regressor (the label of that run's curve in the legend too).
- detected_s / delay_s / isolated: the compensated (FD*) scoring of summary.json faults[]
  (first detection after the onset with the channel's persistence rule; the sensor the
  compensated isolation function FI* pointed at then); "-" when not detected.
- peak_fd_star: the largest FD* from the onset to the fault's end (or the next fault of
  the channel, or the end of the record).
A channel without a fault gets one row with "-" in the fault columns. After the table,
after one blank line, the paths of the PNGs written, one a line.

Every RUN_DIR must exist and hold summary.json (what `rocketsim run` writes), and every
file in it must carry the run id of that summary.json (the run_id= of its first comment
line): a directory that mixes files of different runs is refused.
Standard library + numpy + matplotlib (Agg) only.

Exit status: 0 all figures written; 1 some figure could not be written (reason on
stderr); 2 bad arguments, a missing run directory or summary.json, files of different runs in one
directory, no FDI file in any run, or matplotlib/numpy unavailable (one line on stderr, nothing written).
"""

import argparse
import math
import os
import sys

sys.dont_write_bytecode = True   # importing plot_common leaves no __pycache__ beside the scripts
import plot_common  # noqa: E402  (beside this file, or embedded by `rocketsim`)
from plot_common import (CHANNEL_TITLE, CHANNELS, DRAW_BUCKETS, RunError,  # noqa: E402
                         bucket_median, check_run_ids, envelope, fail, fault_label,
                         import_plotting, is_num, make_out_dir, positive, read_events,
                         read_numeric_csv, read_summary, warn)

PROG = "rocketsim compare"
plot_common.PROG = PROG
# Run colours: tab10 without red (fault onset) and grey (raw FD, threshold).
RUN_COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink",
              "tab:olive", "tab:cyan")
# Line styles of the runs' curves (runs often differ little: overlapping curves stay visible).
RUN_STYLES = ("-", (0, (5, 2)), (0, (1, 1.5)), (0, (6, 2, 1, 2)))
FIGSIZE = (11, 6.5)
DPI = 120


# --------------------------------------------------------------------------------------
# Input
# --------------------------------------------------------------------------------------

def channel_faults(channel, summary, events):
    """Faults of one channel, sorted by onset: dicts sensor, type, onset_s, end_s and
    detected_s, delay_s, isolated (the compensated scoring; None when not detected or
    not scored).

    summary.json faults[] (the FDI scoring) first; else imu.faults (onsets only); else the
    fault_start / fault_end events."""
    out = []
    for f in summary.get("faults") or []:
        if not isinstance(f, dict) or f.get("channel") != channel or not is_num(f.get("onset_s")):
            continue
        comp = f.get("compensated") if isinstance(f.get("compensated"), dict) else {}
        det = comp.get("detected_s")
        delay = comp.get("delay_s")
        iso = comp.get("isolated_sensor")
        out.append({"sensor": f.get("sensor") if is_num(f.get("sensor")) else None,
                    "type": str(f.get("type", "")), "onset_s": float(f["onset_s"]),
                    "end_s": None,
                    "detected_s": float(det) if is_num(det) else None,
                    "delay_s": float(delay) if is_num(delay) else
                               (float(det) - float(f["onset_s"]) if is_num(det) else None),
                    "isolated": int(iso) if is_num(iso) else None})
    imu = summary.get("imu") if isinstance(summary.get("imu"), dict) else {}
    spec = [f for f in imu.get("faults") or []
            if isinstance(f, dict) and f.get("channel") == channel and is_num(f.get("onset_s"))]
    if out:
        # end times only live in imu.faults
        for f in out:
            for g in spec:
                if g.get("sensor") == f["sensor"] and float(g["onset_s"]) == f["onset_s"] \
                        and is_num(g.get("end_s")):
                    f["end_s"] = float(g["end_s"])
    else:
        for g in spec:
            out.append({"sensor": g.get("sensor") if is_num(g.get("sensor")) else None,
                        "type": str(g.get("type", "")), "onset_s": float(g["onset_s"]),
                        "end_s": float(g["end_s"]) if is_num(g.get("end_s")) else None,
                        "detected_s": None, "delay_s": None, "isolated": None})
    if not out:
        for t, ev, detail in events:
            words = detail.split()
            if ev == "fault_start" and words and words[0] == channel:
                out.append({"sensor": int(words[1]) if len(words) > 1 and words[1].isdigit()
                            else None, "type": " ".join(words[2:]), "onset_s": t,
                            "end_s": None, "detected_s": None, "delay_s": None,
                            "isolated": None})
    out.sort(key=lambda f: f["onset_s"])
    return out


def regressor(summary, channel):
    fdi = summary.get("fdi") if isinstance(summary.get("fdi"), dict) else {}
    ch = fdi.get(channel) if isinstance(fdi.get(channel), dict) else {}
    r = ch.get("regressor")
    return r.strip() if isinstance(r, str) and r.strip() else None


def run_names(run_dirs):
    """Distinct display names: the directory name; parent/name where names collide; then
    a [k] suffix for the same directory given twice."""
    paths = [os.path.normpath(os.path.abspath(d)) for d in run_dirs]
    base = [os.path.basename(p) or p for p in paths]
    names = [os.path.join(os.path.basename(os.path.dirname(p)), b) if base.count(b) > 1 else b
             for p, b in zip(paths, base)]
    out, seen = [], {}
    for n in names:
        seen[n] = seen.get(n, 0) + 1
        out.append(n if names.count(n) == 1 else "%s [%d]" % (n, seen[n]))
    return out


# --------------------------------------------------------------------------------------
# Drawing
# --------------------------------------------------------------------------------------

def plot_series(ax, t, v, np, color, label, linewidth=1.0, zorder=2, alpha=0.9, ls="-"):
    """Short records: the samples. Dense ones: faint min/max envelope + bucket median.
    Returns the median window [s] or None."""
    if t.size <= 2 * DRAW_BUCKETS:
        ax.plot(t, v, color=color, linewidth=linewidth, zorder=zorder, label=label, alpha=alpha,
                linestyle=ls)
        return None
    ax.plot(*envelope(t, v, np), color=color, linewidth=0.5, alpha=0.3 * alpha, zorder=zorder)
    tm, vm, k = bucket_median(t, v, np)
    ax.plot(tm, vm, color=color, linewidth=linewidth + 0.5, zorder=zorder + 0.5, label=label,
            alpha=alpha, linestyle=ls)
    return k * (t[-1] - t[0]) / max(t.size - 1, 1)


def value_at(t, v, t0, np):
    """v at the last sample with t <= t0 (the detection sample)."""
    i = int(np.searchsorted(t, t0 + 1e-9, side="right")) - 1
    return float(v[i]) if 0 <= i < v.size else math.nan


def set_log_limits(ax, arrays, np):
    pos = np.concatenate([a[np.isfinite(a) & (a > 0)] for a in arrays]) if arrays else np.array([])
    ax.set_yscale("log")
    if pos.size < 2:
        return pos.size > 0
    lo = 10.0 ** np.floor(np.log10(np.percentile(pos, 0.5)))
    hi = float(pos.max())
    if lo < hi:
        ax.set_ylim(bottom=lo, top=10.0 ** (np.log10(hi) + 0.1 * np.log10(hi / lo)))
    return True


def peak_after(t, fd_star, f, next_onset, np):
    t1 = f["end_s"] if f["end_s"] is not None else math.inf
    if next_onset is not None:
        t1 = min(t1, next_onset)
    sel = (t >= f["onset_s"] - 1e-9) & (t <= t1) & np.isfinite(fd_star)
    return float(np.max(fd_star[sel])) if np.any(sel) else None


def plot_channel(channel, runs, out_dir, show_raw, tmin, tmax, np, plt):
    """runs: list of dicts label, color, fdi, faults. Returns the PNG path."""
    from matplotlib.lines import Line2D
    fig, ax = plt.subplots(figsize=FIGSIZE)
    scen = sorted({r["scenario"] for r in runs if r["scenario"]})
    fig.suptitle("Compensated detection function FD*, %s%s"
                 % (CHANNEL_TITLE[channel], (": " + ", ".join(scen)) if scen else ""))
    window = None
    arrays = []

    def view(fdi):
        """The record cut to [tmin, tmax] (one sample beyond each end), so that a zoom
        draws the samples themselves rather than the envelope of the whole record."""
        t = fdi["t_s"]
        sel = np.ones(t.size, dtype=bool)
        if tmin is not None:
            sel &= np.concatenate((t[1:] >= tmin, [True]))
        if tmax is not None:
            sel &= np.concatenate(([True], t[:-1] <= tmax))
        return {k: v[sel] for k, v in fdi.items()}

    def in_view(t, v):
        sel = np.ones(t.size, dtype=bool)
        if tmin is not None:
            sel &= t >= tmin
        if tmax is not None:
            sel &= t <= tmax
        return v[sel]

    runs = [dict(r, fdi=view(r["fdi"])) for r in runs]
    runs = [r for r in runs if r["fdi"]["t_s"].size > 0] or runs

    handles = []
    if show_raw and "fd" in runs[0]["fdi"]:
        r = runs[0]
        v = positive(r["fdi"]["fd"], np)
        window = plot_series(ax, r["fdi"]["t_s"], v, np, "0.6",
                             "FD (uncompensated), %s" % r["label"], linewidth=0.8, zorder=1,
                             alpha=0.8) or window
        arrays.append(in_view(r["fdi"]["t_s"], v))
    for r in runs:
        t, v = r["fdi"]["t_s"], positive(r["fdi"]["fd_star"], np)
        dets = [f for f in r["faults"] if f["detected_s"] is not None]
        info = "; ".join("detected %.3f s (delay %.3f s)" % (f["detected_s"], f["delay_s"])
                         for f in dets)
        if r["faults"] and not dets:
            info = "not detected"
        label = "FD* %s%s" % (r["label"], (": " + info) if info else "")
        window = plot_series(ax, t, v, np, r["color"], label, linewidth=1.0, zorder=3,
                             ls=r["style"]) or window
        arrays.append(in_view(t, v))
        for f in dets:
            ax.axvline(f["detected_s"], color=r["color"], linestyle=r["style"], linewidth=1.6,
                       zorder=4, alpha=0.9)
            y = value_at(t, v, f["detected_s"], np)
            if math.isfinite(y):
                ax.plot([f["detected_s"]], [y], marker="D", markersize=6, color=r["color"],
                        markeredgecolor="black", markeredgewidth=0.6, zorder=6)
    if dets_any(runs):
        handles.append(Line2D([], [], color="0.3", linestyle="-", marker="D", markersize=5,
                              markeredgecolor="black",
                              label="detection time (vertical line, run colour and style)"))

    # Threshold: the first run's in black; another run's (dashed, its colour) only where it
    # differs from that (e.g. a different isolation changes the number of trusted sensors).
    thr_runs = [r for r in runs if r["fdi"].get("threshold") is not None
                and np.any(np.isfinite(r["fdi"]["threshold"]))]

    def same(a, b):
        return (a["t_s"].size == b["t_s"].size and np.allclose(a["t_s"], b["t_s"])
                and np.allclose(a["threshold"], b["threshold"], equal_nan=True))

    differ = [r for r in thr_runs[1:] if not same(r["fdi"], thr_runs[0]["fdi"])]
    for r in thr_runs[:1] + differ:
        t, thr = r["fdi"]["t_s"], r["fdi"]["threshold"]
        first = r is thr_runs[0]
        ax.plot(t, thr, color="black" if first else r["color"], linewidth=1.3 if first else 1.0,
                linestyle="-" if first else "--", drawstyle="steps-post", zorder=5,
                label="threshold" + (", %s" % r["label"] if differ else ""))
        arrays.append(in_view(t, thr))

    onsets = {}
    for r in runs:
        for f in r["faults"]:
            onsets.setdefault(round(f["onset_s"], 9), (f, []))[1].append(r["label"])
    for key in sorted(onsets):
        f, labels = onsets[key]
        who = "" if len(labels) == len(runs) else " (%s)" % ", ".join(labels)
        ax.axvline(f["onset_s"], color="tab:red", linestyle="--", linewidth=1.5, zorder=4,
                   label="fault onset %.3f s: %s%s"
                   % (f["onset_s"], fault_label(channel, f), who))

    if not set_log_limits(ax, arrays, np):
        ax.text(0.5, 0.5, "no positive FD* values", transform=ax.transAxes, ha="center",
                va="center", color="0.4")
    ax.set_ylabel("FD* [-] (chi-square, log)")
    ax.set_xlabel("time [s]")
    ax.grid(True, which="major", alpha=0.3)
    ax.grid(True, which="minor", alpha=0.1)
    t_lo = min(float(np.nanmin(r["fdi"]["t_s"])) for r in runs)
    t_hi = max(float(np.nanmax(r["fdi"]["t_s"])) for r in runs)
    lo = tmin if tmin is not None else t_lo
    hi = tmax if tmax is not None else t_hi
    if hi > lo:
        ax.set_xlim(lo, hi)

    h, lab = ax.get_legend_handles_labels()
    h += handles
    lab += [x.get_label() for x in handles]
    ncol = 1 if len(h) <= 4 else 2
    rows = -(-len(h) // ncol)
    fig.legend(h, lab, loc="lower center", ncol=ncol, fontsize=8.5, frameon=False)
    bottom = 0.02 + 0.032 * rows
    if window:
        ax.set_title("dense record: faint = per-bucket min/max of every sample; lines = median "
                     "over %.2g s buckets" % window, loc="right", fontsize=7, color="0.35")
    fig.tight_layout(rect=(0, bottom, 1, 0.96))
    path = os.path.join(out_dir, "compare_%s.png" % channel)
    try:
        fig.savefig(path, dpi=DPI)
    finally:
        plt.close(fig)
    return path


def dets_any(runs):
    return any(f["detected_s"] is not None for r in runs for f in r["faults"])


# --------------------------------------------------------------------------------------
# Table
# --------------------------------------------------------------------------------------

def table_rows(channel, runs, np):
    rows = []
    for r in runs:
        t, fds = r["fdi"]["t_s"], r["fdi"]["fd_star"]
        if not r["faults"]:
            rows.append([r["label"], channel, "-", "-", "-", "-", "-"])
            continue
        for i, f in enumerate(r["faults"]):
            nxt = r["faults"][i + 1]["onset_s"] if i + 1 < len(r["faults"]) else None
            peak = peak_after(t, fds, f, nxt, np)
            rows.append([r["label"], channel, "%.3f" % f["onset_s"],
                         "%.3f" % f["detected_s"] if f["detected_s"] is not None else "-",
                         "%.3f" % f["delay_s"] if f["delay_s"] is not None else "-",
                         "%d" % f["isolated"] if f["isolated"] is not None else "-",
                         "%.4g" % peak if peak is not None else "-"])
    return rows


def print_table(rows):
    header = ["run", "channel", "onset_s", "detected_s", "delay_s", "isolated", "peak_fd_star"]
    widths = [max(len(x[i]) for x in [header] + rows) for i in range(len(header))]
    for row in [header] + rows:
        cells = [row[0].ljust(widths[0]), row[1].ljust(widths[1])]
        cells += [c.rjust(w) for c, w in zip(row[2:], widths[2:])]
        print("  ".join(cells).rstrip())


# --------------------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------------------

def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="compare_runs.py",
        description="Overlay the compensated detection function FD*(t) of several rocketsim "
                    "runs (one figure per FDI channel) and print their detection delays.")
    ap.add_argument("run_dirs", metavar="RUN_DIR", nargs="+",
                    help="run directories (each with summary.json)")
    ap.add_argument("--out", metavar="DIR", default=None,
                    help="output directory (default: FIRST_RUN_DIR/compare)")
    ap.add_argument("--raw", action="store_true",
                    help="also draw the uncompensated FD(t) of the first run, in grey")
    ap.add_argument("--tmin", type=float, default=None, help="time axis start [s]")
    ap.add_argument("--tmax", type=float, default=None, help="time axis end [s]")
    args = ap.parse_args(argv)
    if args.tmin is not None and args.tmax is not None and not args.tmax > args.tmin:
        fail("--tmax must be greater than --tmin")

    for d in args.run_dirs:
        if not os.path.isdir(d):
            fail("run directory not found: %s" % d)
        if not os.path.isfile(os.path.join(d, "summary.json")):
            fail("no summary.json in %s (not a rocketsim run directory?)" % d)
    summaries = [read_summary(os.path.join(d, "summary.json"), required=True)
                 for d in args.run_dirs]
    for d, s in zip(args.run_dirs, summaries):
        check_run_ids(d, s)
    present = [c for c in CHANNELS
               if any(os.path.isfile(os.path.join(d, "fdi_%s.csv" % c)) for d in args.run_dirs)]
    if not present:
        fail("no fdi_gyro.csv or fdi_accel.csv in any of the run directories")

    np, plt = import_plotting()
    scen = sorted({s["scenario"] for s in summaries if isinstance(s.get("scenario"), str)})
    if len(scen) > 1:
        warn("the runs are of different scenarios (%s)" % ", ".join(scen))
    for d, s in zip(args.run_dirs, summaries):
        if s.get("status") == "failed":
            warn("%s is a failed run (summary.json status \"failed\"); its record is cut short" % d)

    names = run_names(args.run_dirs)
    out_dir = args.out if args.out is not None else os.path.join(args.run_dirs[0], "compare")
    status = 0
    written = []
    rows = []
    out_made = False
    for channel in present:
        runs = []
        for k, (d, s, name) in enumerate(zip(args.run_dirs, summaries, names)):
            path = os.path.join(d, "fdi_%s.csv" % channel)
            if not os.path.isfile(path):
                warn("%s has no fdi_%s.csv; left out of the %s comparison" % (d, channel, channel))
                continue
            try:
                fdi = read_numeric_csv(path, np)
            except (OSError, RunError) as e:
                warn("cannot read %s: %s; left out" % (path, e))
                status = 1
                continue
            if "t_s" not in fdi or "fd_star" not in fdi or fdi["t_s"].size == 0:
                warn("%s has no t_s / fd_star column or no rows; left out" % path)
                status = 1
                continue
            reg = regressor(s, channel)
            runs.append({"label": "%s (%s)" % (name, reg) if reg and reg != name else name,
                         "color": RUN_COLORS[k % len(RUN_COLORS)],
                         "style": RUN_STYLES[k % len(RUN_STYLES)], "fdi": fdi,
                         "scenario": s.get("scenario") if isinstance(s.get("scenario"), str)
                         else None,
                         "faults": channel_faults(channel, s,
                                                  read_events(os.path.join(d, "events.csv")))})
        if not runs:
            continue
        rows += table_rows(channel, runs, np)
        if not out_made:
            make_out_dir(out_dir)
            out_made = True
        try:
            written.append(plot_channel(channel, runs, out_dir, args.raw, args.tmin, args.tmax,
                                        np, plt))
        except OSError as e:
            warn("cannot write compare_%s.png: %s" % (channel, e))
            status = 1
    print_table(rows)
    print("")
    for p in written:
        print(p)
    return status


if __name__ == "__main__":
    sys.exit(main())

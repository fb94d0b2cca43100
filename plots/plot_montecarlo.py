#!/usr/bin/python3
"""Plot the results of a rocketsim Monte Carlo campaign.

Usage:
    /usr/bin/python3 plots/plot_montecarlo.py DIR [--out OUT] [--bins N]
    /usr/bin/python3 - DIR [--out OUT] < plots/plot_montecarlo.py

Reads DIR/runs.csv (required) and DIR/summary.json (optional: campaign name and the order of
the configurations), as `rocketsim montecarlo` writes them (docs/montecarlo.md), and
writes into OUT (default DIR/plots/):

    mc_detection_vs_size_<channel>_<type>.png
        detection probability against fault size (bins of fault_size), one line per
        configuration, with 95 % Wilson score intervals; one figure per fault channel and
        type present among the faulty runs
    mc_outcomes_vs_size_min_step_<type>.png (both channels' faults) and, when both channels
        are drawn, mc_outcomes_vs_size_min_step_<channel>_<type>.png
        from summary.json's by_fault_size (campaigns with faults): per configuration and
        size bin in min_step units (log axis), P(detect) with the hit/miss POD fit curve and
        its a50, P(correct isolation), and P(mission success) when the campaign has a
        mission outcome, each with its 95 % Wilson interval; one figure per fault type
        (step, ramp) with scored runs
    mc_delay_hist.png
        histogram of the detection delay delay_s of the detected faults, one panel per
        configuration, median and 95th percentile marked
    mc_insertion_scatter.png
        only for a campaign with a mission outcome (runs.csv column mission_success): perigee
        against apogee altitude error (truth - target) of each configuration's flown runs,
        filled for fault-free and open for faulty runs, the tolerance box of summary.json,
        and per configuration the success count with its 95 % Wilson interval
    mc_roc.png
        ROC per configuration from the per-run peaks of the decision statistic / threshold:
        false-alarm rate = fraction of runs with peak_fault_free > k, detection rate =
        fraction of faulty runs with peak_after_fault > k, for a threshold scale k swept
        over a log range (0.1 .. 1000, widened to cover every peak); k = 1 (the configured
        threshold) marked. Right panel: both rates against k.

and prints to stdout the paths of the PNGs written, one a line. (`rocketsim plot DIR`
prints the campaign table before them, the one `rocketsim montecarlo` printed, then a
blank line: docs/montecarlo.md.) Faulty runs are those with fault = 1, except faults on
a sensor that configuration had already excluded at the onset (excluded_at_onset = 1:
nothing left to detect; a file without that column counts every fault).

Rows with status other than ok are ignored (counted in a note on stderr), as are lines with
the wrong field count and an unterminated last line (a campaign still being written). A
campaign without faulty runs gets no detection figure (notes on stderr say which were
skipped); a configuration without faulty runs is left out of the detection figures.
Standard library + numpy + matplotlib (Agg) only.

Exit status: 0 all figures written (some may have been skipped for want of data, with a note);
1 some figure could not be written (reason on stderr); 2 bad arguments, missing DIR or
runs.csv, no usable row in runs.csv, or matplotlib/numpy unavailable (one line on stderr,
nothing written).
"""

import argparse
import csv
import io
import math
import os
import re
import sys

sys.dont_write_bytecode = True   # importing plot_common leaves no __pycache__ beside the scripts
import plot_common  # noqa: E402  (beside this file, or embedded by `rocketsim`)
from plot_common import (CHANNEL_TITLE, fail, import_plotting, logistic_pod,  # noqa: E402
                         make_out_dir, note, rate_point, read_summary, warn)

PROG = "rocketsim plot-montecarlo"
plot_common.PROG = PROG
FIGSIZE = (10, 6.5)
DPI = 120
# Configuration colours (tab10 without red and grey, which mark thresholds and chance).
CONFIG_COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink",
                 "tab:olive", "tab:cyan")
CONFIG_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")
UNIT_LABEL = {"deg_h": "deg/h", "mg": "mg", "deg_h_per_s": "deg/h/s", "mg_per_s": "mg/s"}
Z95 = 1.959963984540054          # standard-normal quantile at 0.975
K_RANGE = (0.1, 1000.0)          # default threshold-scale sweep of the ROC
K_POINTS = 600
MAX_DISCRETE_SIZES = 12          # at most this many distinct fault sizes: one point per size
REQUIRED_COLUMNS = ("run", "config", "fault")


# --------------------------------------------------------------------------------------
# Statistics (pure Python; the same definitions as montecarlo/stats.h)
# --------------------------------------------------------------------------------------

def wilson(k, n, z=Z95):
    """(rate, lo, hi) of k successes in n trials, Wilson score interval; n == 0 -> NaN, 0, 1."""
    if n <= 0:
        return math.nan, 0.0, 1.0
    p = k / n
    den = 1.0 + z * z / n
    centre = (p + z * z / (2.0 * n)) / den
    half = z / den * math.sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n))
    lo = 0.0 if k <= 0 else max(0.0, min(p, centre - half))   # exact ends; no rounding past p
    hi = 1.0 if k >= n else min(1.0, max(p, centre + half))
    return p, lo, hi


def percentile(values, percent):
    """Linear interpolation between order statistics (Hyndman & Fan type 7); [] -> NaN."""
    x = sorted(values)
    if not x:
        return math.nan
    h = (len(x) - 1) * percent / 100.0
    lo = int(math.floor(h))
    hi = min(lo + 1, len(x) - 1)
    return x[lo] + (h - lo) * (x[hi] - x[lo])


# --------------------------------------------------------------------------------------
# Input
# --------------------------------------------------------------------------------------

def num(s):
    """Float of a cell; empty or unparsable -> None (nan stays NaN)."""
    if s is None:
        return None
    s = s.strip()
    if not s:
        return None
    try:
        return float(s)
    except ValueError:
        return None


def flag(s):
    v = num(s)
    return v is not None and v > 0.5


def text(s):
    return s.strip() if s is not None else ""


class Row:
    """One (run, configuration) row of runs.csv, with the cells the figures use."""
    __slots__ = ("run", "config", "fault", "channel", "ftype", "size", "unit", "detected",
                 "delay", "iso_ok", "mission_fa", "peak_ff", "peak_af", "has_fault", "flown",
                 "mission", "inserted", "perigee_err", "apogee_err", "success")

    def __init__(self, d):
        self.run = text(d.get("run"))
        self.config = text(d.get("config"))
        # A fault on a sensor already excluded at its onset cannot be detected: not scored.
        self.fault = flag(d.get("fault")) and not flag(d.get("excluded_at_onset"))
        self.channel = text(d.get("fault_channel")) or "unknown"
        self.ftype = text(d.get("fault_type")) or "unknown"
        self.size = num(d.get("fault_size"))
        self.unit = text(d.get("fault_unit"))
        self.detected = flag(d.get("detected"))
        self.delay = num(d.get("delay_s"))
        self.iso_ok = flag(d.get("isolation_correct"))
        self.mission_fa = flag(d.get("mission_false_alarm"))
        self.peak_ff = num(d.get("peak_fault_free"))
        self.peak_af = num(d.get("peak_after_fault"))
        # Mission outcome (campaigns with `mission`; empty cells on a monitor's row).
        self.has_fault = flag(d.get("fault"))
        self.flown = flag(d.get("flown"))
        self.mission = text(d.get("mission_success")) in ("0", "1")
        self.inserted = flag(d.get("inserted"))
        self.perigee_err = num(d.get("perigee_err_m"))
        self.apogee_err = num(d.get("apogee_err_m"))
        self.success = flag(d.get("mission_success"))


def read_runs(path):
    """(rows with status ok, header, notes). Exits 2 when the file is unusable."""
    try:
        with open(path, newline="") as f:
            content = f.read()
    except (OSError, UnicodeDecodeError) as e:
        fail("cannot read %s: %s" % (path, getattr(e, "strerror", None) or e))
    notes = []
    if content and not content.endswith("\n"):
        # The writer streams complete lines; an unterminated last line is one being written.
        content = content[:content.rfind("\n") + 1]
        notes.append("unterminated last line of runs.csv ignored (campaign still running?)")
    reader = csv.reader(io.StringIO(content, newline=""))
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        fail("%s is empty (no header line)" % path)
    except csv.Error as e:
        fail("cannot parse %s: %s" % (path, e))
    missing = [c for c in REQUIRED_COLUMNS if c not in header]
    if missing:
        fail("%s has no column %s (not a rocketsim montecarlo runs.csv?)"
             % (path, ", ".join(missing)))
    absent = [c for c in ("fault_size", "detected", "delay_s", "isolation_correct",
                          "mission_false_alarm", "peak_fault_free", "peak_after_fault",
                          "status") if c not in header]
    if absent:
        notes.append("runs.csv has no column %s; what needs it is left out" % ", ".join(absent))
    rows, bad_width, not_ok, seen, dup = [], 0, {}, set(), 0
    n_data = 0
    try:
        for r in reader:
            if not r:
                continue
            n_data += 1
            if len(r) != len(header):
                bad_width += 1
                continue
            d = dict(zip(header, r))
            status = text(d.get("status", "ok")) or "?"
            if status != "ok":
                not_ok[status] = not_ok.get(status, 0) + 1
                continue
            row = Row(d)
            key = (row.run, row.config)
            if key in seen:
                dup += 1
                continue
            seen.add(key)
            rows.append(row)
    except csv.Error as e:
        fail("cannot parse %s: %s" % (path, e))
    if bad_width:
        notes.append("%d line(s) of runs.csv with the wrong field count ignored" % bad_width)
    if not_ok:
        notes.append("%d row(s) with status != ok ignored (%s)" % (
            sum(not_ok.values()), ", ".join("%s: %d" % kv for kv in sorted(not_ok.items()))))
    if dup:
        notes.append("%d duplicate (run, config) row(s) ignored (first kept)" % dup)
    if n_data == 0:
        fail("%s has no data rows" % path)
    if not rows:
        fail("%s has no usable rows (%s)" % (path, "; ".join(notes)))
    return rows, header, notes


def summary_config_order(summary):
    """Configuration names in campaign order from summary.json, whatever its shape."""
    cfgs = summary.get("configurations")
    names = []
    if isinstance(cfgs, dict):
        names = [str(k) for k in cfgs]
    elif isinstance(cfgs, list):
        for c in cfgs:
            if isinstance(c, str):
                names.append(c)
            elif isinstance(c, dict):
                for key in ("name", "config", "id"):
                    if isinstance(c.get(key), str):
                        names.append(c[key])
                        break
    return names


def config_order(rows, summary):
    """summary.json's order, then the order of first appearance (rows of one run are written
    together in campaign order)."""
    present = []
    seen = set()
    for r in rows:
        if r.config not in seen:
            seen.add(r.config)
            present.append(r.config)
    order = [c for c in summary_config_order(summary) if c in seen]
    return order + [c for c in present if c not in order]


def run_key(run):
    v = num(run)
    return (0, v, run) if v is not None else (1, 0.0, run)


# --------------------------------------------------------------------------------------
# Table
# --------------------------------------------------------------------------------------

def finite(v):
    return v is not None and math.isfinite(v)


def config_stats(rows):
    faulty = [r for r in rows if r.fault]
    delays = [r.delay for r in faulty if r.detected and finite(r.delay)]
    return {
        "runs": len(rows),
        "faulty": len(faulty),
        "detected": sum(1 for r in faulty if r.detected),
        "iso_ok": sum(1 for r in faulty if r.iso_ok),
        "mission_fa": sum(1 for r in rows if r.mission_fa),
        "delays": delays,
    }


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------

def style(i):
    return CONFIG_COLORS[i % len(CONFIG_COLORS)], CONFIG_MARKERS[i % len(CONFIG_MARKERS)]


def safe_name(s):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", s) or "unknown"


def unit_label(units):
    us = sorted(u for u in units if u)
    return " / ".join(UNIT_LABEL.get(u, u) for u in us) if us else "?"


def title_prefix(summary):
    name = summary.get("campaign") or summary.get("name")
    return ("%s: " % name) if isinstance(name, str) and name else ""


def save(fig, path, plt, written):
    try:
        fig.savefig(path, dpi=DPI)
    finally:
        plt.close(fig)
    written.append(path)


def size_bins(sizes, np, nbins):
    """(bin index of a size as a callable, x positions, x ticks, log x?) for the faulty runs'
    fault sizes. Few distinct sizes, each of at least two runs on average (a campaign with a
    list of levels): one bin per size. Otherwise nbins bins between min and max (log-spaced
    when the sizes span a decade)."""
    distinct = sorted(set(sizes))
    lo, hi = distinct[0], distinct[-1]
    logx = lo > 0 and hi / lo >= 10.0
    if nbins is None and len(distinct) <= MAX_DISCRETE_SIZES and len(sizes) >= 2 * len(distinct):
        index = {v: i for i, v in enumerate(distinct)}
        xs = np.array(distinct, dtype=float)
        return (lambda v: index.get(v)), xs, xs, logx
    if nbins is None:
        nbins = int(min(10, max(4, round(math.sqrt(len(sizes)) / 1.5))))
    if hi == lo:
        edges = np.array([lo - 0.5, hi + 0.5]) if lo == 0 else np.array([lo * 0.9, hi * 1.1])
        logx = False
    elif logx:
        edges = np.logspace(math.log10(lo), math.log10(hi), nbins + 1)
    else:
        edges = np.linspace(lo, hi, nbins + 1)
    edges[0], edges[-1] = lo, hi       # exact ends (logspace rounds)
    nb = len(edges) - 1
    centres = np.sqrt(edges[:-1] * edges[1:]) if logx else 0.5 * (edges[:-1] + edges[1:])

    def which(v):
        if v < edges[0] or v > edges[-1]:
            return None
        return min(int(np.searchsorted(edges, v, side="right")) - 1, nb - 1)

    return which, centres, edges, logx


def plot_detection_vs_size(out_dir, summary, configs, rows, channel, ftype, np, plt, written,
                           nbins):
    """mc_detection_vs_size_<channel>_<type>.png; returns False when there is nothing to plot."""
    faulty = [r for r in rows if r.fault and r.channel == channel and r.ftype == ftype]
    sized = [r for r in faulty if finite(r.size)]
    if not sized:
        note("no fault_size for the %s %s faults; mc_detection_vs_size_%s_%s.png skipped"
             % (channel, ftype, channel, ftype))
        return False
    per_run = {}
    for r in sized:
        per_run.setdefault(r.run, r.size)
    which, xs, ticks, logx = size_bins(list(per_run.values()), np, nbins)
    nb = len(xs)
    units = {r.unit for r in sized}

    fig, ax = plt.subplots(figsize=FIGSIZE)
    plotted = [c for c in configs if any(r.config == c for r in sized)]
    m = len(plotted)
    # Dodge the configurations sideways a little so that their error bars do not overlap.
    if nb > 1:    # mean bin spacing, in decades on a log axis
        step = (np.log10(xs[-1] / xs[0]) if logx else xs[-1] - xs[0]) / (nb - 1)
    else:
        step = 0.2 * abs(xs[0]) if xs[0] != 0 else 1.0
    width = 0.3 * step / m if m > 1 else 0.0
    nmax = np.zeros(nb, dtype=int)
    for i, c in enumerate(configs):
        if c not in plotted:
            continue
        n = np.zeros(nb, dtype=int)
        k = np.zeros(nb, dtype=int)
        for r in sized:
            if r.config != c:
                continue
            b = which(r.size)
            if b is None:
                continue
            n[b] += 1
            k[b] += 1 if r.detected else 0
        nmax = np.maximum(nmax, n)
        sel = n > 0
        if not np.any(sel):
            continue
        stats = [wilson(int(kk), int(nn)) for kk, nn in zip(k[sel], n[sel])]
        p = np.array([s[0] for s in stats])
        lo = np.array([s[1] for s in stats])
        hi = np.array([s[2] for s in stats])
        i_plot = plotted.index(c)
        off = i_plot - (m - 1) / 2.0
        x = xs[sel] * 10.0 ** (off * width) if logx else xs[sel] + off * width
        color, marker = style(i)
        tot_n, tot_k = int(n.sum()), int(k.sum())
        ax.errorbar(x, p, yerr=[np.maximum(p - lo, 0.0), np.maximum(hi - p, 0.0)], color=color, marker=marker, markersize=5,
                    linewidth=1.4, capsize=3, elinewidth=1.0, zorder=3 + i_plot,
                    label="%s (%d/%d detected)" % (c, tot_k, tot_n))
    for x, nn in zip(xs, nmax):
        if nn > 0:
            ax.annotate("n=%d" % nn, (x, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(0, 3), textcoords="offset points", ha="center", va="bottom",
                        fontsize=7, color="0.35")
    if logx:
        ax.set_xscale("log")
    # Ticks at the sizes (one point per size) or at the bin edges.
    ax.set_xticks(ticks)
    ax.set_xticklabels(["%.3g" % t for t in ticks], fontsize=8)
    ax.minorticks_off()
    ax.set_ylim(-0.03, 1.03)
    ax.set_xlabel("fault size [%s]" % unit_label(units))
    ax.set_ylabel("detection probability")
    ax.grid(True, which="major", alpha=0.3)
    ax.set_title("%sdetection probability vs fault size: %s %s faults (%d runs)"
                 % (title_prefix(summary), CHANNEL_TITLE.get(channel, channel), ftype,
                    len(per_run)), pad=16)
    ax.legend(loc="lower right", fontsize=9)
    fig.text(0.995, 0.005, "error bars: 95 %% Wilson score intervals; n = faulty runs per %s"
             % ("size" if ticks is xs else "size bin (ticks at the bin edges)"),
             ha="right", va="bottom", fontsize=7, color="0.35")
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    save(fig, os.path.join(out_dir, "mc_detection_vs_size_%s_%s.png"
                           % (safe_name(channel), safe_name(ftype))), plt, written)
    return True


def size_figures(summary):
    """{figure key: [(configuration, its by_fault_size entry)]} of summary.json: the key is
    the fault type for both channels' faults ("step"), <channel>_<type> for one channel's
    ("gyro_step")."""
    out = {}
    for c in summary.get("configurations") or []:
        if not isinstance(c, dict):
            continue
        for f in c.get("by_fault_size") or []:
            if isinstance(f, dict) and f.get("fault_type"):
                channel = f.get("channel") or "all"
                key = f["fault_type"] if channel == "all" else "%s_%s" % (channel, f["fault_type"])
                out.setdefault(key, []).append((str(c.get("name")), f))
    return out


def plot_outcomes_vs_size(out_dir, summary, ftype, entries, np, plt, written):
    """mc_outcomes_vs_size_min_step_<type>.png; False when no bin has a trial."""
    panels = [("detected", "P(detect)"), ("correct_isolation", "P(correct isolation)")]
    if any(b.get("mission_success") for _, f in entries for b in f.get("bins") or []):
        panels.append(("mission_success", "P(mission success)"))
    if not any(rate_point(b.get(k)) for _, f in entries for b in f.get("bins") or []
               for k, _ in panels):
        note("no scored %s faults with a size in min_step; mc_outcomes_vs_size_min_step_%s.png "
             "skipped" % (ftype, ftype))
        return False
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 5.2), sharey=True,
                             squeeze=False)
    axes = axes[0]
    m = len(entries)
    edges_all = []
    for i, (name, f) in enumerate(entries):
        color, marker = style(i)
        bins = f.get("bins") or []
        lo = np.array([b["size_min_step"][0] for b in bins], dtype=float)
        hi = np.array([b["size_min_step"][1] for b in bins], dtype=float)
        edges_all += list(lo) + list(hi)
        centre = np.sqrt(lo * hi)
        # Dodge the configurations sideways within a bin (a fraction of its log width).
        dodge = (np.log10(hi / lo) * 0.15 * (i - (m - 1) / 2.0) / max(m, 1)) if m > 1 else 0.0
        x_all = centre * 10.0 ** dodge
        pod = f.get("pod") or {}
        for ax, (key, _) in zip(axes, panels):
            pts = [(x, rate_point(b.get(key))) for x, b in zip(x_all, bins)]
            pts = [(x, r) for x, r in pts if r is not None]
            label = name
            if key == "detected" and pod.get("defined"):
                lo_, hi_ = pod["a50_ci95_min_step"]   # null: an end the data do not bound
                label += " (a50 %.3g [%s, %s])" % (pod["a50_min_step"],
                                                   "0" if lo_ is None else "%.3g" % lo_,
                                                   "inf" if hi_ is None else "%.3g" % hi_)
            if pts:
                x = np.array([p[0] for p in pts])
                r = np.array([p[1][:3] for p in pts])
                ax.errorbar(x, r[:, 0], yerr=[np.maximum(r[:, 0] - r[:, 1], 0),
                                              np.maximum(r[:, 2] - r[:, 0], 0)],
                            color=color, marker=marker, linestyle="none", markersize=6,
                            capsize=3, elinewidth=1.0, label=label, zorder=3)
            if key == "detected" and pod.get("defined") and len(lo):
                xs = np.logspace(np.log10(lo.min()), np.log10(hi.max()), 200)
                ax.plot(xs, logistic_pod(pod["b0"], pod["b1"], xs, np), color=color,
                        linewidth=1.2, alpha=0.8, zorder=2)
    edges = sorted(set(edges_all))
    for ax, (key, title) in zip(axes, panels):
        ax.set_xscale("log")
        ax.set_xticks(edges)
        ax.set_xticklabels(["%g" % e for e in edges], fontsize=8)
        ax.minorticks_off()
        ax.set_ylim(-0.03, 1.03)
        ax.set_xlabel("fault size [min_step]")
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    axes[0].set_ylabel("probability (95 % Wilson interval)")
    fig.suptitle("%s%s faults by size in min_step (lines: hit/miss POD fit)"
                 % (title_prefix(summary), ftype.replace("_", " ")))
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "mc_outcomes_vs_size_min_step_%s.png" % safe_name(ftype)),
         plt, written)
    return True


def plot_delay_hist(out_dir, summary, configs, stats, np, plt, written):
    """mc_delay_hist.png, one panel per configuration; False when nothing was detected."""
    alld = [d for c in configs for d in stats[c]["delays"]]
    if not alld:
        note("no detected fault with a delay_s in any configuration; mc_delay_hist.png skipped")
        return False
    lo, hi = min(alld), max(alld)
    logx = lo > 0 and hi / lo > 100.0
    if logx:
        edges = np.logspace(math.log10(lo), math.log10(hi), 41)
    elif hi > lo:
        edges = np.linspace(lo, hi, int(min(50, max(10, math.ceil(2 * math.sqrt(len(alld)))))) + 1)
    else:
        edges = np.array([lo - 0.5, lo + 0.5]) if lo == 0 else np.array([0.9 * lo, 1.1 * lo])
    n = len(configs)
    fig, axs = plt.subplots(n, 1, figsize=(10, min(2.0 + 2.1 * n, 16)), sharex=True,
                            squeeze=False)
    axs = axs[:, 0]
    for i, (c, ax) in enumerate(zip(configs, axs)):
        color, _ = style(i)
        d = stats[c]["delays"]
        if not d:
            ax.text(0.5, 0.5, "%s: no detected faults (%d faulty runs)" % (c, stats[c]["faulty"]),
                    transform=ax.transAxes, ha="center", va="center", color="0.35")
            ax.set_yticks([])
            continue
        ax.hist(d, bins=edges, histtype="stepfilled", color=color, alpha=0.3)
        ax.hist(d, bins=edges, histtype="step", color=color, linewidth=1.3)
        med, p95 = percentile(d, 50.0), percentile(d, 95.0)
        ax.axvline(med, color="black", linestyle="-", linewidth=1.4,
                   label="median %.3g s" % med)
        ax.axvline(p95, color="black", linestyle="--", linewidth=1.4,
                   label="95th percentile %.3g s" % p95)
        ax.set_ylabel("runs")
        ax.legend(loc="best", fontsize=8, framealpha=0.9, title="%s: %d of %d faulty runs detected"
                  % (c, len(d), stats[c]["faulty"]), title_fontsize=8)
        ax.grid(True, alpha=0.3)
    if logx:
        axs[-1].set_xscale("log")
    axs[-1].set_xlabel("detection delay (detected_s - onset_s) [s]")
    fig.suptitle("%sdetection delay of the detected faults" % title_prefix(summary))
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "mc_delay_hist.png"), plt, written)
    return True


def exceed_rate(sorted_vals, ks, np):
    """Fraction of values strictly greater than each k (NaN for an empty sample)."""
    if sorted_vals.size == 0:
        return np.full(ks.shape, np.nan)
    return (sorted_vals.size - np.searchsorted(sorted_vals, ks, side="right")) / sorted_vals.size


def plot_roc(out_dir, summary, configs, rows_by_config, np, plt, written):
    """mc_roc.png; False when no configuration has faulty runs with peak_after_fault."""
    data = {}
    for c in configs:
        rs = rows_by_config[c]
        ff = np.sort(np.array([r.peak_ff for r in rs if r.peak_ff is not None
                               and not math.isnan(r.peak_ff)], dtype=float))
        af = np.sort(np.array([r.peak_af for r in rs if r.fault and r.peak_af is not None
                               and not math.isnan(r.peak_af)], dtype=float))
        data[c] = (ff, af)
    if not any(af.size for _, af in data.values()):
        note("no faulty run with a peak_after_fault; mc_roc.png skipped")
        return False
    allp = np.concatenate([np.concatenate(v) for v in data.values()])
    pos = allp[np.isfinite(allp) & (allp > 0)]
    klo, khi = K_RANGE
    if pos.size:
        klo, khi = min(klo, pos.min() / 2.0), max(khi, pos.max() * 2.0)
    ks = np.logspace(math.log10(klo), math.log10(khi), K_POINTS)
    one = np.array([1.0])

    fig, (ax, axk) = plt.subplots(1, 2, figsize=(14, 6.5))
    ax.plot([0, 1], [0, 1], color="0.6", linestyle=":", linewidth=1.0, label="chance")
    for i, c in enumerate(configs):
        color, marker = style(i)
        ff, af = data[c]
        fa, pd = exceed_rate(ff, ks, np), exceed_rate(af, ks, np)
        fa1, pd1 = exceed_rate(ff, one, np)[0], exceed_rate(af, one, np)[0]
        if ff.size:
            axk.plot(ks, fa, color=color, linestyle="--", linewidth=1.3)
        if af.size:
            axk.plot(ks, pd, color=color, linestyle="-", linewidth=1.6,
                     label="%s" % c)
        elif ff.size:
            axk.plot([], [], color=color, linestyle="--", label="%s (no faulty runs)" % c)
        if not (ff.size and af.size):
            continue
        # Close the curve at (0, 0) and (1, 1) (k beyond every peak / below every peak).
        x = np.concatenate(([1.0], fa, [0.0]))
        y = np.concatenate(([1.0], pd, [0.0]))
        ax.plot(x, y, color=color, linewidth=1.6, drawstyle="default",
                label="%s (k = 1: FA %.3f, Pd %.3f)" % (c, fa1, pd1))
        ax.plot([fa1], [pd1], marker=marker, markersize=9, color=color,
                markeredgecolor="black", zorder=5)
        axk.plot([1.0], [pd1], marker=marker, markersize=7, color=color,
                 markeredgecolor="black", zorder=5)
    ax.plot([], [], linestyle="none", marker="o", markersize=9, color="white",
            markeredgecolor="black", label="k = 1 (configured threshold)")
    ax.set_xlim(-0.02, 1.02)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("false-alarm rate (runs with peak_fault_free > k)")
    ax.set_ylabel("detection rate (faulty runs with peak_after_fault > k)")
    ax.set_title("ROC over the threshold scale k")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)

    axk.axvline(1.0, color="tab:red", linestyle="-.", linewidth=1.2,
                label="k = 1 (configured threshold)")
    axk.plot([], [], color="0.3", linestyle="-", label="detection rate")
    axk.plot([], [], color="0.3", linestyle="--", label="false-alarm rate")
    axk.set_xscale("log")
    axk.set_xlim(ks[0], ks[-1])
    axk.set_ylim(-0.02, 1.02)
    axk.set_xlabel("threshold scale k (alarm when statistic / threshold > k)")
    axk.set_ylabel("rate")
    axk.set_title("rates against the threshold scale")
    axk.grid(True, which="major", alpha=0.3)
    axk.legend(loc="upper right", fontsize=8)
    n_runs = len({r.run for c in configs for r in rows_by_config[c]})
    fig.suptitle("%sROC from per-run peaks of the decision statistic (%d runs)"
                 % (title_prefix(summary), n_runs))
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "mc_roc.png"), plt, written)
    return True


# --------------------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------------------

def plot_insertion_scatter(out_dir, summary, configs, rows_by_config, np, plt, written):
    """mc_insertion_scatter.png: perigee against apogee altitude error of each configuration's
    flown runs, on symmetric-log axes (linear within the tolerance); False without mission
    columns."""
    scored = {c: [r for r in rows_by_config[c] if r.mission] for c in configs}
    plotted = [c for c in configs if scored[c]]
    if not plotted:
        return False
    tol = summary.get("mission_tolerances") if isinstance(summary.get("mission_tolerances"), dict) else {}
    tp, ta = tol.get("perigee_alt_m"), tol.get("apogee_alt_m")
    fig, ax = plt.subplots(figsize=FIGSIZE)
    lin = min(v for v in (tp, ta, 1000.0) if isinstance(v, (int, float)) and v > 0) / 1e3
    for i, c in enumerate(configs):
        if c not in plotted:
            continue
        color, marker = style(i)
        rs = scored[c]
        ins = [r for r in rs if r.inserted and finite(r.perigee_err) and finite(r.apogee_err)]
        k = sum(1 for r in rs if r.success)
        _, lo, hi = wilson(k, len(rs))
        label = "%s: success %d/%d (%.3f, 95 %% [%.3f, %.3f]); %d not inserted" % (
            c, k, len(rs), k / len(rs), lo, hi, sum(1 for r in rs if not r.inserted))
        for faulty, fill in ((False, color), (True, "none")):
            pts = [r for r in ins if r.has_fault == faulty]
            if not pts:
                continue
            ax.scatter([r.perigee_err / 1e3 for r in pts], [r.apogee_err / 1e3 for r in pts], s=22,
                       marker=marker, facecolors=fill, edgecolors=color, linewidths=1.0, label=label)
            label = None  # one legend entry per configuration
        if label is not None:  # nothing inserted: the entry alone
            ax.scatter([], [], marker=marker, edgecolors=color, facecolors="none", label=label)
    if isinstance(tp, (int, float)) and isinstance(ta, (int, float)):
        ax.plot([-tp / 1e3, tp / 1e3, tp / 1e3, -tp / 1e3, -tp / 1e3],
                [-ta / 1e3, -ta / 1e3, ta / 1e3, ta / 1e3, -ta / 1e3], color="red", linewidth=1.2,
                label="tolerance (perigee +-%g km, apogee +-%g km)" % (tp / 1e3, ta / 1e3))
    ax.set_xscale("symlog", linthresh=lin)
    ax.set_yscale("symlog", linthresh=lin)
    ax.axhline(0.0, color="0.6", linewidth=0.6)
    ax.axvline(0.0, color="0.6", linewidth=0.6)
    ax.set_xlabel("perigee altitude error, truth - target [km] (symmetric log, linear within +-%g km)" % lin)
    ax.set_ylabel("apogee altitude error [km]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8, framealpha=0.9,
              title="filled: fault-free runs, open: faulty runs", title_fontsize=8)
    fig.suptitle("%sinsertion errors per configuration" % title_prefix(summary))
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "mc_insertion_scatter.png"), plt, written)
    return True


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="plot_montecarlo.py",
        description="Plot a rocketsim Monte Carlo campaign (detection probability vs fault "
                    "size, detection-delay histograms, ROC, insertion errors).")
    ap.add_argument("dir", metavar="DIR", help="campaign output directory (with runs.csv)")
    ap.add_argument("--out", metavar="OUT", default=None,
                    help="output directory (default DIR/plots)")
    ap.add_argument("--bins", metavar="N", type=int, default=None,
                    help="fault-size bins (default: one per distinct size when there are at "
                         "most %d with two runs each on average, else 4..10)"
                         % MAX_DISCRETE_SIZES)
    args = ap.parse_args(argv)
    if args.bins is not None and args.bins < 1:
        fail("--bins must be at least 1")

    if not os.path.isdir(args.dir):
        fail("campaign directory not found: %s" % args.dir)
    runs_path = os.path.join(args.dir, "runs.csv")
    if not os.path.isfile(runs_path):
        fail("no runs.csv in %s (not a rocketsim montecarlo output directory?)" % args.dir)
    rows, _, notes = read_runs(runs_path)
    summary = read_summary(os.path.join(args.dir, "summary.json"))

    np, plt = import_plotting()

    rows.sort(key=lambda r: run_key(r.run))
    configs = config_order(rows, summary)
    rows_by_config = {c: [r for r in rows if r.config == c] for c in configs}
    stats = {c: config_stats(rows_by_config[c]) for c in configs}
    for msg in notes:
        note(msg)

    out_dir = args.out if args.out is not None else os.path.join(args.dir, "plots")
    make_out_dir(out_dir)

    written = []
    status = 0

    def attempt(name, fn, *a):
        nonlocal status
        try:
            fn(*a)
        except (OSError, ValueError, RuntimeError) as e:
            warn("cannot write %s: %s" % (name, e))
            status = 1
        plt.close("all")

    faulty = [r for r in rows if r.fault]
    if not faulty:
        note("no faulty runs in runs.csv (fault-free campaign): detection-vs-size, delay and "
             "ROC figures skipped")
    else:
        no_faulty = [c for c in configs if stats[c]["faulty"] == 0]
        if no_faulty:
            note("configuration(s) without faulty runs, left out of the detection figures: %s"
                 % ", ".join(no_faulty))
        kinds = []
        for r in faulty:
            if (r.channel, r.ftype) not in kinds:
                kinds.append((r.channel, r.ftype))
        rank = {"gyro": 0, "accel": 1}
        kinds.sort(key=lambda k: (rank.get(k[0], 2), k[0], k[1]))
        for channel, ftype in kinds:
            attempt("mc_detection_vs_size_%s_%s.png" % (channel, ftype), plot_detection_vs_size,
                    out_dir, summary, configs, rows, channel, ftype, np, plt, written, args.bins)
        for ftype, entries in size_figures(summary).items():
            attempt("mc_outcomes_vs_size_min_step_%s.png" % ftype, plot_outcomes_vs_size,
                    out_dir, summary, ftype, entries, np, plt, written)
        attempt("mc_delay_hist.png", plot_delay_hist, out_dir, summary, configs, stats, np, plt,
                written)
        attempt("mc_roc.png", plot_roc, out_dir, summary, configs, rows_by_config, np, plt,
                written)

    attempt("mc_insertion_scatter.png", plot_insertion_scatter, out_dir, summary, configs,
            rows_by_config, np, plt, written)

    for p in written:
        print(p)
    return status


if __name__ == "__main__":
    sys.exit(main())

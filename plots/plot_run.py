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
The figures are drawn by the modules beside this file: plot_run_trajectory.py,
plot_run_fdi.py and plot_run_zoom.py, with plot_run_helpers.py and plot_common.py.

Exit status: 0 all figures written; 1 some optional figure could not be made (reason on
stderr, e.g. a fault whose onset lies outside the FDI record); 2 bad arguments, unusable
run directory or matplotlib/numpy unavailable.
"""

import argparse
import os
import sys

sys.dont_write_bytecode = True   # importing the helpers leaves no __pycache__ beside the scripts
# The helper modules: beside this file, or embedded by `rocketsim` (apps/python_scripts.cpp).
import plot_common  # noqa: E402
from plot_common import (CHANNELS, RunError, check_run_ids, fail,  # noqa: E402
                         import_plotting, make_out_dir, read_events, read_numeric_csv,
                         read_summary, warn)

PROG = "rocketsim plot"
plot_common.PROG = PROG

from plot_run_fdi import (FigureSkipped, decision_statistic, plot_detection,  # noqa: E402
                          plot_isolation, plot_parity)
from plot_run_helpers import channel_faults  # noqa: E402
from plot_run_trajectory import plot_trajectory  # noqa: E402
from plot_run_zoom import plot_fault_zoom  # noqa: E402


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
    make_out_dir(out_dir)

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

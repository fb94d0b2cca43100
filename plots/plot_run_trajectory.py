"""plot_run.py's trajectory.png: the flight overview with staging and fault events."""

import os

from plot_run_helpers import G0, RAD_TO_DEG, break_wraps, col, finish, mark_events, run_title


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

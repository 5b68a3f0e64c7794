#!/usr/bin/env python3
"""A synchronizer shift over time (thesis Fig. 5.17): sleeve position (and its reference),
speeds, synchronizer status, seat acceleration.

  plot_trace.py TRACE.csv --out trace.png

TRACE.csv is docs/TRACE_FORMAT.md, as `amtcal-sil --signals all --out TRACE.csv` writes it.
Required: time_s, gear_position_mm, sync_speed_difference_rad_s, seat_accel_m_s2; drawn when
present: gear_position_ref_mm, engine_speed_rpm, input_shaft_speed_rpm, output_shaft_speed_rpm,
sync_stage, trajectory_phase, sync_request.
"""

from amtcal_csv import amtcal_cli, agg_matplotlib, column, read_commented_csv


def main(argv):
    ap = amtcal_cli.ArgumentParser(prog="plot_trace.py", description=__doc__)
    ap.add_argument("trace", type=amtcal_cli.input_file)
    ap.add_argument("--out", required=True, type=amtcal_cli.output_file)
    ap.add_argument("--title", default=None)
    a = ap.parse_args(argv)
    plt = agg_matplotlib()
    _, header, rows = read_commented_csv(a.trace)
    t_ms = [1000.0 * v for v in column(rows, "time_s", a.trace)]

    def has(name):
        return name in header

    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    ax = axes[0]
    ax.plot(t_ms, column(rows, "gear_position_mm", a.trace), label="sleeve position")
    if has("gear_position_ref_mm"):
        ax.plot(t_ms, column(rows, "gear_position_ref_mm", a.trace), "--", label="reference (t1, t2, t3)")
    ax.set_ylabel("position [mm]")
    ax.legend(fontsize=8)
    ax = axes[1]
    for name, label in (("engine_speed_rpm", "engine n_e"), ("input_shaft_speed_rpm", "input shaft n1"),
                        ("output_shaft_speed_rpm", "output shaft n2")):
        if has(name):
            ax.plot(t_ms, column(rows, name, a.trace), label=label)
    ax2 = ax.twinx()
    ax2.plot(t_ms, column(rows, "sync_speed_difference_rad_s", a.trace), color="tab:gray", alpha=0.6, label="Δω")
    ax2.set_ylabel("Δω [rad/s]")
    ax.set_ylabel("speed [1/min]")
    ax.legend(fontsize=8, loc="upper left")
    ax2.legend(fontsize=8, loc="upper right")
    ax = axes[2]
    for name, label in (("sync_stage", "synchronizer stage (0 free … 5 engaged)"),
                        ("trajectory_phase", "trajectory phase (1 t1, 2 t2, 3 t3, 4 done)"),
                        ("sync_request", "sync request")):
        if has(name):
            ax.step(t_ms, column(rows, name, a.trace), where="post", label=label)
    ax.set_ylabel("status")
    ax.legend(fontsize=8)
    ax = axes[3]
    ax.plot(t_ms, column(rows, "seat_accel_m_s2", a.trace), color="tab:purple")
    ax.set_ylabel("seat accel. [m/s²]")
    ax.set_xlabel("time [ms]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.suptitle(a.title or f"synchronizer shift: {a.trace}", fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"plot_trace: wrote {a.out}")
    return 0


if __name__ == "__main__":
    amtcal_cli.run(main, "plot_trace.py")

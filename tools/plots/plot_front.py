#!/usr/bin/env python3
"""Pareto front of one operating point with its comfort / middle / sport picks (thesis Fig. 5.16).

  plot_front.py FRONT.csv [FRONT2.csv ...] --out front.png

FRONT.csv is a campaign's fronts/<point>.csv (docs/CALIBRATION.md): columns t1_ms, t2_ms,
t3_ms, D_m_s3, tsyn_ms, pick. Several files are drawn in one axes (one colour each).
"""

from amtcal_csv import amtcal_cli, agg_matplotlib, column, read_commented_csv

PICK_STYLE = {"comfort": ("o", "tab:green"), "middle": ("s", "tab:orange"), "sport": ("^", "tab:red")}


def main(argv):
    ap = amtcal_cli.ArgumentParser(prog="plot_front.py", description=__doc__)
    ap.add_argument("fronts", nargs="+", type=amtcal_cli.input_file)
    ap.add_argument("--out", required=True, type=amtcal_cli.output_file)
    a = ap.parse_args(argv)
    plt = agg_matplotlib()
    fig, ax = plt.subplots(figsize=(7, 5))
    labelled = set()
    for path in a.fronts:
        meta, _, rows = read_commented_csv(path)
        tsyn = column(rows, "tsyn_ms", path)
        d = column(rows, "D_m_s3", path)
        order = sorted(range(len(rows)), key=lambda i: tsyn[i])
        ax.plot([tsyn[i] for i in order], [d[i] for i in order], ".-", alpha=0.7,
                label=f"front {meta.get('point', path)} ({len(rows)} points)")
        for i, r in enumerate(rows):
            for mode in filter(None, r.get("pick", "").split("+")):
                marker, colour = PICK_STYLE[mode]
                ax.plot(tsyn[i], d[i], marker, color=colour, markersize=11, markerfacecolor="none", markeredgewidth=2,
                        label=None if mode in labelled else mode)
                labelled.add(mode)
                ax.annotate(f"{mode}\n({r['t1_ms']}, {r['t2_ms']}, {r['t3_ms']}) ms", (tsyn[i], d[i]),
                            textcoords="offset points", xytext=(8, 6), fontsize=7)
    ax.set_xlabel("synchronization time tsyn [ms]")
    ax.set_ylabel("discomfort D [m/s³]")
    ax.set_title("Pareto front of the shift problem with the driving-mode picks (cf. Fig. 5.16)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"plot_front: wrote {a.out}")
    return 0


if __name__ == "__main__":
    amtcal_cli.run(main, "plot_front.py")

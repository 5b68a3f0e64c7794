#!/usr/bin/env python3
"""A trajectory map (docs/MAP_FORMAT.md) as heat maps: one panel per duration (t1, t2, t3 and
their sum), driving mode against shift speed (or, for a map with a torque axis, one row of
panels per mode with torque against shift speed), every cell annotated with its value in ms.

  plot_map.py MAP.csv --out map.png
"""

from amtcal_csv import amtcal_cli, agg_matplotlib, read_commented_csv
import amtcal_mapgen  # noqa: E402  (cmake/generators, on the path through amtcal_csv)

MODES = ["comfort", "middle", "sport"]


def main(argv):
    ap = amtcal_cli.ArgumentParser(prog="plot_map.py", description=__doc__)
    ap.add_argument("map", type=amtcal_cli.input_file)
    ap.add_argument("--out", required=True, type=amtcal_cli.output_file)
    a = ap.parse_args(argv)
    amtcal_mapgen.read_map(a.map)  # the TCU build's validation: what follows reads a valid map
    plt = agg_matplotlib()
    meta, header, rows = read_commented_csv(a.map)
    xs = [float(v) for v in meta["x_breakpoints"].split()]
    has_y = "input_torque_Nm" in header
    ys = [float(v) for v in meta["y_breakpoints"].split()] if has_y else [0.0]
    cells = {}
    for r in rows:
        y = float(r["input_torque_Nm"]) if has_y else 0.0
        t = [float(r[k]) for k in ("t1_ms", "t2_ms", "t3_ms")]
        cells[(r["mode"], y, float(r["shift_speed_rpm"]))] = t + [sum(t)]
    names = ["t1 [ms]", "t2 [ms]", "t3 [ms]", "t1+t2+t3 [ms]"]
    panel_rows = MODES if has_y else [None]
    fig, axes = plt.subplots(len(panel_rows), 4, figsize=(13, 2.6 * len(panel_rows) + 0.8), squeeze=False)
    for pr, mode in enumerate(panel_rows):
        for k, name in enumerate(names):
            ax = axes[pr][k]
            if has_y:
                grid = [[cells[(mode, y, x)][k] for x in xs] for y in ys]
                ylabels = [f"{y:g}" for y in ys]
                ax.set_ylabel(f"{mode}: torque [N·m]")
            else:
                grid = [[cells[(m, 0.0, x)][k] for x in xs] for m in MODES]
                ylabels = MODES
            im = ax.imshow(grid, aspect="auto", cmap="viridis", origin="lower")
            ax.set_xticks(range(len(xs)))
            ax.set_xticklabels([f"{x:g}" for x in xs], fontsize=8)
            ax.set_yticks(range(len(ylabels)))
            ax.set_yticklabels(ylabels, fontsize=8)
            ax.set_xlabel("shift speed n1 [1/min]", fontsize=8)
            ax.set_title(name, fontsize=9)
            for iy, row in enumerate(grid):
                for ix, v in enumerate(row):
                    ax.text(ix, iy, f"{v:g}", ha="center", va="center", color="white", fontsize=8)
            fig.colorbar(im, ax=ax, fraction=0.046)
    fig.suptitle(f"{meta.get('name', a.map)}: {meta.get('source', '')}", fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"plot_map: wrote {a.out}")
    return 0


if __name__ == "__main__":
    amtcal_cli.run(main, "plot_map.py")

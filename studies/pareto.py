#!/usr/bin/env python3
"""Speed against cohesion: the Pareto chart of docs/cohesive.md, from the sweeps
scenarios/sweeps/pareto_paper.yaml, pareto_1000.yaml and pareto_blocked.yaml.

    python3 studies/pareto.py SWEEP_DIR [SWEEP_DIR ...] [--out FILE.png]

One panel per sweep: each strategy's completion / lower bound (x) against its largest_network_share
(y), the sweep's means with their 95% intervals (table.csv, t quantile, as gather computes them) as
bars; gebea once per router consult (the sweep's gebea.consult axis), cohesive once per
cohesive.robots_per_row where the sweep has that axis, the other strategies once (they read neither
axis: the first point's row is theirs). Down-left is fast, up is one network. Also
prints the points as a Markdown table.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def points(sweep):
    with open(f"{sweep}/table.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    seen, out = set(), []
    for r in rows:
        label = r["strategy"]
        if label == "gebea":
            label += f", consult {r['gebea.consult']}"
        elif label == "cohesive" and r.get("cohesive.robots_per_row", "0") != "0":
            label += f", {r['cohesive.robots_per_row']} robots a row"
        if label in seen:
            continue
        seen.add(label)
        out.append({
            "label": label,
            "runs": int(r["runs"]),
            "x": float(r["completion_over_lower_bound_mean"]),
            "dx": float(r["completion_over_lower_bound_ci95"]),
            "y": float(r["largest_network_share_mean"]),
            "dy": float(r["largest_network_share_ci95"]),
            "connected": float(r["connected_fraction_mean"]),
        })
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweeps", nargs="+")
    parser.add_argument("--out", default="pareto.png")
    args = parser.parse_args()
    fig, axes = plt.subplots(1, len(args.sweeps), figsize=(6.4 * len(args.sweeps), 4.8), squeeze=False)
    colours = {}  # one colour per strategy and setting across the panels
    for ax, sweep in zip(axes[0], args.sweeps):
        name = sweep.rstrip("/").split("/")[-1]
        print(f"\n{name}\n\n| strategy | runs | completion / lower bound | largest_network_share | connected_fraction |")
        print("|---|---|---|---|---|")
        for p in points(sweep):
            colour = colours.setdefault(p["label"], f"C{len(colours)}")
            ax.errorbar(p["x"], p["y"], xerr=p["dx"], yerr=p["dy"], fmt="o", capsize=3, color=colour,
                        label=p["label"])
            print(f"| {p['label']} | {p['runs']} | {p['x']:.3f} ± {p['dx']:.3f} | {p['y']:.3f} ± {p['dy']:.3f} | "
                  f"{p['connected']:.3f} |")
        ax.set_title(name)
        ax.set_xlabel("completion / lower bound (lower is faster)")
        ax.set_ylabel("largest_network_share (1: one network)")
        ax.set_ylim(0, 1.05)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()

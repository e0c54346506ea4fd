"""A comparison from Python: gebea against parallel alignment on the paper's scenario, 10 paired
seeds, the per-seed results as a pandas DataFrame, and the mean coverage curves drawn with matplotlib.

    PYTHONPATH=build/python python3 examples/python/compare_chart.py [OUT.png]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt

import hexswarm

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/compare_chart.png")
scenario = hexswarm.load(root / "scenarios" / "paper_fig4.yaml")
result = hexswarm.compare(scenario, strategies=["gebea", "parallel_alignment"], runs=10)

per_seed = result.per_seed
print(per_seed.groupby("strategy")[["completion_time", "connected_fraction", "overlap_cells"]].mean())
ratio = result.json["ratios"]["gebea/parallel_alignment"]
print(f"gebea / parallel_alignment: {ratio['mean']:.3f} +- {ratio['ci95']:.3f} (95% CI, paired)")

fig, ax = plt.subplots(figsize=(8, 4.5))
for name in ("gebea", "parallel_alignment"):
    ax.plot(result.coverage["time"], result.coverage[f"{name}_mean"], label=name)
    ax.fill_between(result.coverage["time"], result.coverage[f"{name}_min"], result.coverage[f"{name}_max"], alpha=0.2)
ax.set_xlabel("time (grid steps)")
ax.set_ylabel("explored fraction")
ax.set_title(f"{scenario.name}: mean coverage over 10 paired runs (bands: fastest to slowest)")
ax.legend()
out.parent.mkdir(parents=True, exist_ok=True)
fig.savefig(out, dpi=100)
print(f"wrote {out}")

#!/usr/bin/env python3
"""Figures of a results report: success rate and mean total reward against planning time per
step (log axis), one panel per world, one line per planner (and heuristic) with its interval
bars (Wilson 95 % for success, ±1.96 standard errors for reward); and, given the results files,
the belief entropy against step of one episode (the lowest-numbered; the same episode seed for
every planner of a suite), one panel per world. PNG and SVG.

Called by `ropras3 report FILES --plot DIR` with the report's CSV (DIR/report.csv) and FILES;
runnable by hand:  python3 tools/plot/report_plots.py DIR/report.csv DIR [RESULTS.jsonl ...]

matplotlib (Debian's python3-matplotlib) rather than gnuplot: error bars, shared-axis panel
grids, log axes and SVG+PNG from one figure are each one call, and the script reads the CSV
with the standard library, so the figure code stays short enough to review.
"""
import csv
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt  # noqa: E402



def panel_grid(n):
    """One panel per world, three to a row; the unused panels of the last row hidden."""
    cols = min(3, n)
    nrows = math.ceil(n / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.4 * nrows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, axes

def budget_of(text):
    """'0.1 s' -> ('s', 0.1); '20 sims' -> ('sims', 20.0)."""
    value, unit = text.split()
    return unit, float(value)


def main(csv_path, out_dir):
    rows = list(csv.DictReader(open(csv_path, newline="")))
    if not rows:
        sys.exit(f"report_plots.py: {csv_path} has no rows")
    # world -> unit -> line label -> [(x, row)]
    panels = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
    for r in rows:
        unit, x = budget_of(r["budget"])
        label = r["planner"] if r["heuristic"] in ("default", "-") else f'{r["planner"]} ({r["heuristic"]})'
        panels[r["world"]][unit][label].append((x, r))
    worlds = sorted(panels)
    # One colour per line label in every panel, and a small sideways offset per line (a factor,
    # on the log axis) so bars at the same budget do not hide each other.
    labels = sorted({label for w in panels.values() for u in w.values() for label in u})
    colour = {label: f"C{i % 10}" for i, label in enumerate(labels)}
    dodge = {label: 1.04 ** (i - (len(labels) - 1) / 2) for i, label in enumerate(labels)}
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    # A panel plots time budgets when it has any (the paper's axis), else simulation budgets.
    for metric in ("success", "reward"):
        fig, axes = panel_grid(len(worlds))
        for ax, world in zip(axes.flat, worlds):
            unit = "s" if "s" in panels[world] else "sims"
            for label, points in sorted(panels[world][unit].items()):
                points.sort(key=lambda p: p[0])
                xs = [p[0] * dodge[label] for p in points]
                if metric == "success":
                    ys = [float(p[1]["success_pct"]) for p in points]
                    lo = [y - float(p[1]["success_lo_pct"]) for y, p in zip(ys, points)]
                    hi = [float(p[1]["success_hi_pct"]) - y for y, p in zip(ys, points)]
                else:
                    ys = [float(p[1]["mean_reward"]) for p in points]
                    lo = hi = [1.96 * float(p[1]["reward_stderr"]) for p in points]
                ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=3, label=label,
                            color=colour[label])
            ax.set_xscale("log")
            # At least a decade shown, so one budget (the dodged points around it) gets a
            # readable axis rather than a zoom into a few per cent of it.
            budgets = [p[0] for pts in panels[world][unit].values() for p in pts]
            lo_x, hi_x = min(budgets), max(budgets)
            if hi_x / lo_x < 10:
                centre = math.sqrt(lo_x * hi_x)
                ax.set_xlim(centre / 4, centre * 4)
            ax.set_title(world)
            ax.set_xlabel("planning time per step (CPU s)" if unit == "s" else "simulations per plan")
            ax.set_ylabel("success % (Wilson 95 % CI)" if metric == "success" else "mean total reward (±1.96 s.e.)")
            if metric == "success":
                ax.set_ylim(-3, 103)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize="small")
        fig.tight_layout()
        for ext in ("png", "svg"):
            path = out / f"{metric}.{ext}"
            fig.savefig(path, dpi=120)
            print(f"report_plots.py: wrote {path}")
        plt.close(fig)


def entropy_plot(results_files, out_dir):
    """Belief entropy per step of each run's lowest-numbered episode, one panel per world."""
    import os

    # world -> line label -> (episode, [entropy per step])
    panels = defaultdict(dict)
    for path in results_files:
        best = None
        with open(path) as f:
            for line in f:
                if not line.strip():
                    continue
                r = json.loads(line)
                if best is None or r["episode"] < best["episode"]:
                    best = r
        if best is None or not best.get("trajectory"):
            continue
        world = os.path.splitext(os.path.basename(best.get("world", "?")))[0]
        h = best.get("heuristic", "default")
        b = best.get("budget", {})
        budget = f'{b["sims"]} sims' if "sims" in b else f'{b.get("seconds", 0):g} s'
        label = best.get("planner", "?") + ("" if h == "default" else f" ({h})") + f", {budget}"
        ys = [step["belief"]["entropy"] for step in best["trajectory"] if "belief" in step]
        panels[world][label] = (best["episode"], ys)
    if not panels:
        return
    worlds = sorted(panels)
    fig, axes = panel_grid(len(worlds))
    for ax, world in zip(axes.flat, worlds):
        episodes = sorted({e for e, _ in panels[world].values()})
        for label, (_, ys) in sorted(panels[world].items()):
            ax.plot(range(len(ys)), ys, label=label)
        ax.set_title(f"{world}, episode {', '.join(map(str, episodes))}")
        ax.set_xlabel("step")
        ax.set_ylabel("belief entropy (normalised, 0-1)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="x-small")
    fig.tight_layout()
    for ext in ("png", "svg"):
        path = Path(out_dir) / f"entropy.{ext}"
        fig.savefig(path, dpi=120)
        print(f"report_plots.py: wrote {path}")
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: report_plots.py REPORT.csv OUT_DIR [RESULTS.jsonl ...]")
    main(sys.argv[1], sys.argv[2])
    entropy_plot(sys.argv[3:], sys.argv[2])

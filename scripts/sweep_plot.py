"""Draws ./scripts/sweep's heat maps in a process of its own. sweep.py starts it before dask
loads, so that matplotlib loads on the other core at the same time (two imports in one process
would take turns with Python's lock); it then waits, idle, while the designs run, and draws once
it reads the figure's data: one JSON document on standard input (nothing, if the sweep failed).
The figure is drawn by matplotlib's Figure and Agg canvas alone: pyplot's machinery for windows
would only add to the import."""

import json
import sys

import numpy as np
from matplotlib.figure import Figure

PANELS = [
    ("comfort.weightedRms", "ISO 2631 weighted RMS (m/s2)"),
    ("stats.suspensionDeflection.rms", "suspension deflection RMS (m)"),
    ("stats.tireDynamicLoad.rms", "tire dynamic load RMS (N)"),
]

# The paper's design (ks, c), marked on each panel.
PAPER_DESIGN = (17155.7, 2165.5)


def draw(data):
    """Writes data["path"]: a panel per output over the (ks, c) grid, the Pareto set starred."""
    ks_values, c_values = np.array(data["ks"]), np.array(data["c"])
    fig = Figure(figsize=(15, 4.5))
    axes = fig.subplots(1, 3)
    for ax, (name, title) in zip(axes, PANELS):
        grid = np.array(data["grids"][name]).reshape(len(c_values), len(ks_values))
        image = ax.pcolormesh(ks_values, c_values, grid, shading="nearest")
        fig.colorbar(image, ax=ax)
        ax.plot(data["front_ks"], data["front_c"], "w*", ms=9, label="Pareto set")
        ax.plot([PAPER_DESIGN[0]], [PAPER_DESIGN[1]], "rx", ms=9, label="paper's design")
        ax.set_xlabel("ks (N/m)")
        ax.set_ylabel("c (N.s/m)")
        ax.set_title(title)
    axes[0].legend(fontsize=8, loc="upper right")
    fig.suptitle(data["title"])
    # Margins fixed for this layout (tight_layout would draw the figure once more to find them).
    fig.subplots_adjust(left=0.05, right=0.985, bottom=0.11, top=0.87, wspace=0.22)
    fig.savefig(data["path"], dpi=110)


def main():
    text = sys.stdin.read()
    if text:
        draw(json.loads(text))


if __name__ == "__main__":
    main()

"""The paper's baseline run through fmpy: class B road at 20 m/s for 5 s with the pulse,
sampled every 0.005 s (the paper's sample time).

Prints the statistics the paper reports (mean, standard deviation and maximum of the absolute
values of body acceleration, suspension deflection and tire dynamic load; paper section 3.1.1,
Tables 3, 5 and 9) and writes under the output folder:
  baseline.csv          time series of every output
  road_profile.png      the road under the wheel (the paper's Figure 3)
  outputs.png           the three outputs against time
"""

import argparse
import csv
import pathlib

import fmpy
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

OUTPUTS = [
    "bodyAcceleration",
    "suspensionDeflection",
    "tireDynamicLoad",
    "roadDisplacement",
    "roadPosition",
    "z1",
    "z2",
    "v1",
    "v2",
]

SIGNALS = [
    ("Table 3", "vehicle vertical acceleration", "bodyAcceleration", "m/s2", 1.0, "{:.3f}"),
    ("Table 5", "suspension dynamic deflection", "suspensionDeflection", "mm", 1e3, "{:.3f}"),
    ("Table 9", "tire dynamic load", "tireDynamicLoad", "N", 1.0, "{:.1f}"),
]


def paper_statistics(values):
    """Mean, standard deviation (n - 1, as MATLAB's std) and maximum of |values|."""
    magnitude = np.abs(values)
    return magnitude.mean(), magnitude.std(ddof=1), magnitude.max()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", default="target/fmu/QuarterCar.fmu")
    parser.add_argument("--out", default="out")
    parser.add_argument("--seed", type=int, default=1, help="road.seed (default 1)")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    result = fmpy.simulate_fmu(
        args.fmu,
        start_time=0.0,
        stop_time=5.0,
        step_size=0.005,
        output_interval=0.005,
        start_values={"road.seed": args.seed},
        output=OUTPUTS,
    )
    time = result["time"]
    column = "17155.7 N/m"
    print("QuarterCar.fmu baseline: class B road, 20 m/s, 5 s, pulse 0.01 m (our assumption) from 20 to 30 m,")
    print(f"seed {args.seed}, {len(time)} samples every 0.005 s from t = 0 (statistics of absolute values; std with n - 1)")
    for table, title, name, unit, scale, fmt in SIGNALS:
        mean, std, peak = paper_statistics(result[name] * scale)
        print()
        print(f"{table}-style: {title} ({unit})")
        print(f"  {'Stiffness':<10}{column:>14}")
        for label, value in (("Average", mean), ("std", std), ("max", peak)):
            print(f"  {label:<10}{fmt.format(value):>14}")

    with open(out / "baseline.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["time"] + OUTPUTS)
        for row in result:
            writer.writerow([repr(float(v)) for v in row])

    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(time, result["roadDisplacement"] * 1e3, lw=0.8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("road displacement zg (mm)")
    ax.set_title("Class B road at 20 m/s with the pulse (cf. the paper's Figure 3)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "road_profile.png", dpi=120)
    plt.close(fig)

    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, (_, title, name, unit, scale, _) in zip(axes, SIGNALS):
        ax.plot(time, result[name] * scale, lw=0.8)
        ax.set_ylabel(f"{name}\n({unit})")
        ax.grid(alpha=0.3)
    axes[0].set_title("Quarter-car response, paper defaults")
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out / "outputs.png", dpi=120)
    plt.close(fig)
    print()
    print(f"wrote {out / 'baseline.csv'}, {out / 'road_profile.png'}, {out / 'outputs.png'}")


if __name__ == "__main__":
    main()

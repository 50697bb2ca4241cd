"""A whole vehicle from four QuarterCar instances, described once as an SSP system structure
(scripts/systems/vehicle/SystemStructure.ssd), run by libcosim and by Ecos. Writes a CSV per
engine and a PNG of the four corners, and checks that the rear wheels see the front wheels'
road one wheelbase later."""

import argparse
import csv
import pathlib
import shutil
import subprocess
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
SYSTEM = ROOT / "scripts" / "systems" / "vehicle" / "SystemStructure.ssd"
CORNERS = ["frontLeft", "frontRight", "rearLeft", "rearRight"]
SIGNALS = ["roadDisplacement", "bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "roadPosition"]
WHEELBASE = 2.25
SPEED = 20.0


def system_folder(fmu):
    """The SSD beside a copy of the FMU it names as its source."""
    folder = pathlib.Path(tempfile.mkdtemp(prefix="vehicle-"))
    shutil.copy(SYSTEM, folder / "SystemStructure.ssd")
    shutil.copy(fmu, folder / "QuarterCar.fmu")
    return folder


def run_libcosim(fmu, step, steps):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    from quartercar import value_references

    refs = value_references(fmu)
    execution = CosimExecution.from_ssp_file(ssp_path=str(system_folder(fmu)), step_size=int(round(step * 1e9)))
    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    rows = []
    for k in range(steps):
        execution.step()
        row = [(k + 1) * step]
        for corner in CORNERS:
            row += observer.last_real_values(slave_index=index[corner], variable_references=[refs[s] for s in SIGNALS])
        rows.append(row)
    return np.array(rows)


def run_ecos(fmu, step, steps):
    from ecospy import EcosSimulation

    simulation = EcosSimulation(ssp_path=str(system_folder(fmu)), step_size=step)
    # Ecos applies a system structure's parameter values as a named set.
    simulation.init(parameter_set="initialValues")
    rows = []
    for k in range(steps):
        simulation.step()
        row = [(k + 1) * step]
        for corner in CORNERS:
            row += [simulation.get_real(f"{corner}::{s}") for s in SIGNALS]
        rows.append(row)
    simulation.terminate()
    return np.array(rows)


def column(rows, corner, signal):
    return rows[:, 1 + CORNERS.index(corner) * len(SIGNALS) + SIGNALS.index(signal)]


def rear_sees_front(rows, step):
    """Largest difference between a rear wheel's road and its front wheel's road a wheelbase
    earlier, over both tracks."""
    delay = int(round(WHEELBASE / SPEED / step))
    worst = 0.0
    for front, rear in (("frontLeft", "rearLeft"), ("frontRight", "rearRight")):
        worst = max(worst, np.max(np.abs(column(rows, rear, "roadDisplacement")[delay:] - column(rows, front, "roadDisplacement")[:-delay])))
    return worst


def write(rows, path):
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["time"] + [f"{c}.{s}" for c in CORNERS for s in SIGNALS])
        for row in rows:
            writer.writerow([repr(float(v)) for v in row])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "QuarterCar.fmu"))
    parser.add_argument("--out", default="out/vehicle")
    parser.add_argument("--stop", type=float, default=5.0)
    parser.add_argument("--step", type=float, default=0.0025)
    parser.add_argument("--engines", nargs="+", default=["libcosim", "ecos"])
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    steps = int(round(args.stop / args.step))
    results = {}
    for engine in args.engines:
        rows = (run_libcosim if engine == "libcosim" else run_ecos)(args.fmu, args.step, steps)
        results[engine] = rows
        write(rows, out / f"vehicle_{engine}.csv")
        print(f"{engine}: {len(CORNERS)} corners, {steps} steps; rear road minus front road a wheelbase earlier: {rear_sees_front(rows, args.step):.2e} m")
    if len(results) == 2:
        a, b = results.values()
        print(f"libcosim and Ecos differ by at most {np.max(np.abs(a[:, 1:] - b[:, 1:])):.2e} (any signal)")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = next(iter(results.values()))
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for corner in CORNERS:
        for ax, signal, scale, unit in zip(axes, ["roadDisplacement", "bodyAcceleration", "tireDynamicLoad"], [1e3, 1, 1], ["mm", "m/s2", "N"]):
            ax.plot(rows[:, 0], column(rows, corner, signal) * scale, lw=0.8, label=corner)
            ax.set_ylabel(f"{signal} ({unit})")
            ax.grid(alpha=0.3)
    axes[0].legend(ncol=4, fontsize=8)
    axes[0].set_title(f"Four corners at {SPEED:g} m/s (rear wheels {WHEELBASE} m behind, in the front tracks)")
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out / "vehicle.png", dpi=110)
    plt.close(fig)
    print(f"wrote {out}/vehicle_*.csv and {out / 'vehicle.png'}")
    return results


if __name__ == "__main__":
    main(sys.argv[1:])

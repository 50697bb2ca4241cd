"""Two vehicles, each run by libcosim, Ecos and OpenModelica's OMSimulator, with a CSV per
engine and a PNG in out/vehicle/:

- four independent QuarterCar corners (scripts/systems/vehicle/SystemStructure.ssd), checking
  that the rear wheels see the front wheels' road one wheelbase later;
- the seven-degree-of-freedom vehicle (scripts/systems/full-vehicle/): VehicleBody on four
  QuarterCar corners with body.source = 2, joined through their strut ports. libcosim reads its
  OspSystemStructure.xml (the ports' VariableGroupConnections), Ecos and OMSimulator its SSP
  SystemStructure.ssd (the same connections, one by one; OMSimulator as the .ssp package). Plotted: heave, pitch, roll, the
  seat's comfort, and the front left body acceleration of the coupled vehicle against the lone
  quarter car.

With --road FILE.crg the seven-degree-of-freedom vehicle drives a measured road (an ASAM OpenCRG
file; roadSource = 4): the file packed in the QuarterCar.fmu of the system as resources/road.crg,
where road.file's start value finds it (OMSimulator's SSP import sets no String parameter),
each wheel on its own track (v = +-track/2, the left wheels at positive v), the rear wheels a
wheelbase behind the front ones, the road repeated beyond its rows (road.border = 3) unless
--road-border says otherwise."""

import argparse
import csv
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
SYSTEM = ROOT / "scripts" / "systems" / "vehicle" / "SystemStructure.ssd"
FULL_VEHICLE = ROOT / "scripts" / "systems" / "full-vehicle"
BODY_SIGNALS = [
    "heave", "pitch", "roll", "heaveAcceleration", "pitchAcceleration", "rollAcceleration",
    "seat.acceleration", "comfort.weightedAcceleration", "comfort.weightedRms", "comfort.vdv",
    "frontLeft.displacement", "frontLeft.velocity", "frontRight.velocity", "rearLeft.velocity", "rearRight.velocity",
]
CORNER_SIGNALS = ["strut.force", "strut.topDisplacement", "suspensionDeflection", "tireDynamicLoad", "roadDisplacement"]
# The front left top mount, from the centre of gravity (VehicleBody's defaults).
FRONT_LEFT = (0.9, 0.66)
# The corners' dampers (scripts/systems/full-vehicle), N.s/m.
DAMPING = {"frontLeft": 2165.5, "frontRight": 2165.5, "rearLeft": 1458.0, "rearRight": 1458.0}
CORNERS = ["frontLeft", "frontRight", "rearLeft", "rearRight"]
SIGNALS = ["roadDisplacement", "bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "roadPosition"]
WHEELBASE = 2.25
SPEED = 20.0
# The communication step, s: the wheelbase, 0.1125 s at 20 m/s, is a whole number of steps. The
# system structures' OMSimulator annotations (scripts/systems/*) carry the same step.
STEP = 0.00125


def system_folder(fmu):
    """The SSD with a copy of the FMU it names as its source under resources/, as in the
    .ssp that ./scripts/build-fmu writes (target/ssp/vehicle.ssp)."""
    folder = pathlib.Path(tempfile.mkdtemp(prefix="vehicle-"))
    shutil.copy(SYSTEM, folder / "SystemStructure.ssd")
    (folder / "resources").mkdir()
    shutil.copy(fmu, folder / "resources" / "QuarterCar.fmu")
    return folder


def libcosim_rows(execution, step, steps, recorded):
    """Runs a libcosim execution for `steps` steps, a row per step: the time, then for each
    (instance, value references) of `recorded` their values after the step (a time-series
    observer, read once at the end)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimObserver import CosimObserver

    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    observer = CosimObserver.create_time_series(buffer_size=steps + 10)
    execution.add_observer(observer=observer)
    for instance, references in recorded:
        for reference in references:
            observer.start_time_series(slave_index=index[instance], value_reference=reference,
                                       variable_type=CosimVariableType.REAL)
    execution.simulate_until(target_time=int(round(steps * step * 1e9)))
    columns = [(np.arange(steps) + 1) * step]
    for instance, references in recorded:
        for reference in references:
            _, _, values = observer.time_series_real_samples(slave_index=index[instance], value_reference=reference,
                                                             from_step=1, sample_count=steps)
            columns.append(np.array(values))
    return np.column_stack(columns)


def ecos_rows(ssp_folder, step, steps, recorded):
    """Runs a system structure in Ecos, a row per step: the time, then for each (instance,
    variable names) of `recorded` their values."""
    from ecospy import EcosSimulation

    simulation = EcosSimulation(ssp_path=str(ssp_folder), step_size=step)
    # Ecos applies a system structure's parameter values as a named set.
    simulation.init(parameter_set="initialValues")
    rows = []
    for k in range(steps):
        simulation.step()
        row = [(k + 1) * step]
        for instance, names in recorded:
            row += [simulation.get_real(f"{instance}::{name}") for name in names]
        rows.append(row)
    simulation.terminate()
    return np.array(rows)


def omsimulator_rows(folder, step, steps, recorded):
    """Runs a system structure folder in OMSimulator, packed as an .ssp, at `step` (written
    into the SSD's OMSimulator annotation, from which alone it takes the step), a row per step
    as ecos_rows gives them. Its signals are named <model>.<system>.<component>.<variable>."""
    import omsimulator

    text = (folder / "SystemStructure.ssd").read_text()
    system = re.search(r'<ssd:System name="([^"]+)"', text).group(1)
    ssp = omsimulator.pack(re.sub(r'stepSize="[^"]*"', f'stepSize="{step!r}"', text),
                           sorted((folder / "resources").iterdir()), folder / f"{system}.ssp")
    result = omsimulator.run(ssp, folder / "omsimulator", f"--stopTime={steps * step!r}", "--resultFile=result.mat")
    if result.returncode != 0 or omsimulator.problems(result):
        raise RuntimeError(f"OMSimulator failed on {ssp}: {result.stdout[-2000:]}{result.stderr[-2000:]}")
    values = omsimulator.read_mat(folder / "omsimulator" / "result.mat")
    columns = [values["time"][1:steps + 1]]
    for instance, names in recorded:
        columns += [values[f"{system}.{system}.{instance}.{name}"][1:steps + 1] for name in names]
    return np.column_stack(columns)


def quiet_libcosim():
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)


def run_libcosim(fmu, step, steps):
    from libcosimpy.CosimExecution import CosimExecution
    from quartercar import value_references

    quiet_libcosim()
    refs = value_references(fmu)
    execution = CosimExecution.from_ssp_file(ssp_path=str(system_folder(fmu)), step_size=int(round(step * 1e9)))
    return libcosim_rows(execution, step, steps, [(corner, [refs[s] for s in SIGNALS]) for corner in CORNERS])


def run_ecos(fmu, step, steps):
    return ecos_rows(system_folder(fmu), step, steps, [(corner, SIGNALS) for corner in CORNERS])


def run_omsimulator(fmu, step, steps):
    return omsimulator_rows(system_folder(fmu), step, steps, [(corner, SIGNALS) for corner in CORNERS])


ENGINES = {"libcosim": run_libcosim, "ecos": run_ecos, "omsimulator": run_omsimulator}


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


def full_vehicle_folder(fmu_dir, road=None):
    """The full vehicle's system files with copies of both FMUs and their OSP descriptions
    under resources/, as in target/ssp/full-vehicle.ssp (with OspSystemStructure.xml too); on
    the measured road `road` (a MeasuredRoad) if one is given."""
    folder = pathlib.Path(tempfile.mkdtemp(prefix="full-vehicle-"))
    for name in ("SystemStructure.ssd", "OspSystemStructure.xml"):
        shutil.copy(FULL_VEHICLE / name, folder / name)
    (folder / "resources").mkdir()
    for model in ("QuarterCar", "VehicleBody"):
        for name in (f"{model}.fmu", f"{model}_OspModelDescription.xml"):
            shutil.copy(fmu_dir / name, folder / "resources" / name)
    if road is not None:
        road.apply(folder)
    return folder


class MeasuredRoad:
    """The full vehicle on an OpenCRG file: what changes in its system files."""

    # Where each corner's wheel is on the road: its lateral position (VehicleBody's y of its
    # top mount; OpenCRG's v is positive to the left too) and how far behind the front axle.
    PLACES = {"frontLeft": (FRONT_LEFT[1], 0.0), "frontRight": (-FRONT_LEFT[1], 0.0),
              "rearLeft": (FRONT_LEFT[1], WHEELBASE), "rearRight": (-FRONT_LEFT[1], WHEELBASE)}

    def __init__(self, path, speed, start_u=0.0, border=3):
        self.path = pathlib.Path(path).resolve()
        self.speed, self.start_u, self.border = speed, start_u, border

    def values(self, corner):
        """The corner's parameters on this road (road.file keeps its start value, road.crg: the
        road packed in the FMU)."""
        v, behind = self.PLACES[corner]
        return [("roadSource", "Integer", 4), ("road.v", "Real", v), ("road.border", "Integer", self.border),
                ("road.offset", "Real", self.start_u - behind), ("speed", "Real", self.speed)]

    def apply(self, folder):
        """Packs the file into the system's QuarterCar.fmu and sets every corner on it in both
        system structures (the road seed and offset, and the speed, replaced)."""
        import zipfile

        with zipfile.ZipFile(folder / "resources" / "QuarterCar.fmu", "a") as fmu:
            fmu.write(self.path, "resources/road.crg")
        replaced = ("road.offset", "road.seed", "road.v", "speed")
        for name, block, line in (
            ("OspSystemStructure.xml", r'(<Simulator name="{}".*?</Simulator>)',
             '        <InitialValue variable="{0}"><{1} value="{2}"/></InitialValue>'),
            ("SystemStructure.ssd", r'(<ssd:Component name="{}".*?</ssd:Component>)',
             '                  <ssv:Parameter name="{0}"><ssv:{1} value="{2}"/></ssv:Parameter>'),
        ):
            text = (folder / name).read_text()
            for corner in CORNERS:
                def rewrite(match, corner=corner, line=line):
                    lines = [ln for ln in match.group(1).split("\n")
                             if not any(f'"{variable}"' in ln for variable in replaced)]
                    close = next(i for i, ln in enumerate(lines) if "</InitialValues>" in ln or "</ssv:Parameters>" in ln)
                    added = [line.format(variable, kind, repr(value) if kind == "Real" else value)
                             for variable, kind, value in self.values(corner)]
                    return "\n".join(lines[:close] + added + lines[close:])

                text, count = re.subn(block.format(corner), rewrite, text, count=1, flags=re.DOTALL)
                assert count == 1, (name, corner)
            (folder / name).write_text(text)


def full_vehicle_libcosim(fmu_dir, step, steps, road=None):
    from libcosimpy.CosimExecution import CosimExecution
    from quartercar import value_references

    quiet_libcosim()
    body_refs = value_references(fmu_dir / "VehicleBody.fmu")
    corner_refs = value_references(fmu_dir / "QuarterCar.fmu")
    folder = full_vehicle_folder(fmu_dir, road)
    text = (folder / "OspSystemStructure.xml").read_text()
    (folder / "OspSystemStructure.xml").write_text(text.replace("<BaseStepSize>0.001</BaseStepSize>", f"<BaseStepSize>{step!r}</BaseStepSize>"))
    execution = CosimExecution.from_osp_config_file(osp_path=str(folder))
    recorded = [("body", [body_refs[s] for s in BODY_SIGNALS])] + [(corner, [corner_refs[s] for s in CORNER_SIGNALS]) for corner in CORNERS]
    return libcosim_rows(execution, step, steps, recorded)


def full_vehicle_ecos(fmu_dir, step, steps, road=None):
    recorded = [("body", BODY_SIGNALS)] + [(corner, CORNER_SIGNALS) for corner in CORNERS]
    return ecos_rows(full_vehicle_folder(fmu_dir, road), step, steps, recorded)


def full_vehicle_omsimulator(fmu_dir, step, steps, road=None):
    recorded = [("body", BODY_SIGNALS)] + [(corner, CORNER_SIGNALS) for corner in CORNERS]
    return omsimulator_rows(full_vehicle_folder(fmu_dir, road), step, steps, recorded)


FULL_VEHICLE_ENGINES = {"libcosim": full_vehicle_libcosim, "ecos": full_vehicle_ecos,
                        "omsimulator": full_vehicle_omsimulator}


def full_column(rows, name, corner=None):
    """A column of the full vehicle's rows: a body signal, or a corner's."""
    if corner is None:
        return rows[:, 1 + BODY_SIGNALS.index(name)]
    return rows[:, 1 + len(BODY_SIGNALS) + CORNERS.index(corner) * len(CORNER_SIGNALS) + CORNER_SIGNALS.index(name)]


def front_left_acceleration(rows):
    """The body's vertical acceleration at the front left top mount."""
    x, y = FRONT_LEFT
    return full_column(rows, "heaveAcceleration") + x * full_column(rows, "pitchAcceleration") + y * full_column(rows, "rollAcceleration")


def full_header():
    return ["time"] + [f"body.{s}" for s in BODY_SIGNALS] + [f"{c}.{s}" for c in CORNERS for s in CORNER_SIGNALS]


def write(rows, path, header=None):
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header or ["time"] + [f"{c}.{s}" for c in CORNERS for s in SIGNALS])
        for row in rows:
            writer.writerow([repr(float(v)) for v in row])


def plot_corners(rows, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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


def plot_full_vehicle(rows, lone, out, others=None, title=None):
    """Heave, pitch and roll (and, dashed, those of the other engines' runs in `others`, a dict
    engine -> rows); the seat's comfort; the front left body acceleration of the coupled
    vehicle against the lone quarter car's (where `lone` has one)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = rows[:, 0]
    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    axes[0].plot(t, full_column(rows, "heave") * 1e3, lw=0.8, label="heave (mm)")
    axes[0].plot(t, full_column(rows, "pitch") * 1e3, lw=0.8, label="pitch (mrad)")
    axes[0].plot(t, full_column(rows, "roll") * 1e3, lw=0.8, label="roll (mrad)")
    for engine, other in (others or {}).items():
        for name in ("heave", "pitch", "roll"):
            axes[0].plot(other[:, 0], full_column(other, name) * 1e3, lw=0.6, ls="--", color="k", alpha=0.6,
                         label=f"{engine}" if name == "heave" else None)
    axes[0].set_ylabel("body motion")
    axes[1].plot(t, full_column(rows, "comfort.weightedAcceleration"), lw=0.6, label="seat aw(t), Wk weighted")
    axes[1].plot(t, full_column(rows, "comfort.weightedRms"), lw=1.5, label="comfort.weightedRms")
    axes[1].set_ylabel("seat (m/s2)")
    axes[2].plot(t, front_left_acceleration(rows), lw=0.8, label="7-DOF vehicle, body at the front left strut")
    if lone is not None:
        axes[2].plot(lone[:, 0], column(lone, "frontLeft", "bodyAcceleration"), lw=0.8, alpha=0.8, label="lone quarter car (front left)")
    axes[2].set_ylabel("front left body\nacceleration (m/s2)")
    axes[3].plot(t, full_column(rows, "roadDisplacement", "frontLeft") * 1e3, lw=0.8, label="road under the front left wheel (mm)")
    axes[3].plot(t, full_column(rows, "suspensionDeflection", "frontLeft") * 1e3, lw=0.8, label="front left suspension deflection (mm)")
    axes[3].set_ylabel("front left corner")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axes[0].set_title(title or f"The seven-degree-of-freedom vehicle at {SPEED:g} m/s: VehicleBody on four QuarterCar corners")
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out / "full_vehicle.png", dpi=110)
    plt.close(fig)


def run_full_vehicle(fmu_dir, step, steps, engines, out, road=None):
    """The 7-DOF vehicle in each engine (on a measured road if `road` is one): CSVs, and the
    figures printed."""
    results = {}
    for engine in engines:
        rows = FULL_VEHICLE_ENGINES[engine](fmu_dir, step, steps, road)
        results[engine] = rows
        write(rows, out / f"full_vehicle_{engine}.csv", full_header())
        print(
            f"{engine}: 7-DOF vehicle, {steps} steps of {step} s: RMS heave {np.sqrt(np.mean(full_column(rows, 'heave') ** 2)) * 1e3:.3f} mm, "
            f"pitch {np.sqrt(np.mean(full_column(rows, 'pitch') ** 2)) * 1e3:.3f} mrad, roll {np.sqrt(np.mean(full_column(rows, 'roll') ** 2)) * 1e3:.3f} mrad; "
            f"seat comfort.weightedRms {full_column(rows, 'comfort.weightedRms')[-1]:.4f} m/s2"
        )
    return results


def compare_engines(a, b):
    """The largest difference between libcosim's (`a`) and Ecos's (`b`) runs of the 7-DOF
    vehicle over each signal's scale. The engines read the outputs that feed through an input
    at different moments: libcosim before the step's values are passed on, Ecos after. So the
    body's accelerations (through the forces) are compared one exchange apart (Ecos's row k is
    libcosim's row k + 1), and each strut.force (through its top velocity, by -c) with the top
    velocity each engine had passed: Ecos's the body's velocity now, libcosim's a step ago."""
    accelerations = [1 + BODY_SIGNALS.index(s) for s in ("heaveAcceleration", "pitchAcceleration", "rollAcceleration", "seat.acceleration")]
    forces = [1 + len(BODY_SIGNALS) + i * len(CORNER_SIGNALS) + CORNER_SIGNALS.index("strut.force") for i in range(len(CORNERS))]
    others = [i for i in range(1, a.shape[1]) if i not in accelerations + forces]
    scale = np.maximum(np.max(np.abs(a), axis=0), 1e-12)
    worst = np.max(np.abs(a[:, others] - b[:, others]) / scale[others])
    worst = max(worst, np.max(np.abs(a[1:, accelerations] - b[:-1, accelerations]) / scale[accelerations]))
    for corner, column_index in zip(CORNERS, forces):
        velocity = full_column(a, f"{corner}.velocity")
        before = np.concatenate([[0.0], velocity[:-1]])
        expected = a[:, column_index] - DAMPING[corner] * (velocity - before)
        worst = max(worst, np.max(np.abs(b[:, column_index] - expected)) / scale[column_index])
    return worst


def compare_states(a, b):
    """The largest difference between two engines' runs of the 7-DOF vehicle in its states
    (the body's motion, the corners' deflections and top mounts) over each one's scale: on a
    measured road the outputs that feed through the road (zg, the tire's load, the
    accelerations) may jump where a repeated road's period ends, and at a sample on that very
    place rounding picks the side."""
    names = ["heave", "pitch", "roll", "frontLeft.displacement"] + [f"{corner}.velocity" for corner in CORNERS]
    columns = [1 + BODY_SIGNALS.index(name) for name in names]
    columns += [1 + len(BODY_SIGNALS) + i * len(CORNER_SIGNALS) + CORNER_SIGNALS.index(signal)
                for i in range(len(CORNERS)) for signal in ("suspensionDeflection", "strut.topDisplacement")]
    scale = np.maximum(np.max(np.abs(a[:, columns]), axis=0), 1e-12)
    return np.max(np.abs(a[:, columns] - b[:, columns]) / scale)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "QuarterCar.fmu"), help="QuarterCar.fmu; VehicleBody.fmu is taken beside it")
    parser.add_argument("--out", default="out/vehicle")
    parser.add_argument("--stop", type=float, default=5.0)
    parser.add_argument("--step", type=float, default=STEP)
    parser.add_argument("--engines", nargs="+", default=["libcosim", "ecos", "omsimulator"], choices=sorted(ENGINES))
    parser.add_argument("--systems", nargs="+", default=["corners", "full"], choices=["corners", "full"])
    parser.add_argument("--road", help="an OpenCRG file (.crg): the 7-DOF vehicle drives it (the corners' system is left out)")
    parser.add_argument("--speed", type=float, default=SPEED, help="with --road: the speed, m/s")
    parser.add_argument("--road-start", type=float, default=0.0, help="with --road: the front wheels' u at the start, m")
    parser.add_argument("--road-border", type=int, default=3, choices=range(5),
                        help="with --road: beyond the file's rows 0 as the file says, 1 zero, 2 kept, 3 repeated (default), 4 mirrored")
    args = parser.parse_args(argv)
    road = None
    if args.road:
        road = MeasuredRoad(args.road, args.speed, args.road_start, args.road_border)
        args.systems = ["full"]
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    steps = int(round(args.stop / args.step))
    results = {}
    for engine in args.engines if "corners" in args.systems else []:
        rows = ENGINES[engine](args.fmu, args.step, steps)
        results[engine] = rows
        write(rows, out / f"vehicle_{engine}.csv")
        print(f"{engine}: {len(CORNERS)} independent corners, {steps} steps; rear road minus front road a wheelbase earlier: {rear_sees_front(rows, args.step):.2e} m")
    first, *others = results or [None]
    for other in others:
        difference = np.max(np.abs(results[first][:, 1:] - results[other][:, 1:]))
        print(f"{first} and {other} differ by at most {difference:.2e} (any signal)")
    if results:
        plot_corners(next(iter(results.values())), out)
        print(f"wrote {out}/vehicle_*.csv and {out / 'vehicle.png'}")
    if "full" in args.systems:
        full = run_full_vehicle(pathlib.Path(args.fmu).parent, args.step, steps, args.engines, out, road)
        if "libcosim" in full and "ecos" in full and road is None:
            print(f"7-DOF vehicle: libcosim and Ecos differ by at most {compare_engines(full['libcosim'], full['ecos']):.1e} of each signal's scale")
        elif "libcosim" in full and "ecos" in full:
            print(f"7-DOF vehicle: libcosim and Ecos differ by at most {compare_states(full['libcosim'], full['ecos']):.1e} of each state's scale")
        if "omsimulator" in full and len(full) > 1:
            other = next(engine for engine in full if engine != "omsimulator")
            differences = ", ".join(
                f"{name} {np.max(np.abs(full_column(full['omsimulator'], name) - full_column(full[other], name))) / np.max(np.abs(full_column(full[other], name))) * 100:.2f} %"
                for name in ("heave", "pitch", "roll"))
            print(f"7-DOF vehicle: OMSimulator (its master orders the exchange its own way) differs from {other} by {differences} of each signal's scale")
        first_engine, *other_engines = full
        lone = next(iter(results.values())) if results else None
        title = road and f"The seven-degree-of-freedom vehicle at {road.speed:g} m/s on {road.path.name}"
        plot_full_vehicle(full[first_engine], lone, out, {engine: full[engine] for engine in other_engines}, title)
        print(f"wrote {out}/full_vehicle_*.csv and {out / 'full_vehicle.png'}")
        results["full"] = full
    return results


if __name__ == "__main__":
    main(sys.argv[1:])

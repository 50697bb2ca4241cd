"""The seven-degree-of-freedom vehicle of scripts/systems/full-vehicle (VehicleBody on four
QuarterCar corners with the default physical corner: the unilateral tire, both stops) on rough
generated roads, run to the end by every engine: libcosim (from the OSP system structure), Ecos
(from the SSD), OMSimulator as a fixed-step system and as a strongly coupled one (CVODE on the
five FMUs imported for Model Exchange), and the tests' master that integrates the five Model
Exchange FMUs as one ODE (tests/python/model_exchange.py, DOP853 with the event indicators as
state events). Prints a Markdown table per road: each engine's wall time, the lift-offs and
stop hits its four corners counted, and how far its heave, pitch and roll are from libcosim's.

    ./scripts/rough-roads                       # classes E and H at 20 m/s, 60 s
    ./scripts/rough-roads --classes 5 --stop 5  # class E, 5 s
"""

import argparse
import pathlib
import re
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import omsimulator  # noqa: E402
import vehicle  # noqa: E402
from quartercar import value_references  # noqa: E402

CORNERS = vehicle.CORNERS
BODY = ["heave", "pitch", "roll"]
COUNTERS = ["tire.liftOffCount", "suspension.limitHits"]
CLASS_NAMES = "ABCDEFGH"
# The communication step of the co-simulations, s (the OSP structure's BaseStepSize).
STEP = 0.001
ENGINES = ["libcosim", "ecos", "omsimulator", "omsimulator-sc", "me-ode"]
# The strongly coupled systems' CVODE settings: relative tolerance, largest step (s).
SC_TOLERANCE, SC_MAXIMUM_STEP = 1e-6, 0.001


def system_files(fmu_dir, road_class):
    """A folder with the full vehicle's system structures (SSD and OSP), every corner on
    `road_class`, and the FMUs under resources/."""
    folder = vehicle.full_vehicle_folder(fmu_dir)
    ssd = folder / "SystemStructure.ssd"
    text = ssd.read_text()
    text = text.replace('<ssv:Parameter name="speed">',
                        f'<ssv:Parameter name="road.class"><ssv:Integer value="{road_class}"/></ssv:Parameter>\n'
                        '                  <ssv:Parameter name="speed">')
    ssd.write_text(text)
    osp = folder / "OspSystemStructure.xml"
    text = osp.read_text().replace('<InitialValue variable="speed">',
                                   f'<InitialValue variable="road.class"><Integer value="{road_class}"/></InitialValue>\n'
                                   '        <InitialValue variable="speed">')
    osp.write_text(text.replace("<BaseStepSize>0.001</BaseStepSize>", f"<BaseStepSize>{STEP!r}</BaseStepSize>"))
    assert text.count('variable="road.class"') == len(CORNERS) and ssd.read_text().count('"road.class"') == len(CORNERS)
    return folder


def run_libcosim(fmu_dir, road_class, stop):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    vehicle.quiet_libcosim()
    body_refs = value_references(fmu_dir / "VehicleBody.fmu")
    corner_refs = value_references(fmu_dir / "QuarterCar.fmu")
    execution = CosimExecution.from_osp_config_file(osp_path=str(system_files(fmu_dir, road_class)))
    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    refs = [body_refs[name] for name in BODY]
    rows = []
    for _ in range(int(round(stop / STEP))):
        execution.step()
        rows.append(observer.last_real_values(slave_index=index["body"], variable_references=refs))
    counts = np.array([observer.last_integer_values(slave_index=index[c], variable_references=[corner_refs[n] for n in COUNTERS])
                       for c in CORNERS])
    return np.array(rows), counts.sum(axis=0)


def run_ecos(fmu_dir, road_class, stop):
    from ecospy import EcosSimulation

    simulation = EcosSimulation(ssp_path=str(system_files(fmu_dir, road_class)), step_size=STEP)
    simulation.init(parameter_set="initialValues")
    rows = []
    for _ in range(int(round(stop / STEP))):
        simulation.step()
        rows.append([simulation.get_real(f"body::{name}") for name in BODY])
    counts = np.array([[simulation.get_integer(f"{c}::{n}") for n in COUNTERS] for c in CORNERS])
    simulation.terminate()
    return np.array(rows), counts.sum(axis=0)


def run_omsimulator(fmu_dir, road_class, stop, strongly_coupled=False):
    """OMSimulator's Lua interface on the packed .ssp (only the body's three signals recorded;
    the corners' counters printed at the end)."""
    folder = system_files(fmu_dir, road_class)
    text = re.sub(r'stepSize="[^"]*"', f'stepSize="{STEP!r}"', (folder / "SystemStructure.ssd").read_text())
    if strongly_coupled:
        solver = (f'<oms:VariableStepSolver description="cvode" absoluteTolerance="1e-10" relativeTolerance="{SC_TOLERANCE!r}" '
                  f'minimumStepSize="1e-12" maximumStepSize="{SC_MAXIMUM_STEP!r}" initialStepSize="1e-06"/>')
        text = re.sub(r"<oms:FixedStepMaster[^>]*/>", solver, text)
    ssp = omsimulator.pack(text, sorted((folder / "resources").iterdir()), folder / "full_vehicle.ssp")
    work = folder / "omsimulator"
    work.mkdir()
    model = "full_vehicle"
    prints = "\n".join(f'print("{c} " .. oms_getInteger("{model}.{model}.{c}.{n}"))' for c in CORNERS for n in COUNTERS)
    lua = f"""oms_setTempDirectory("{work / 'tmp'}")
model = oms_importFile("{ssp}")
oms_setResultFile("{model}", "result.mat")
oms_removeSignalsFromResults("{model}", ".*")
oms_addSignalsToResults("{model}", "{model}.{model}.body.(heave|pitch|roll)")
oms_setStopTime("{model}", {stop!r})
{"oms_setTolerance('" + model + "." + model + "', " + repr(SC_TOLERANCE) + ")" if strongly_coupled else ""}
{"oms_setVariableStepSize('" + model + "." + model + "', 1e-6, 1e-12, " + repr(SC_MAXIMUM_STEP) + ")" if strongly_coupled else ""}
oms_instantiate("{model}")
oms_initialize("{model}")
print("simulate " .. oms_simulate("{model}"))
{prints}
oms_terminate("{model}")
oms_delete("{model}")
"""
    (work / "run.lua").write_text(lua)
    result = omsimulator.run(work / "run.lua", work)
    output = result.stdout + result.stderr
    if result.returncode != 0 or "simulate 0" not in output or [p for p in omsimulator.problems(result) if "error" in p]:
        raise RuntimeError(f"OMSimulator did not run to the end: {output[-3000:]}")
    found = re.findall(r"^(\w+) (-?\d+)", output, re.M)
    per_corner = [int(v) for name, v in found if name in CORNERS]
    counts = np.array(per_corner).reshape(len(CORNERS), len(COUNTERS))
    values = omsimulator.read_mat(work / "result.mat")
    series = np.column_stack([values[f"{model}.{model}.body.{name}"] for name in BODY])
    times = np.asarray(values["time"])
    # On the co-simulations' grid (OMSimulator's strongly coupled results hold the solver's
    # own steps too).
    grid = np.arange(1, int(round(stop / STEP)) + 1) * STEP
    rows = np.column_stack([np.interp(grid, times, series[:, i]) for i in range(len(BODY))])
    return rows, counts.sum(axis=0)


def run_me_ode(fmu_dir, road_class, stop):
    sys.path.insert(0, str(ROOT / "tests" / "python"))
    from model_exchange import vehicle_as_one_system

    corners = vehicle_corner_parameters(road_class)
    grid = np.arange(0, int(round(stop / STEP)) + 1) * STEP
    rows, wheels, _ = vehicle_as_one_system(fmu_dir / "VehicleBody.fmu", fmu_dir / "QuarterCar.fmu", CORNERS, corners,
                                            None, None, grid, rtol=1e-8, outputs=BODY)
    counts = np.array([[w.fmu.getInteger([w.vr[n]])[0] for n in COUNTERS] for w in wheels])
    return rows[1:], counts.sum(axis=0)


def vehicle_corner_parameters(road_class):
    """Each corner's parameters as the SSD binds them, on `road_class`."""
    from lxml import etree

    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    root = etree.parse(str(vehicle.FULL_VEHICLE / "SystemStructure.ssd")).getroot()
    corners = []
    for name in CORNERS:
        component = root.find(f".//ssd:Component[@name='{name}']", ns)
        values = {}
        for parameter in component.iterfind(".//ssv:Parameter", ns):
            typed = parameter[0]
            kind = etree.QName(typed).localname
            values[parameter.get("name")] = int(typed.get("value")) if kind == "Integer" else float(typed.get("value"))
        values.pop("body.source", None)
        corners.append({**values, "road.class": road_class})
    return corners


RUNNERS = {"libcosim": run_libcosim, "ecos": run_ecos, "omsimulator": run_omsimulator,
           "omsimulator-sc": lambda d, c, s: run_omsimulator(d, c, s, strongly_coupled=True), "me-ode": run_me_ode}


def run(fmu_dir, road_class, stop, engines, me_stop=None):
    """{engine: (rows of heave, pitch, roll at each step, summed counters, wall time s)}."""
    results = {}
    for engine in engines:
        duration = me_stop if engine == "me-ode" and me_stop else stop
        started = time.perf_counter()
        rows, counts = RUNNERS[engine](fmu_dir, road_class, duration)
        results[engine] = (rows, counts, time.perf_counter() - started, duration)
    return results


def differences(results, reference="libcosim"):
    """{engine: the largest difference of heave, pitch and roll from the reference engine's,
    each over the reference's scale}, over the time both ran."""
    base = results[reference][0]
    out = {}
    for engine, (rows, *_rest) in results.items():
        n = min(len(rows), len(base))
        scale = np.max(np.abs(base[:n]), axis=0)
        out[engine] = np.max(np.abs(rows[:n] - base[:n]), axis=0) / scale
    return out


def together_until(results, engine, reference="libcosim", within=1e-6):
    """How long, s, the engine's heave, pitch and roll stay within `within` of the reference's
    scale (the whole run if they never part)."""
    base, rows = results[reference][0], results[engine][0]
    n = min(len(rows), len(base))
    scale = np.max(np.abs(base[:n]), axis=0)
    apart = np.any(np.abs(rows[:n] - base[:n]) > within * scale, axis=1)
    return (np.argmax(apart) if apart.any() else n) * STEP


def table(results, road_class, speed=20.0):
    lines = [f"Class {CLASS_NAMES[road_class - 1]} at {speed:g} m/s:", "",
             "| engine | simulated | wall time | lift-offs | stop hits | RMS heave, pitch, roll | largest difference from libcosim (heave, pitch, roll, of scale) | within 1e-6 of libcosim until |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    off = differences(results)
    for engine, (rows, counts, wall, duration) in results.items():
        rms = np.sqrt(np.mean(rows**2, axis=0))
        shown = ", ".join(f"{v:.1e}" for v in off[engine]) if engine != "libcosim" else "(reference)"
        until = f"{together_until(results, engine):g} s" if engine != "libcosim" else ""
        lines.append(f"| {engine} | {duration:g} s | {wall:.1f} s | {counts[0]} | {counts[1]} | "
                     f"{rms[0] * 1e3:.1f} mm, {rms[1] * 1e3:.1f} mrad, {rms[2] * 1e3:.1f} mrad | {shown} | {until} |")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu-dir", default=str(ROOT / "target" / "fmu"))
    parser.add_argument("--classes", type=int, nargs="+", default=[5, 8], help="ISO 8608 classes, 1..8 = A..H")
    parser.add_argument("--stop", type=float, default=60.0)
    parser.add_argument("--me-stop", type=float, default=None, help="a shorter run for the ME master (Python)")
    parser.add_argument("--engines", nargs="+", default=ENGINES, choices=ENGINES)
    args = parser.parse_args(argv)
    fmu_dir = pathlib.Path(args.fmu_dir)
    for road_class in args.classes:
        results = run(fmu_dir, road_class, args.stop, args.engines, args.me_stop)
        print(table(results, road_class))
        print()


if __name__ == "__main__":
    main(sys.argv[1:])

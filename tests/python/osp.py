"""OSP's quarter truck (tests/fixtures/osp-quarter-truck) beside QuarterCar in libcosim.

`build_fmus` compiles the 20-sim FMUs' C sources for Linux and zips them; `run` runs an
OspSystemStructure in libcosim in a child process (libcosim logs to the console) and returns
the observed values after each step; `quarter_truck` and `ground_and_car` are the two
systems: OSP's chassis + wheel + ground, and OSP's ground driving QuarterCar through its road
port (roadSource 3) with the quarter truck's values. Run as a script it prints the table of
docs/coupling.md's "With OSP's quarter truck"."""

import json
import pathlib
import shutil
import subprocess
import sys
import tempfile
import textwrap
import zipfile

import numpy as np
from scipy.linalg import expm

from reference import LINEAR_CORNER, quarter_car_matrix

FIXTURE = pathlib.Path(__file__).resolve().parents[1] / "fixtures" / "osp-quarter-truck"
NAMES = ("chassis", "wheel", "ground")
# The quarter truck's values (OspSystemStructure.xml), as QuarterCar parameters.
TRUCK = {"m2": 400.0, "ks": 15000.0, "c": 1000.0, "m1": 40.0, "kw": 150000.0}
STEP_HEIGHT_M = 0.1
STEP_TIME_S = 1.0
FILTER_RATE = 2 * np.pi * 10.0  # ground's Derivative.fh = 10 Hz


def build_fmus(folder):
    """chassis.fmu, wheel.fmu and ground.fmu for linux64 in `folder`, with their OSP model
    descriptions beside them."""
    folder = pathlib.Path(folder)
    for name in NAMES:
        work = pathlib.Path(tempfile.mkdtemp())
        source = FIXTURE / name
        shutil.copytree(source, work / name)
        binary = work / name / "binaries" / "linux64" / f"{name}.so"
        binary.parent.mkdir(parents=True)
        sources = sorted(str(p) for p in (work / name / "sources").glob("*.c"))
        # sources/defines.def asks for NO_FUNCTION_PREFIX.
        command = ["cc", "-shared", "-fPIC", "-O2", "-DNO_FUNCTION_PREFIX", "-w", f"-I{work / name / 'sources'}", *sources, "-o", str(binary), "-lm"]
        subprocess.run(command, check=True)
        with zipfile.ZipFile(folder / f"{name}.fmu", "w", zipfile.ZIP_DEFLATED) as fmu:
            for path in sorted((work / name).rglob("*")):
                if path.is_file():
                    fmu.write(path, path.relative_to(work / name))
        shutil.copy(FIXTURE / f"{name}_OspModelDescription.xml", folder)
        shutil.rmtree(work)
    return folder


def initial_values(values):
    rows = []
    for variable, value in values.items():
        kind = "Integer" if isinstance(value, int) else "Real"
        rows.append(f'<InitialValue variable="{variable}"><{kind} value="{value}"/></InitialValue>')
    return "<InitialValues>" + "".join(rows) + "</InitialValues>"


def system(folder, h, simulators, connections):
    """Writes an OspSystemStructure.xml of `simulators` {name: (fmu, {variable: value})} and
    `connections` [((simulator, variable), (simulator, variable))] into `folder`."""
    parts = [f'<Simulator name="{name}" source="{fmu}">{initial_values(values)}</Simulator>' for name, (fmu, values) in simulators.items()]
    links = [
        f'<VariableConnection><Variable simulator="{a}" name="{x}"/><Variable simulator="{b}" name="{y}"/></VariableConnection>'
        for (a, x), (b, y) in connections
    ]
    text = (
        '<?xml version="1.0" encoding="UTF-8"?>\n<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">'
        f"<BaseStepSize>{h}</BaseStepSize><Algorithm>fixedStep</Algorithm>"
        f"<Simulators>{''.join(parts)}</Simulators><Connections>{''.join(links)}</Connections></OspSystemStructure>\n"
    )
    (pathlib.Path(folder) / "OspSystemStructure.xml").write_text(text)


def run(folder, steps, observe):
    """Runs the system in `folder` for `steps` steps in libcosim (a child process); returns
    {(simulator, variable): values after each step}."""
    out = pathlib.Path(folder) / "observed.json"
    script = textwrap.dedent(
        f"""
        import json
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimObserver import CosimObserver
        execution = CosimExecution.from_osp_config_file(osp_path={str(folder)!r})
        index = {{info.name.decode(): info.index for info in execution.slave_infos()}}
        refs = {{}}
        for name, variable in {list(observe)!r}:
            for v in execution.slave_variables(slave_index=index[name]):
                if v.name.decode() == variable:
                    refs[(name, variable)] = v.reference
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer=observer)
        rows = []
        for _ in range({steps}):
            assert execution.step()
            rows.append([observer.last_real_values(slave_index=index[n], variable_references=[refs[(n, v)]])[0] for n, v in {list(observe)!r}])
        json.dump(rows, open({str(out)!r}, "w"))
        """
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    rows = np.array(json.loads(out.read_text()))
    return {key: rows[:, i] for i, key in enumerate(observe)}


def quarter_truck(fmus, h, steps, step_height=STEP_HEIGHT_M):
    """OSP's own chassis + wheel + ground: the chassis displacement after each step."""
    folder = pathlib.Path(tempfile.mkdtemp())
    for name in NAMES:
        shutil.copy(pathlib.Path(fmus) / f"{name}.fmu", folder)
    m, k, d, mw, kw = (TRUCK[x] for x in ("m2", "ks", "c", "m1", "kw"))
    simulators = {
        "chassis": ("chassis.fmu", {"C.mChassis": m, "C.kChassis": k, "R.dChassis": d}),
        "wheel": ("wheel.fmu", {"C.mWheel": mw, "C.kWheel": kw, "R.dWheel": 0.0}),
        "ground": ("ground.fmu", {"Step.amplitude": step_height}),
    }
    connections = [
        (("chassis", "p.e"), ("wheel", "p1.e")),
        (("wheel", "p1.f"), ("chassis", "p.f")),
        (("wheel", "p.e"), ("ground", "p.e")),
        (("ground", "p.f"), ("wheel", "p.f")),
    ]
    system(folder, h, simulators, connections)
    return run(folder, steps, [("chassis", "zChassis")])[("chassis", "zChassis")]


def ground_and_car(fmus, car_fmu, h, steps):
    """OSP's ground driving QuarterCar (roadSource 3) through the road port: the ground's
    velocity, the car's road and body displacement after each step."""
    folder = pathlib.Path(tempfile.mkdtemp())
    shutil.copy(pathlib.Path(fmus) / "ground.fmu", folder)
    shutil.copy(car_fmu, folder / "QuarterCar.fmu")
    simulators = {
        "ground": ("ground.fmu", {}),
        # OSP's quarter truck is linear: so is the tire of the QuarterCar it is compared with.
        "car": ("QuarterCar.fmu", {"roadSource": 3, **LINEAR_CORNER, **TRUCK}),
    }
    connections = [(("ground", "p.f"), ("car", "road.velocity")), (("car", "tireDynamicLoad"), ("ground", "p.e"))]
    system(folder, h, simulators, connections)
    observe = [("ground", "p.f"), ("car", "roadDisplacement"), ("car", "z2")]
    return run(folder, steps, observe)


def held_velocity_response(p, velocities, h):
    """The exact body displacement and road after each step of h with the road velocity
    held at velocities[k] over step k: [x, zg] with zg' = v."""
    M = np.zeros((6, 6))
    M[:4, :4] = quarter_car_matrix(p)
    M[2, 4] = p["kw"] / p["m1"]
    M[4, 5] = 1.0
    step = expm(M * h)
    y = np.zeros(6)
    body, road = [], []
    for v in velocities:
        y[5] = v
        y = step @ y
        body.append(y[1])
        road.append(y[4])
    return np.array(body), np.array(road)


def continuous_response(p, times):
    """The exact body displacement on the continuous road the ground approximates: the step
    of 0.1 m at 1 s through a first-order lag of 10 Hz, zg = 0.1 (1 - e^(-w (t - 1)))."""
    M = np.zeros((6, 6))
    M[:4, :4] = quarter_car_matrix(p)
    M[2, 4] = p["kw"] / p["m1"]
    M[4, 5] = STEP_HEIGHT_M * FILTER_RATE  # zg' = 0.1 w e, e' = -w e
    M[5, 5] = -FILTER_RATE
    start = np.zeros(6)
    start[5] = 1.0
    return np.array([(expm(M * (t - STEP_TIME_S)) @ start)[1] if t > STEP_TIME_S else 0.0 for t in times])


def errors(fmus, car_fmu, h, duration=3.0):
    """Max error of the body displacement against the continuous road, QuarterCar and OSP's
    truck, and QuarterCar's error against its exact response to the velocities it received."""
    steps = int(round(duration / h))
    times = h * np.arange(1, steps + 1)
    exact = continuous_response(TRUCK, times)
    car = ground_and_car(fmus, car_fmu, h, steps)
    # libcosim passes the ground's output after step k to the car for step k + 1.
    received = np.concatenate([[0.0], car[("ground", "p.f")][:-1]])
    held_body, held_road = held_velocity_response(TRUCK, received, h)
    truck = quarter_truck(fmus, h, steps) - quarter_truck(fmus, h, steps, step_height=0.0)
    return {
        "car": np.max(np.abs(car[("car", "z2")] - exact)),
        "truck": np.max(np.abs(truck - exact)),
        "truck_vs_received": np.max(np.abs(truck - held_body)),
        "car_vs_received": max(np.max(np.abs(car[("car", "z2")] - held_body)), np.max(np.abs(car[("car", "roadDisplacement")] - held_road))),
    }


if __name__ == "__main__":
    car_fmu = sys.argv[1] if len(sys.argv) > 1 else "target/fmu/QuarterCar.fmu"
    fmus = build_fmus(tempfile.mkdtemp())
    print("| h | QuarterCar + ground: against the continuous road | against the velocities received | chassis + wheel + ground (OSP): against the continuous road | against the velocities received |")
    print("| --- | --- | --- | --- | --- |")
    for h in (0.01, 0.001):
        e = errors(fmus, car_fmu, h)
        print(
            f"| {h} s | {e['car'] * 1e3:.3f} mm | {e['car_vs_received']:.1e} m | {e['truck'] * 1e3:.3f} mm | {e['truck_vs_received'] * 1e3:.3f} mm |"
        )

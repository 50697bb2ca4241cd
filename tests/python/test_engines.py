"""The packaged FMU in a real co-simulation engine: Open Simulation Platform's libcosim
(PyPI libcosimpy) runs the paper's baseline and gets fmpy's outputs at the same step."""

import subprocess
import sys
import textwrap

import fmpy
import numpy as np

from conftest import FMU_PATH

NAMES = ["bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "roadDisplacement", "roadPosition"]
SCALE = np.array([1.0, 0.01, 1000.0, 0.01, 100.0])


def run_in_libcosim(h, steps, start_values=None):
    """libcosim in a child process (it logs to the console, which we keep for the warnings
    check); the values come back through a file."""
    import json
    import tempfile

    out = tempfile.NamedTemporaryFile(suffix=".json", delete=False).name
    script = textwrap.dedent(
        f"""
        import json, sys
        import fmpy
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimSlave import CosimLocalSlave
        from libcosimpy.CosimObserver import CosimObserver
        md = fmpy.read_model_description({str(FMU_PATH)!r})
        refs = {{v.name: (v.valueReference, v.type) for v in md.modelVariables}}
        execution = CosimExecution.from_step_size(step_size=int(round({h} * 1e9)))
        index = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path={str(FMU_PATH)!r}, instance_name="car"))
        for name, value in {start_values or {}!r}.items():
            ref, kind = refs[name]
            if kind == "Integer":
                execution.integer_initial_value(slave_index=index, variable_reference=ref, value=int(value))
            else:
                execution.real_initial_value(slave_index=index, variable_reference=ref, value=float(value))
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer=observer)
        rows = []
        for _ in range({steps}):
            assert execution.step()
            rows.append(observer.last_real_values(slave_index=index, variable_references=[refs[n][0] for n in {NAMES!r}]))
        with open({out!r}, "w") as handle:
            json.dump(rows, handle)
        """
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    with open(out) as handle:
        return np.array(json.load(handle)), done.stdout + done.stderr


def run_in_fmpy(h, steps, start_values=None, differences=False):
    """fmpy's FMU2Slave at communication points k h. Masters differ in the step size they pass:
    Ecos passes h itself; libcosim (like fmpy's simulate_fmu) passes the difference of two
    time points, which differs from h in the last bits. Each step is exact for the size it is
    given, so the two conventions differ by about 1e-12 of scale; `differences` picks the
    second."""
    from fmpy.fmi2 import FMU2Slave

    md = fmpy.read_model_description(str(FMU_PATH))
    refs = {v.name: (v.valueReference, v.type) for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(FMU_PATH)), modelIdentifier="QuarterCar", instanceName="reference")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    for name, value in (start_values or {}).items():
        ref, kind = refs[name]
        if kind == "Integer":
            slave.setInteger([ref], [int(value)])
        else:
            slave.setReal([ref], [float(value)])
    slave.exitInitializationMode()
    rows = []
    for k in range(steps):
        slave.doStep(k * h, ((k + 1) * h - k * h) if differences else h)
        rows.append(slave.getReal([refs[n][0] for n in NAMES]))
    slave.terminate()
    slave.freeInstance()
    return np.array(rows)


def test_libcosim_runs_the_baseline_like_fmpy():
    h, steps = 0.005, 1000
    cosim, log = run_in_libcosim(h, steps)
    reference = run_in_fmpy(h, steps, differences=True)
    assert cosim.shape == reference.shape
    assert np.max(np.abs(cosim - reference) / SCALE) < 1e-12
    # libcosim reads the model description without complaint.
    assert "[warning]" not in log and "[error]" not in log


def test_libcosim_sets_parameters_like_fmpy():
    values = {"ks": 21000.0, "c": 1900.0, "road.seed": 2, "speed": 8.33}
    h, steps = 0.01, 400
    cosim, _ = run_in_libcosim(h, steps, values)
    reference = run_in_fmpy(h, steps, values, differences=True)
    assert np.max(np.abs(cosim - reference) / SCALE) < 1e-12


def ecos_available():
    try:
        import ecospy  # noqa: F401  (loads its native library, which needs Debian's libtbb12)

        return True, ""
    except Exception as error:  # pragma: no cover - depends on the machine
        return False, f"Ecos cannot load: {error}"


def test_ecos_runs_the_baseline_like_fmpy():
    import pytest

    available, why = ecos_available()
    if not available:
        pytest.skip(why + " (./scripts/test installs libtbb12 with apt-get where it can)")
    from ecospy import EcosSimulation, EcosSimulationStructure

    h, steps = 0.005, 1000
    structure = EcosSimulationStructure()
    structure.add_model("car", str(FMU_PATH))
    simulation = EcosSimulation(structure=structure, step_size=h)
    simulation.init()
    rows = []
    for _ in range(steps):
        simulation.step()
        rows.append([simulation.get_real(f"car::{name}") for name in NAMES])
    simulation.terminate()
    reference = run_in_fmpy(h, steps)
    assert np.max(np.abs(np.array(rows) - reference) / SCALE) < 1e-12


def test_the_four_corner_vehicle_in_libcosim_and_ecos(tmp_path):
    import pytest

    sys.path.insert(0, str(FMU_PATH.parents[2] / "scripts"))
    import vehicle

    engines = ["libcosim"] + (["ecos"] if ecos_available()[0] else [])
    step = 0.0025
    results = vehicle.main(["--fmu", str(FMU_PATH), "--out", str(tmp_path), "--stop", "3", "--step", str(step), "--engines", *engines, "--systems", "corners"])
    for engine, rows in results.items():
        # The rear wheels run in the front tracks: the same road one wheelbase later.
        assert vehicle.rear_sees_front(rows, step) < 1e-9 * 0.01, engine
        # Left and right tracks are two tracks of one road, not the same.
        left, right = vehicle.column(rows, "frontLeft", "roadDisplacement"), vehicle.column(rows, "frontRight", "roadDisplacement")
        assert np.max(np.abs(left - right)) > 1e-3
        # The rear corner took its own parameters: it equals a lone fmpy run of them.
        rear = {"m2": 290.0, "ks": 11449.0, "c": 1458.0, "road.offset": -2.25, "road.seed": 1, "road.v": 0.66, "speed": 20.0}
        expected = fmpy.simulate_fmu(str(FMU_PATH), step_size=step, output_interval=step, stop_time=3.0, start_values=rear, output=["tireDynamicLoad"])["tireDynamicLoad"][1:]
        assert np.max(np.abs(vehicle.column(rows, "rearLeft", "tireDynamicLoad") - expected)) < 1e-12 * 1000 * 10, engine
        assert (tmp_path / f"vehicle_{engine}.csv").stat().st_size > 1000
    assert (tmp_path / "vehicle.png").stat().st_size > 1000
    if len(results) == 2:
        a, b = results.values()
        assert np.max(np.abs(a[:, 1:] - b[:, 1:]) / np.tile(np.array([0.01, 1.0, 0.01, 1000.0, 100.0]), 4)) < 1e-11
    else:
        pytest.skip("Ecos could not load here: " + ecos_available()[1])


def test_the_seven_dof_vehicle_in_libcosim_and_ecos(tmp_path):
    """scripts/systems/full-vehicle in libcosim (its OspSystemStructure.xml, the ports joined by
    VariableGroupConnections) and in Ecos (its SSP, the connections one by one): the same
    vehicle to 3e-13 of each signal's scale, the rear wheels on the front wheels' road a
    wheelbase later, the CSVs and the plot written."""
    import pytest

    sys.path.insert(0, str(FMU_PATH.parents[2] / "scripts"))
    import vehicle

    engines = ["libcosim"] + (["ecos"] if ecos_available()[0] else [])
    step = 0.00125
    results = vehicle.main(["--fmu", str(FMU_PATH), "--out", str(tmp_path), "--stop", "2", "--step", str(step), "--engines", *engines])
    full = results["full"]
    delay = int(round(vehicle.WHEELBASE / vehicle.SPEED / step))
    for engine, rows in full.items():
        for front, rear in (("frontLeft", "rearLeft"), ("frontRight", "rearRight")):
            road = lambda corner: vehicle.full_column(rows, "roadDisplacement", corner)  # noqa: E731
            assert np.max(np.abs(road(rear)[delay:] - road(front)[:-delay])) < 1e-11, engine
        # The body moves and the seat feels it; each corner's strut carries its share.
        assert np.max(np.abs(vehicle.full_column(rows, "heave"))) > 1e-3
        assert 0.05 < vehicle.full_column(rows, "comfort.weightedRms")[-1] < 2.0
        assert (tmp_path / f"full_vehicle_{engine}.csv").stat().st_size > 1000
    assert (tmp_path / "full_vehicle.png").stat().st_size > 1000
    if len(full) == 2:
        difference = vehicle.compare_engines(full["libcosim"], full["ecos"])
        print(f"7-DOF vehicle, libcosim against Ecos: {difference:.2e} of scale")
        assert difference < 3e-13  # measured 3.0e-14
    else:
        pytest.skip("Ecos could not load here: " + ecos_available()[1])

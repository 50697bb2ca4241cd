"""OpenModelica's OMSimulator (vendor/omsimulator/, unpacked by ./scripts/test; driven through
scripts/omsimulator.py) on the FMUs and on the .ssp packages ./scripts/build-fmu writes: each
alone against fmpy, the four-corner vehicle against four lone runs, the SSDs against the SSP
1.0 schemas, and a malformed system reported."""

import pathlib
import re
import zipfile

import fmpy
import numpy as np
import pytest
from lxml import etree

from conftest import FMU_PATH

import omsimulator
from omsimulator import pack, read_mat
from quartercar import value_references
from seven_dof import CORNERS

ROOT = pathlib.Path(__file__).resolve().parents[2]
SSP_DIR = FMU_PATH.parents[1] / "ssp"
SYSTEMS = ROOT / "scripts" / "systems"
BODY_FMU = FMU_PATH.parent / "VehicleBody.fmu"
SSD_NAMESPACES = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
CORNER_SIGNALS = ["bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "roadDisplacement", "z1", "z2",
                  "v2", "strut.force"]


def run_ok(target, workdir, *options):
    result = omsimulator.run(target, workdir, *options)
    assert result.returncode == 0, result.stdout + result.stderr
    assert omsimulator.problems(result) == [], omsimulator.problems(result)
    return result


def scale_of(values):
    return max(np.max(np.abs(values)), 1e-300)


def assert_close(ours, theirs, what, tolerance=1e-12):
    error = np.max(np.abs(ours - theirs)) / scale_of(theirs)
    print(f"{what}: {error:.2e} of scale (asserted {tolerance:.0e})")
    assert error <= tolerance, f"{what}: {error:.2e} of scale"


def annotated_step(system):
    """The step of a committed system structure's OMSimulator annotation, s."""
    text = (SYSTEMS / system / "SystemStructure.ssd").read_text()
    return float(re.search(r'stepSize="([^"]+)"', text).group(1))


def road_table(path, names, values_of, duration, hold, ramp):
    """An OMSimulator table (CSV) of roads held over `hold`: columns `names`, the values of
    values_of(t) from each jump on, each jump a ramp of `ramp` s (which no communication
    point falls inside)."""
    rows = ["time," + ",".join(names)]
    for j in range(int(round(duration / hold)) + 1):
        values = ",".join(repr(float(v)) for v in values_of(j * hold))
        rows += [f"{j * hold!r},{values}", f"{(j + 1) * hold - ramp!r},{values}"]
    path.write_text("\n".join(rows) + "\n")
    return path


def one_component_ssd(name, source, parameters, step, stop):
    """A system of one FMU with start values bound (Real unless an int), OMSimulator's
    annotations included."""
    values = "\n".join(
        f'<ssv:Parameter name="{p}"><ssv:{"Integer" if isinstance(v, int) else "Real"} value="{v!r}"/></ssv:Parameter>'
        for p, v in parameters.items())
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:oms="https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
    name="{name}" version="1.0">
  <ssd:System name="{name}">
    <ssd:Elements>
      <ssd:Component name="unit" source="resources/{source}">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="initialValues"><ssv:Parameters>
{values}
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Annotations><ssc:Annotation type="org.openmodelica"><oms:Annotations><oms:SimulationInformation>
      <oms:FixedStepMaster description="oms-ma" stepSize="{step!r}" absoluteTolerance="0.0001" relativeTolerance="0.0001"/>
    </oms:SimulationInformation></oms:Annotations></ssc:Annotation></ssd:Annotations>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop!r}">
    <ssd:Annotations><ssc:Annotation type="org.openmodelica"><oms:Annotations>
      <oms:SimulationInformation resultFile="{name}_res.mat" loggingInterval="0" bufferSize="1"/>
    </oms:Annotations></ssc:Annotation></ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""


@pytest.fixture(scope="module")
def ssd_schema():
    return etree.XMLSchema(etree.parse(str(omsimulator.SCHEMAS / "SystemStructureDescription.xsd")))


def test_the_system_structures_validate_against_the_ssp_schemas(ssd_schema):
    """Both SSDs, as committed and as packed in target/ssp/, are valid SSP 1.0."""
    for system in ("vehicle", "full-vehicle"):
        committed = etree.parse(str(SYSTEMS / system / "SystemStructure.ssd"))
        assert ssd_schema.validate(committed), (system, ssd_schema.error_log)
        with zipfile.ZipFile(SSP_DIR / f"{system}.ssp") as archive:
            packed = etree.fromstring(archive.read("SystemStructure.ssd"))
            names = archive.namelist()
        assert ssd_schema.validate(packed), (system, ssd_schema.error_log)
        # An identifier, as OMSimulator requires; every FMU it names is in the package.
        assert re.fullmatch(r"[A-Za-z_]\w*", packed.get("name")), packed.get("name")
        for component in packed.iterfind(".//ssd:Component", SSD_NAMESPACES):
            assert component.get("source") in names, component.get("source")


def test_the_annotated_step_is_the_vehicle_script_step():
    """The step OMSimulator takes from the annotation is ./scripts/vehicle's default."""
    import vehicle

    for system in ("vehicle", "full-vehicle"):
        text = (SYSTEMS / system / "SystemStructure.ssd").read_text()
        assert re.findall(r'stepSize="([^"]+)"', text) == [repr(vehicle.STEP)], system


def test_quartercar_alone_in_omsimulator_equals_fmpy(tmp_path):
    """The default experiment (generated road) at 1 ms from OMSimulator's command line."""
    run_ok(FMU_PATH, tmp_path, "--mode=cs", "--stopTime=5", "--stepSize=0.001", "--resultFile=alone.mat")
    oms = read_mat(tmp_path / "alone.mat")
    ours = fmpy.simulate_fmu(str(FMU_PATH), stop_time=5.0, step_size=0.001, output_interval=0.001,
                             output=CORNER_SIGNALS)
    assert len(oms["time"]) == len(ours) == 5001
    assert np.max(np.abs(oms["time"] - ours["time"])) < 1e-12
    for name in CORNER_SIGNALS:
        assert_close(oms[name], ours[name], name)


def test_a_held_top_velocity_in_omsimulator_equals_fmpy(tmp_path):
    """body.source = 2 with strut.topVelocity held at 0.02 m/s (bound in a one-FMU .ssp), on
    the generated road. Held at 0.1 m/s for 3 s the top mount rises 30 cm: the rebound stop
    engages and the wheel leaves the road, events the FMU handles and logs, every step returns
    fmi2OK, and OMSimulator's master (which takes any other status as a failed step) runs to
    the end."""
    parameters = {"body.source": 2, "strut.topVelocity": 0.02, "m2": 435.0}
    ssp = pack(one_component_ssd("corner", "QuarterCar.fmu", parameters, 0.001, 2.0), [FMU_PATH],
               tmp_path / "corner.ssp")
    run_ok(ssp, tmp_path / "run", "--stopTime=2", "--resultFile=corner.mat")
    oms = read_mat(tmp_path / "run" / "corner.mat")
    names = ["strut.force", "strut.topDisplacement", "suspensionDeflection", "tireDynamicLoad", "v1"]
    ours = fmpy.simulate_fmu(str(FMU_PATH), stop_time=2.0, step_size=0.001, output_interval=0.001,
                             start_values=parameters, output=names)
    # OMSimulator's master adds up its steps (its time is 1e-13 s off after 2000 of them) and the
    # road under the tire follows the time: 1e-11 of scale.
    for name in names:
        assert_close(oms[f"corner.corner.unit.{name}"], ours[name], name, tolerance=1e-11)
    # The top mount moves at the held velocity, from 0 (where the body FMU's static equilibrium
    # is).
    top = oms["corner.corner.unit.strut.topDisplacement"]
    assert top[0] == 0.0 and abs(top[-1] - 0.02 * 2.0) < 1e-12
    lifted = {**parameters, "strut.topVelocity": 0.1}
    ssp = pack(one_component_ssd("corner", "QuarterCar.fmu", lifted, 0.001, 3.0), [FMU_PATH], tmp_path / "lifted.ssp")
    run_ok(ssp, tmp_path / "lifted", "--stopTime=3", "--resultFile=lifted.mat")
    oms = read_mat(tmp_path / "lifted" / "lifted.mat")
    top = oms["corner.corner.unit.strut.topDisplacement"]
    assert len(top) == 3001 and abs(top[-1] - 0.3) < 1e-12
    assert oms["corner.corner.unit.suspension.limitHits"][-1] >= 1 and oms["corner.corner.unit.tire.liftOffCount"][-1] >= 1


def test_vehicle_body_alone_under_held_forces_equals_fmpy(tmp_path):
    forces = {"frontLeft.force": 300.0, "frontRight.force": -120.0, "rearLeft.force": 80.0,
              "rearRight.force": 45.0}
    ssp = pack(one_component_ssd("body", "VehicleBody.fmu", forces, 0.001, 2.0), [BODY_FMU],
               tmp_path / "body.ssp")
    run_ok(ssp, tmp_path / "run", "--stopTime=2", "--resultFile=body.mat")
    oms = read_mat(tmp_path / "run" / "body.mat")
    names = ["heave", "pitch", "roll", "heaveAcceleration", "seat.acceleration", "comfort.weightedAcceleration",
             "frontLeft.velocity", "rearRight.displacement"]
    ours = fmpy.simulate_fmu(str(BODY_FMU), stop_time=2.0, step_size=0.001, output_interval=0.001,
                             start_values=forces, output=names)
    for name in names:
        assert_close(oms[f"body.body.unit.{name}"], ours[name], name)
    assert np.max(np.abs(ours["pitch"])) > 1e-4


def ssd_parameters(component):
    values = {}
    for parameter in component.iterfind(".//ssv:Parameter", SSD_NAMESPACES):
        value = parameter[0]
        kind = etree.QName(value).localname
        values[parameter.get("name")] = int(value.get("value")) if kind == "Integer" else float(value.get("value"))
    return values


def test_the_four_corner_ssp_equals_four_lone_runs(tmp_path):
    """target/ssp/vehicle.ssp in OMSimulator: each corner bit for bit what the same QuarterCar
    with the SSD's parameters gives alone in OMSimulator at the annotated step, and within
    1e-11 of scale what it gives in fmpy (OMSimulator adds up its steps, so its time points
    drift from fmpy's by up to 1e-13 s, and the generated road follows the time)."""
    ssd = SYSTEMS / "vehicle" / "SystemStructure.ssd"
    step = annotated_step("vehicle")
    run_ok(SSP_DIR / "vehicle.ssp", tmp_path, "--stopTime=2", "--resultFile=vehicle.mat")
    oms = read_mat(tmp_path / "vehicle.mat")
    components = etree.parse(str(ssd)).findall(".//ssd:Component", SSD_NAMESPACES)
    assert len(components) == 4
    for component in components:
        corner, parameters = component.get("name"), ssd_parameters(component)
        lone = pack(one_component_ssd(corner, "QuarterCar.fmu", parameters, step, 2.0), [FMU_PATH],
                    tmp_path / f"{corner}.ssp")
        run_ok(lone, tmp_path / corner, "--stopTime=2", f"--resultFile={corner}.mat")
        alone = read_mat(tmp_path / corner / f"{corner}.mat")
        ours = fmpy.simulate_fmu(str(FMU_PATH), stop_time=2.0, step_size=step, output_interval=step,
                                 start_values=parameters, output=CORNER_SIGNALS)
        for name in CORNER_SIGNALS:
            in_vehicle = oms[f"vehicle.vehicle.{corner}.{name}"]
            assert np.array_equal(in_vehicle, alone[f"{corner}.{corner}.unit.{name}"]), f"{corner}.{name}"
            assert_close(in_vehicle, ours[name], f"{corner}.{name} against fmpy", tolerance=1e-11)


def test_a_wrong_connector_name_is_reported(tmp_path):
    """A connection to a connector the body does not have: OMSimulator names it, then stops
    (this version aborts the process after its errors)."""
    text = (SYSTEMS / "full-vehicle" / "SystemStructure.ssd").read_text()
    broken = text.replace('endElement="body" endConnector="frontLeft.force"',
                          'endElement="body" endConnector="frontLeft.forc"', 1)
    assert broken != text
    ssp = pack(broken, [FMU_PATH, BODY_FMU], tmp_path / "broken.ssp")
    result = omsimulator.run(ssp, tmp_path / "run", "--stopTime=0.1")
    output = result.stdout + result.stderr
    assert 'error:   [addConnection] Connector "body.frontLeft.forc" not found in system' in output, output
    assert result.returncode != 0, output


@pytest.mark.parametrize("example", ["quartercar.lua", "quartercar.py"])
def test_the_readme_examples_run_and_agree_with_fmpy(example, tmp_path):
    """The OMSimulator examples of README and docs/openmodelica.md
    (scripts/examples/omsimulator/), run as a user would from the repository's root: the tire
    load's RMS they print is fmpy's to 1e-12."""
    import os
    import subprocess

    if example.endswith(".lua"):
        command = [str(omsimulator.HOME / "bin" / "OMSimulator"), f"scripts/examples/omsimulator/{example}"]
    else:
        command = [str(omsimulator.HOME / "bin" / "OMSimulatorPython3"), f"scripts/examples/omsimulator/{example}"]
    env = dict(os.environ, PATH=f"{ROOT / '.venv' / 'bin'}:{os.environ['PATH']}")
    # The examples name target/fmu/QuarterCar.fmu: run them on the FMU under test.
    work = tmp_path / "root"
    (work / "target" / "fmu").mkdir(parents=True)
    (work / "target" / "fmu" / "QuarterCar.fmu").symlink_to(FMU_PATH.resolve())
    (work / "scripts").symlink_to(ROOT / "scripts")
    result = subprocess.run(command, cwd=work, env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    printed = float(re.findall(r"^([0-9.eE+-]+)\s*(?:0)?\s*$", result.stdout, re.M)[-1])
    ours = fmpy.simulate_fmu(str(FMU_PATH), stop_time=5.0, step_size=0.001, output_interval=0.001,
                             start_values={"ks": 18500.0}, output=["stats.tireDynamicLoad.rms"])
    assert abs(printed - ours["stats.tireDynamicLoad.rms"][-1]) <= 1e-12 * printed, (printed, result.stdout[-500:])


def external_road_ssd(table, start=(0.0, 0.0, 0.0, 0.0)):
    """scripts/systems/full-vehicle with every corner on the external road (roadSource = 1, zg
    declared as a connector, its start value the road's first height `start`); with `table`,
    their zg from an OMSimulator table component (resources/roads.csv, columns zg_<corner>)."""
    root = etree.parse(str(SYSTEMS / "full-vehicle" / "SystemStructure.ssd")).getroot()
    ns = SSD_NAMESPACES
    ssd, ssv = "{%s}" % ns["ssd"], "{%s}" % ns["ssv"]
    ssc = "{http://ssp-standard.org/SSP1/SystemStructureCommon}"
    elements = root.find("ssd:System/ssd:Elements", ns)
    for component in elements.findall("ssd:Component", ns):
        if component.get("name") in CORNERS:
            parameters = component.find(".//ssv:Parameters", ns)
            parameter = etree.SubElement(parameters, ssv + "Parameter", name="roadSource")
            etree.SubElement(parameter, ssv + "Integer", value="1")
            zg0 = start[CORNERS.index(component.get("name"))]
            parameter = etree.SubElement(parameters, ssv + "Parameter", name="zg")
            etree.SubElement(parameter, ssv + "Real", value=repr(float(zg0)))
            connectors = component.find("ssd:Connectors", ns)
            connector = etree.SubElement(connectors, ssd + "Connector", name="zg", kind="input")
            etree.SubElement(connector, ssc + "Real")
    if table:
        component = etree.SubElement(elements, ssd + "Component", name="road", type="application/table",
                                     source="resources/roads.csv")
        connectors = etree.SubElement(component, ssd + "Connectors")
        for corner in CORNERS:
            connector = etree.SubElement(connectors, ssd + "Connector", name=f"zg_{corner}", kind="output")
            etree.SubElement(connector, ssc + "Real")
        connections = root.find("ssd:System/ssd:Connections", ns)
        for corner in CORNERS:
            etree.SubElement(connections, ssd + "Connection", startElement="road", startConnector=f"zg_{corner}",
                             endElement=corner, endConnector="zg")
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8").decode()


def vehicle_on_tables_ssp(folder, zg_of, duration, hold, step):
    """The vehicle of external_road_ssd with its table of the roads of zg_of, held over `hold`
    (each jump a ramp of 0.1 ms), at `step`; each corner's zg starts at zg_of(0)."""
    text = re.sub(r'stepSize="[^"]*"', f'stepSize="{step!r}"', external_road_ssd(table=True, start=zg_of(0.0)))
    roads = road_table(folder / "roads.csv", [f"zg_{c}" for c in CORNERS], zg_of, duration, hold, 1e-4)
    return pack(text, [FMU_PATH, BODY_FMU, roads], folder / f"vehicle-{step!r}.ssp")


def engine_vehicle_on_roads(engine, zg_of, duration, h):
    """The same vehicle (scripts/systems/full-vehicle, every corner roadSource = 1) in libcosim
    or Ecos from the SSD, each corner's zg set to zg_of at every communication point (an
    override in libcosim, set_real in Ecos): the top mounts' displacements after each step."""
    import vehicle

    folder = vehicle.full_vehicle_folder(FMU_PATH.parent)
    (folder / "SystemStructure.ssd").write_text(external_road_ssd(table=False, start=zg_of(0.0)))
    steps = int(round(duration / h))
    rows = []
    if engine == "ecos":
        from ecospy import EcosSimulation

        simulation = EcosSimulation(ssp_path=str(folder), step_size=h)
        simulation.init(parameter_set="initialValues")
        for k in range(steps):
            for corner, zg in zip(CORNERS, zg_of(k * h)):
                simulation.set_real(f"{corner}::zg", float(zg))
            simulation.step()
            rows.append([simulation.get_real(f"body::{c}.displacement") for c in CORNERS])
        simulation.terminate()
        return np.array(rows)
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(ssp_path=str(folder), step_size=int(round(h * 1e9)))
    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    manipulator = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=manipulator)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    body = value_references(BODY_FMU)
    zg_reference = value_references(FMU_PATH)["zg"]
    displacement_references = [body[f"{c}.displacement"] for c in CORNERS]
    for k in range(steps):
        for corner, zg in zip(CORNERS, zg_of(k * h)):
            manipulator.slave_real_values(slave_index=index[corner], variable_references=[zg_reference], values=[float(zg)])
        execution.step()
        rows.append(observer.last_real_values(slave_index=index["body"], variable_references=displacement_references))
    return np.array(rows)


@pytest.mark.parametrize("uneven", [False, True], ids=["flat start", "uneven start"])
def test_the_seven_dof_vehicle_in_omsimulator_converges_to_the_monolithic_model(tmp_path, uneven):
    """target/ssp/full-vehicle.ssp's vehicle on random external roads in OMSimulator against
    the monolithic 7-DOF model (tests/python/seven_dof.py) with the same held roads, flat at the
    start or starting at +-1 cm, different at each corner (the monolithic model from the same
    rest state): the error of the top mounts' displacements at 2.5, 1.25 and 0.625 ms converges
    at order 1 (the held exchange between body and corners), within a factor of 2 of the error
    of libcosim and Ecos running the same vehicle on the same roads at the same step."""
    from seven_dof import corner_displacements, monolithic
    from test_engines import ecos_available
    from test_vehicle import UNEVEN_START, zg_schedule

    duration, hold = 2.0, 0.02
    # test_vehicle's roads (jumps up to 2 cm) scaled to a fifth: at full size the default
    # corners' tires lift off, which the linear monolithic model does not.
    full_size = zg_schedule(31, duration, hold, start=UNEVEN_START / 0.2 if uneven else (0.0,) * 4)
    zg_of = lambda t: 0.2 * full_size(t)  # noqa: E731
    engines = ["libcosim"] + (["ecos"] if ecos_available()[0] else [])
    errors = {name: [] for name in ["omsimulator", *engines]}
    for h in (0.0025, 0.00125, 0.000625):
        ssp = vehicle_on_tables_ssp(tmp_path, zg_of, duration, hold, h)
        run_ok(ssp, tmp_path / f"run-{h!r}", f"--stopTime={duration!r}", "--resultFile=vehicle.mat")
        oms = read_mat(tmp_path / f"run-{h!r}" / "vehicle.mat")
        steps = int(round(duration / h))
        exact = corner_displacements(monolithic(np.arange(steps + 1) * h, zg_of))
        ours = np.column_stack([oms[f"full_vehicle.full_vehicle.body.{c}.displacement"] for c in CORNERS])
        assert ours.shape == exact.shape, (ours.shape, exact.shape)
        errors["omsimulator"].append(np.max(np.abs(ours - exact)))
        for engine in engines:
            errors[engine].append(np.max(np.abs(engine_vehicle_on_roads(engine, zg_of, duration, h) - exact[1:])))
    print(f"7-DOF top-mount displacement error (m), {'uneven' if uneven else 'flat'} start, "
          f"at h = 2.5, 1.25, 0.625 ms: {errors}")
    for coarse, fine in zip(errors["omsimulator"], errors["omsimulator"][1:]):
        assert 2 * 0.75 < coarse / fine < 2 * 1.33, errors
    # docs/model-exchange.md's figures at 1.25 ms: 12.6 and 14.3 um (flat), 48.1 and 42.7 um
    # (uneven) for OMSimulator and libcosim/Ecos.
    for engine_errors in errors.values():
        assert engine_errors[1] < (5e-4 if uneven else 1.5e-4), errors
    for engine in engines:
        for ours, theirs in zip(errors["omsimulator"], errors[engine]):
            assert 0.5 < ours / theirs < 2.0, errors
    if "ecos" not in engines:
        pytest.skip("compared with libcosim only: " + ecos_available()[1])


@pytest.mark.parametrize("system", ["vehicle", "full-vehicle"])
def test_the_ssp_packages_open_in_ecos_and_libcosim_too(system, tmp_path):
    """The same .ssp archives, opened by Ecos's and libcosim's SSP loaders: 0.5 s at the
    annotated step, each corner's tire load where OMSimulator has it: the independent corners
    within 2e-12 of scale (2.2e-13 measured: the engines' time points differ in their last
    bits); the 7-DOF vehicle within 2e-3 (7.5e-4 measured), the engines ordering the exchange
    differently."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    from test_engines import ecos_available

    ssp = SSP_DIR / f"{system}.ssp"
    step = annotated_step(system)
    steps = int(round(0.5 / step))
    run_ok(ssp, tmp_path, f"--stopTime={steps * step!r}", "--resultFile=oms.mat")
    oms = read_mat(tmp_path / "oms.mat")
    model = "full_vehicle" if system == "full-vehicle" else "vehicle"
    expected = np.array([oms[f"{model}.{model}.{c}.tireDynamicLoad"][steps] for c in CORNERS])
    scale = np.max(np.abs(np.concatenate([oms[f"{model}.{model}.{c}.tireDynamicLoad"] for c in CORNERS])))
    tolerance = 2e-12 if system == "vehicle" else 2e-3

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=int(round(step * 1e9)))
    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    execution.simulate_until(target_time=int(round(steps * step * 1e9)))
    tire_load = value_references(FMU_PATH)["tireDynamicLoad"]
    libcosim = np.array([observer.last_real_values(slave_index=index[c], variable_references=[tire_load])[0]
                         for c in CORNERS])
    print(f"{system}: libcosim against OMSimulator {np.max(np.abs(libcosim - expected)) / scale:.1e} of scale")
    assert np.max(np.abs(libcosim - expected)) <= tolerance * scale, (libcosim, expected)

    available, why = ecos_available()
    if not available:
        pytest.skip(why)
    from ecospy import EcosSimulation

    simulation = EcosSimulation(ssp_path=str(ssp), step_size=step)
    simulation.init(parameter_set="initialValues")
    for _ in range(steps):
        simulation.step()
    ecos = np.array([simulation.get_real(f"{c}::tireDynamicLoad") for c in CORNERS])
    simulation.terminate()
    print(f"{system}: Ecos against OMSimulator {np.max(np.abs(ecos - expected)) / scale:.1e} of scale")
    assert np.max(np.abs(ecos - expected)) <= tolerance * scale, (ecos, expected)


def test_quartercar_on_an_external_road_from_a_table_equals_the_same_steps_in_fmpy(tmp_path, make_instance):
    """roadSource = 1 with zg from an OMSimulator table (random roads held over 20 ms, up to
    4 mm jumps, each a 0.4 ms ramp between communication points) against the same FMU stepped from Python with zg set at each communication
    point: the states and the outputs without direct feedthrough, within 1e-10 of scale
    (OMSimulator's time points drift by up to 1e-13 s, so at a jump it reads the table's
    0.4 ms ramp a hair before its end)."""
    from test_vehicle import zg_schedule

    duration, hold, h = 2.0, 0.02, 0.001
    full_size = zg_schedule(31, duration, hold)
    zg_of = lambda t: float(0.2 * full_size(t)[0])  # noqa: E731
    ssd = one_component_ssd("road", "QuarterCar.fmu", {"roadSource": 1}, h, duration)
    ssd = ssd.replace('''      <ssd:Component name="unit" source="resources/QuarterCar.fmu">''', '''      <ssd:Component name="table" type="application/table" source="resources/road.csv">
        <ssd:Connectors><ssd:Connector name="height" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="unit" source="resources/QuarterCar.fmu">
        <ssd:Connectors><ssd:Connector name="zg" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>''')
    ssd = ssd.replace("    </ssd:Elements>\n", '''    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="table" startConnector="height" endElement="unit" endConnector="zg"/>
    </ssd:Connections>
''')
    road = road_table(tmp_path / "road.csv", ["height"], lambda t: [zg_of(t)], duration, hold, 4e-4)
    ssp = pack(ssd, [FMU_PATH, road], tmp_path / "road.ssp")
    run_ok(ssp, tmp_path / "run", f"--stopTime={duration!r}", "--resultFile=road.mat")
    oms = read_mat(tmp_path / "run" / "road.mat")
    names = ["z1", "z2", "v1", "v2", "suspensionDeflection", "bodyAcceleration"]
    car = make_instance({"roadSource": 1}, name="road")
    ours = [car.get_reals(names)]
    for k in range(int(round(duration / h))):
        car.set_by_name("zg", zg_of(k * h))
        car.step(h)
        ours.append(car.get_reals(names))
    ours = np.array(ours)
    assert np.max(np.abs(ours[:, 0])) > 1e-4, "the road moves the wheel"
    for i, name in enumerate(names):
        assert_close(oms[f"road.road.unit.{name}"], ours[:, i], name, tolerance=1e-10)


@pytest.mark.parametrize("uneven", [False, True], ids=["flat start", "uneven start"])
def test_the_seven_dof_vehicle_as_a_strongly_coupled_system_in_omsimulator(tmp_path, uneven):
    """The same vehicle with its five FMUs imported for Model Exchange into one strongly coupled
    OMSimulator system (CVODE, the vendored build with patches/strongly-coupled-rhs.patch, which
    passes the connections and the table's time inside the right-hand side) against the
    monolithic 7-DOF model on the table's own roads (linear between its rows): within 1e-6 of
    scale at CVODE's relative tolerance 1e-9, whatever the maximum step, and its error follows
    the tolerance; the co-simulated vehicle at 1.25 ms is printed beside it."""
    from seven_dof import corner_displacements, monolithic, monolithic_on_table
    from test_vehicle import UNEVEN_START, zg_schedule

    duration, hold = 2.0, 0.02
    full_size = zg_schedule(31, duration, hold, start=UNEVEN_START / 0.2 if uneven else (0.0,) * 4)
    zg_of = lambda t: 0.2 * full_size(t)  # noqa: E731
    roads = road_table(tmp_path / "roads.csv", [f"zg_{c}" for c in CORNERS], zg_of, duration, hold, 1e-4)
    table = np.loadtxt(roads, delimiter=",", skiprows=1)
    errors, scale = {}, 0.0
    for tolerance, maximum_step in ((1e-6, 0.001), (1e-9, 0.001), (1e-9, 0.0001)):
        solver = (f'<oms:VariableStepSolver description="cvode" absoluteTolerance="1e-12" relativeTolerance="{tolerance!r}" '
                  f'minimumStepSize="1e-12" maximumStepSize="{maximum_step!r}" initialStepSize="1e-06"/>')
        text = re.sub(r"<oms:FixedStepMaster[^>]*/>", solver, external_road_ssd(table=True, start=zg_of(0.0)))
        assert "VariableStepSolver" in text
        name = f"sc-{tolerance!r}-{maximum_step!r}"
        ssp = pack(text, [FMU_PATH, BODY_FMU, roads], tmp_path / f"{name}.ssp")
        # The command line's --tolerance and --stepSize (defaults 1e-4 and 1e-3) win over the
        # annotation's, as --stopTime wins over the DefaultExperiment: pass them here too.
        run_ok(ssp, tmp_path / name, f"--stopTime={duration!r}", "--resultFile=vehicle.mat",
               f"--tolerance={tolerance!r}", f"--stepSize={maximum_step!r}")
        result = read_mat(tmp_path / name / "vehicle.mat")
        times = np.asarray(result["time"])
        assert times[-1] == pytest.approx(duration)
        ours = np.column_stack([result[f"full_vehicle.full_vehicle.body.{c}.displacement"] for c in CORNERS])
        exact = corner_displacements(monolithic_on_table(times, table[:, 0], table[:, 1:]))
        scale = max(scale, np.max(np.abs(exact)))
        errors[(tolerance, maximum_step)] = np.max(np.abs(ours - exact))
    # The co-simulated vehicle (OMSimulator's fixed-step master) at 1.25 ms, on the same roads.
    h = 0.00125
    ssp = vehicle_on_tables_ssp(tmp_path, zg_of, duration, hold, h)
    run_ok(ssp, tmp_path / "wc", f"--stopTime={duration!r}", "--resultFile=vehicle.mat")
    result = read_mat(tmp_path / "wc" / "vehicle.mat")
    co_simulated = np.column_stack([result[f"full_vehicle.full_vehicle.body.{c}.displacement"] for c in CORNERS])
    exact = corner_displacements(monolithic(np.arange(int(round(duration / h)) + 1) * h, zg_of))
    co_simulated_error = np.max(np.abs(co_simulated - exact))
    print(f"7-DOF vehicle, OMSimulator strongly coupled, {'uneven' if uneven else 'flat'} start, "
          f"largest top-mount error (m) by (rtol, maximum step): "
          f"{errors}, scale {scale:.4e} m; co-simulated at 1.25 ms: {co_simulated_error:.3e}")
    for (tolerance, _), error in errors.items():
        assert error <= 1e3 * tolerance * scale, errors
    # At --tolerance=1e-6: 2.0e-5 (flat) and 7.4e-6 (uneven) of scale measured.
    assert errors[(1e-6, 0.001)] <= 2e-4 * scale, errors
    assert errors[(1e-9, 0.001)] <= 1e-6 * scale and errors[(1e-9, 0.0001)] <= 1e-6 * scale, errors
    assert errors[(1e-9, 0.001)] < errors[(1e-6, 0.001)] / 10, errors
    assert errors[(1e-9, 0.001)] < co_simulated_error / 1000, errors

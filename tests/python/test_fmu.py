"""The packaged FMU through fmpy: the model description, the binary's exports, exactness
against an independent solution (scipy), step-size independence, independent instances."""

import ctypes
import subprocess
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from reference import LINEAR_CORNER, quarter_car_matrix
from conftest import NONDEFAULT, PAPER, exact_solution

FMI2_FUNCTIONS = """fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate
fmi2FreeInstance fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode
fmi2Terminate fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal
fmi2SetInteger fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate
fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
fmi2GetBooleanStatus fmi2GetStringStatus""".split()
# FMI 2.0 for Model Exchange.
FMI2_ME_FUNCTIONS = """fmi2EnterEventMode fmi2NewDiscreteStates fmi2EnterContinuousTimeMode
fmi2CompletedIntegratorStep fmi2SetTime fmi2SetContinuousStates fmi2GetDerivatives
fmi2GetEventIndicators fmi2GetContinuousStates fmi2GetNominalsOfContinuousStates""".split()


def test_fmpy_validation_finds_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_packaging(fmu_path, model_description):
    names = zipfile.ZipFile(fmu_path).namelist()
    assert sorted(names) == sorted(
        ["modelDescription.xml", "binaries/linux64/QuarterCar.so", "documentation/index.html"]
    )
    assert model_description.fmiVersion == "2.0"
    assert model_description.coSimulation.modelIdentifier == "QuarterCar"
    assert model_description.guid.startswith("{") and len(model_description.guid) == 38
    html = zipfile.ZipFile(fmu_path).read("documentation/index.html").decode()
    for needle in ["bump.height", "0.01 m", "our assumption", model_description.guid, "ISO 8608"]:
        assert needle in html


def test_binary_exports_the_34_functions_and_nothing_else(unzipdir):
    library = f"{unzipdir}/binaries/linux64/QuarterCar.so"
    dll = ctypes.CDLL(library)
    assert len(FMI2_FUNCTIONS) == 34 and len(FMI2_ME_FUNCTIONS) == 10
    for name in FMI2_FUNCTIONS + FMI2_ME_FUNCTIONS:
        getattr(dll, name)
    exported = subprocess.run(
        ["nm", "-D", "--defined-only", library], capture_output=True, text=True, check=True
    ).stdout.split()
    symbols = {word for word in exported if word.startswith("fmi2") or word[0].isalpha() and len(word) > 2}
    symbols = {s for s in symbols if s not in {"T", "D", "B", "R", "W", "V"}}
    assert symbols == set(FMI2_FUNCTIONS + FMI2_ME_FUNCTIONS)


def test_model_description_contract(model_description):
    variables = {v.name: v for v in model_description.modelVariables}
    assert variables["roadSource"].type == "Integer" and variables["roadSource"].start == "2"
    assert variables["road.class"].min == "1" and variables["road.class"].max == "9"
    assert variables["ks"].variability == "tunable" and variables["m1"].variability == "fixed"
    default = model_description.defaultExperiment
    assert (float(default.startTime), float(default.stopTime), float(default.stepSize)) == (0, 5, 0.005)
    outputs = {u.variable.name: u for u in model_description.outputs}

    def inputs_of(name):
        return [d.name for d in outputs[name].dependencies if d.causality == "input"]

    def states_of(name):
        return [d.name for d in outputs[name].dependencies if d.causality != "input"]

    assert inputs_of("tireDynamicLoad") == ["zg"]
    assert inputs_of("bodyAcceleration") == ["actuator.force"]
    assert inputs_of("strut.force") == ["strut.topVelocity", "actuator.force"]
    assert inputs_of("suspensionDeflection") == []
    # In Model Exchange the outputs depend on the continuous states too.
    assert states_of("suspensionDeflection") == ["state.bodyDisplacement", "state.wheelDisplacement"]
    assert states_of("z1") == ["state.wheelDisplacement"]
    initial = {u.variable.name for u in model_description.initialUnknowns}
    states = {d.variable.derivative.name for d in model_description.derivatives}
    derivatives = {d.variable.name for d in model_description.derivatives}
    assert len(states) == len(derivatives) == 15
    expected = {v.name for v in model_description.modelVariables if v.causality in ("output", "calculatedParameter")}
    assert initial == expected | states | derivatives


def test_wrong_guid_is_refused(model_description, unzipdir):
    from fmpy.fmi2 import FMU2Slave

    slave = FMU2Slave(
        guid="{00000000-0000-0000-0000-000000000000}",
        unzipDirectory=unzipdir,
        modelIdentifier="QuarterCar",
        instanceName="wrong",
    )
    with pytest.raises(Exception):
        slave.instantiate()


@pytest.mark.parametrize("params", [PAPER, NONDEFAULT], ids=["paper", "nondefault"])
def test_random_held_input_over_random_steps_is_exact(make_instance, params):
    rng = np.random.default_rng(2024)
    steps = rng.uniform(1e-4, 0.03, 400)
    zg = np.concatenate([[0.004], rng.normal(0.0, 0.01, 399)])
    expected, _ = exact_solution(params, zg, steps)
    # Centimetres of held road, jumping at every step: beyond the linear tire's reach on the
    # unilateral tire (the wheel would fly), so the reference's linear tire is chosen.
    fmu = make_instance({"roadSource": 1, "zg": zg[0], **LINEAR_CORNER, **params})
    scale_a, scale_d, scale_f = 1.0, 0.01, 1000.0
    worst = 0.0
    for k, h in enumerate(steps):
        fmu.set(zg=zg[k])
        fmu.step(h)
        x = expected[k]
        z2, z1, v2, v1 = fmu.get("z2", "z1", "v2", "v1")
        a, d, F = fmu.get("bodyAcceleration", "suspensionDeflection", "tireDynamicLoad")
        m1, m2, kw, ks, c = (params[n] for n in ("m1", "m2", "kw", "ks", "c"))
        a_exact = (-c * (x[0] - x[2]) - ks * (x[1] - x[3])) / m2
        F_exact = kw * (x[3] - zg[k])
        worst = max(
            worst,
            abs(a - a_exact) / scale_a,
            abs(d - (x[1] - x[3])) / scale_d,
            abs(F - F_exact) / scale_f,
            abs(z2 - x[1]) / scale_d,
            abs(v1 - x[2]) / 1.0,
        )
    assert worst < 1e-9, worst


def test_simulate_fmu_with_an_input_table_matches_scipy(fmu_path):
    h = 0.005
    n = 1000
    rng = np.random.default_rng(7)
    zg = np.cumsum(rng.normal(0, 0.002, n + 1))
    table = np.array(list(zip(np.arange(n + 1) * h, zg)), dtype=[("time", np.float64), ("zg", np.float64)])
    result = fmpy.simulate_fmu(
        fmu_path,
        start_values={"roadSource": 1, **NONDEFAULT},
        input=table,
        step_size=h,
        output_interval=h,
        stop_time=n * h,
        output=["bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "z1"],
    )
    expected, _ = exact_solution(NONDEFAULT, zg, np.full(n, h))
    # fmpy records after each step, with the input of the next point applied.
    d = expected[:, 1] - expected[:, 3]
    assert np.max(np.abs(result["suspensionDeflection"][1:] - d)) < 1e-9 * 0.01
    assert np.max(np.abs(result["z1"][1:] - expected[:, 3])) < 1e-9 * 0.01


def test_results_do_not_depend_on_the_communication_step(make_instance):
    def run(steps):
        fmu = make_instance({"ks": 19000.0})
        times, values = [0.0], [fmu.get("bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "z2")]
        for h in steps:
            fmu.step(h)
            times.append(fmu.time)
            values.append(fmu.get("bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "z2"))
        return np.array(times), np.array(values)

    # Every 0.05 s, reached by 50 steps of 1 ms, 4 of 12.5 ms, or 10 of 5 ms.
    t1, v1 = run([0.001] * 3000)
    t2, v2 = run([0.0125] * 240)
    t3, v3 = run([0.005] * 600)
    scale = np.array([1.0, 0.01, 500.0, 0.01])
    common1, common2, common3 = v1[::50], v2[::4], v3[::10]
    assert np.allclose(t1[::50], t2[::4]) and np.allclose(t1[::50], t3[::10])
    assert np.max(np.abs(common1 - common2) / scale) < 1e-9
    assert np.max(np.abs(common1 - common3) / scale) < 1e-9


def test_two_instances_in_one_process_stay_independent(make_instance):
    def solo(params):
        fmu = make_instance(params)
        out = []
        for _ in range(500):
            fmu.step(0.002)
            out.append(fmu.get("tireDynamicLoad"))
        return out

    pa = {"road.seed": 3}
    pb = {"road.seed": 4, "ks": 21000.0, "roadSource": 2}
    a_alone, b_alone = solo(pa), solo(pb)
    a, b = make_instance(pa, name="a"), make_instance(pb, name="b")
    a_trace, b_trace = [], []
    for _ in range(500):
        a.step(0.002)
        b.step(0.002)
        b.set(ks=21000.0)
        a_trace.append(a.get("tireDynamicLoad"))
        b_trace.append(b.get("tireDynamicLoad"))
    assert a_trace == a_alone and b_trace == b_alone
    assert a_trace != b_trace


def test_refusals_are_logged_through_the_importer(make_instance):
    fmu = make_instance(initialize=False)
    fmu.slave.enterInitializationMode()
    with pytest.raises(Exception):
        fmu.set(m2=-435.0)
    assert any("m2 = -435" in m for m in fmu.errors())
    with pytest.raises(Exception):
        fmu.set(m1=float("nan"))
    assert any("m1 = NaN" in m for m in fmu.errors())
    assert fmu.get("m2") == 435.0
    fmu.slave.exitInitializationMode()
    with pytest.raises(Exception):
        fmu.slave.doStep(0.3, 0.01)
    assert any("currentCommunicationPoint" in m for m in fmu.errors())
    assert all("%" not in m for _, _, m in fmu.messages)


def test_tunable_stiffness_changes_between_steps(make_instance):
    # Changing ks and c mid-run: the exact solution with a switch of A between the halves.
    from scipy.linalg import expm

    fmu = make_instance({"roadSource": 1, "zg": 0.0})
    fmu.set(zg=0.01)
    for _ in range(100):
        fmu.step(0.002)
    fmu.set(ks=25000.0, c=1500.0)
    for _ in range(100):
        fmu.step(0.002)
    params = dict(PAPER)
    x_expected, _ = exact_solution(params, np.full(100, 0.01), np.full(100, 0.002), initial_zg=0.0)
    x = x_expected[-1]
    params.update(ks=25000.0, c=1500.0)
    m1, m2, kw, ks, c = (params[k] for k in ("m1", "m2", "kw", "ks", "c"))
    A = quarter_car_matrix(params)
    M = np.zeros((5, 5))
    M[:4, :4] = A
    M[2, 4] = kw / m1
    E = expm(M * 0.2)
    x = E[:4, :4] @ x + E[:4, 4] * 0.01
    assert abs(fmu.get("z2") - x[1]) < 1e-12 and abs(fmu.get("z1") - x[3]) < 1e-12


def test_binary_is_portable_to_glibc_2_17(unzipdir):
    library = f"{unzipdir}/binaries/linux64/QuarterCar.so"
    symbols = subprocess.run(["objdump", "-T", library], capture_output=True, text=True, check=True).stdout
    import re

    versions = {tuple(int(p) for p in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", symbols)}
    assert versions and max(versions) <= (2, 17), sorted(versions)
    dynamic = subprocess.run(["readelf", "-d", library], capture_output=True, text=True, check=True).stdout
    needed = set(re.findall(r"Shared library: \[([^\]]+)\]", dynamic))
    glibc = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "ld-linux-x86-64.so.2", "librt.so.1"}
    assert needed <= glibc, needed - glibc


@pytest.mark.parametrize("model", ["QuarterCar", "VehicleBody"])
def test_the_documentation_describes_every_variable_and_port(fmu_path, model):
    """documentation/index.html (what OMEdit and fmpy's GUI show): no placeholder left, every
    variable in the table with its description, every OSP port with its two variables, every
    platform binary inside."""
    import html as html_module
    import pathlib
    import re
    import xml.etree.ElementTree as ET

    path = pathlib.Path(fmu_path).with_name(f"{model}.fmu")
    archive = zipfile.ZipFile(path)
    page = html_module.unescape(archive.read("documentation/index.html").decode())
    assert not re.search(r"@[A-Z_]+@", page)
    for variable in fmpy.read_model_description(str(path)).modelVariables:
        row = re.search(rf"<tr><td><code>{re.escape(variable.name)}</code></td><td>{variable.valueReference}</td>.*</tr>", page)
        assert row and (variable.description or "") in row.group(0), variable.name
    osp = ET.parse(path.with_name(f"{model}_OspModelDescription.xml")).getroot()
    ports = [element for element in osp.iter() if element.tag.endswith("LinearMechanicalPort")]
    assert ports
    for port in ports:
        force, velocity = (v.get("ref") for v in port.iter() if v.tag.endswith("Variable"))
        expected = f"<tr><td><code>{port.get('name')}</code></td><td><code>{force}</code></td><td><code>{velocity}</code></td></tr>"
        assert expected in page, port.get("name")
    for name in archive.namelist():
        if name.startswith("binaries/"):
            assert f"<code>{name}</code>" in page, name

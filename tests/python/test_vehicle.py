"""VehicleBody.fmu alone against the exact rigid-body solution, its capabilities and refusals,
and the seven-degree-of-freedom vehicle it makes with four QuarterCar corners against an
independent monolithic model (tests/python/seven_dof.py): first order in the communication
step with held inputs, second order when the master passes the coupling signals' derivatives."""

import re
import sys
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import scipy.signal
from fmpy.fmi1 import FMICallException
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import FMU_PATH
from quartercar import Instance
from reference import exact_step, right_sided_derivatives, wk_state_space
from seven_dof import BODY, CORNER_PARAMETERS, CORNERS, Vehicle, corner_displacements, corner_rows, inverse_inertia, monolithic, monolithic_on_table, seven_dof

BODY_FMU = FMU_PATH.with_name("VehicleBody.fmu")
MOTION = ["heave", "pitch", "roll", "heaveVelocity", "pitchRate", "rollRate"]
ACCELERATIONS = ["heaveAcceleration", "pitchAcceleration", "rollAcceleration"]
BODY_REFS = {v.name: v.valueReference for v in fmpy.read_model_description(str(BODY_FMU)).modelVariables}
CORNER_REFS = {v.name: v.valueReference for v in fmpy.read_model_description(str(FMU_PATH)).modelVariables}


@pytest.fixture
def make_body():
    made = []

    def make(start_values=None, name="body", logging_on=False):
        body = Instance.open(BODY_FMU, name=name, logging_on=logging_on)
        made.append(body)
        return body.initialize(start_values)

    yield make
    for body in made:
        body.slave.fmi2FreeInstance(body.slave.component)


@pytest.fixture
def make_corner(make_instance):
    return lambda values, name: make_instance(values, name=name)


def test_fmpy_validation_reports_nothing_for_vehicle_body():
    assert validate_fmu(str(BODY_FMU)) == []
    md = fmpy.read_model_description(str(BODY_FMU))
    assert md.coSimulation.modelIdentifier == "VehicleBody"
    assert md.coSimulation.canInterpolateInputs and md.coSimulation.maxOutputDerivativeOrder == 2
    assert md.coSimulation.canSerializeFMUstate and md.coSimulation.providesDirectionalDerivative
    archive = zipfile.ZipFile(BODY_FMU)
    assert sorted(archive.namelist()) == ["binaries/linux64/VehicleBody.so", "documentation/index.html", "modelDescription.xml"]
    text = " ".join(archive.read("documentation/index.html").decode().split())
    for needle in [md.guid, "inertia.roll", "is our assumption", "seven-degree-of-freedom"]:
        assert needle in text, needle
    # The calculated corner shares are the corners' m2: the paper's 435 kg in front.
    body = Instance.open(BODY_FMU, name="shares").initialize()
    assert body.get("sprungMass.front") == pytest.approx(435.0, rel=1e-15)
    assert body.get("sprungMass.rear") == pytest.approx(290.0, rel=1e-15)
    body.slave.fmi2FreeInstance(body.slave.component)


def test_the_osp_model_description_declares_four_ports_matching_the_strut():
    """Each corner a LinearMechanicalPort, force in and velocity out, in the units of the
    contract: the counterpart of a QuarterCar's "strut" (force out, velocity in)."""
    ns = {"osp": "https://open-simulation-platform.com/OspModelDescription/1.0.1"}
    md = fmpy.read_model_description(str(BODY_FMU))
    variables = {v.name: v for v in md.modelVariables}
    strut = ET.parse(FMU_PATH.with_name("QuarterCar_OspModelDescription.xml")).getroot().find("osp:VariableGroups/osp:LinearMechanicalPort[@name='strut']", ns)
    root = ET.parse(BODY_FMU.with_name("VehicleBody_OspModelDescription.xml")).getroot()
    ports = root.findall("osp:VariableGroups/osp:LinearMechanicalPort", ns)
    assert [p.get("name") for p in ports] == CORNERS
    for port in ports:
        force = port.find("osp:Force/osp:Variable", ns)
        velocity = port.find("osp:LinearVelocity/osp:Variable", ns)
        corner = port.get("name")
        assert (force.get("ref"), velocity.get("ref")) == (f"{corner}.force", f"{corner}.velocity")
        assert variables[force.get("ref")].causality == "input" and variables[velocity.get("ref")].causality == "output"
        for variable, counterpart in ((force, "osp:Force/osp:Variable"), (velocity, "osp:LinearVelocity/osp:Variable")):
            assert variable.get("unit") == variables[variable.get("ref")].unit == strut.find(counterpart, ns).get("unit")


def body_reference(body, seat):
    """The rigid body with the seat's Wk filter as one linear system driven by the corner
    forces: x = [heave, pitch, roll, rates, Wk states (a realization of the standard's
    sections, not the FMU's)]; the seat acceleration is s . M^-1 G F."""
    rows = corner_rows(body)
    gain = inverse_inertia(body) @ rows.T  # generalized acceleration per corner force
    seat_row = np.array([1.0, seat[0], seat[1]])
    aw, bw, cw, dw = wk_state_space()
    n = 6 + aw.shape[0]
    A = np.zeros((n, n))
    A[0:3, 3:6] = np.eye(3)
    A[6:, 6:] = aw
    columns = []
    for i in range(4):
        b = np.zeros(n)
        b[3:6] = gain[:, i]
        b[6:] = bw[:, 0] * (seat_row @ gain[:, i])
        columns.append(b)
    return A, columns, gain, seat_row, cw[0]


@pytest.mark.parametrize("ramped", [False, True])
def test_the_body_alone_is_the_exact_rigid_body(make_body, ramped):
    """Random corner forces, held or ramped, over uneven steps: every output against scipy's
    exponential of the rigid body and the seat's Wk filter, within 1e-13 of its scale (8.9e-16
    measured); the
    comfort measures against the exact weighted acceleration at each sample time."""
    seat = (0.7, -0.4)
    values = {"seat.x": seat[0], "seat.y": seat[1], "stats.interval": 0.004}
    body = make_body(values)
    A, columns, gain, seat_row, cw = body_reference(BODY, seat)
    rows = corner_rows(BODY)
    rng = np.random.default_rng(21)
    x = np.zeros(len(A))
    t, samples = 0.0, [0.0]  # the weighted acceleration at the sample at t = 0
    next_sample = 0.004
    for k in range(300):
        h = rng.uniform(0.0005, 0.011)
        chains = [(rng.uniform(-900, 900), rng.uniform(-3e4, 3e4) * ramped, rng.uniform(-1e6, 1e6) * ramped) for _ in range(4)]
        body.set_values({f"{c}.force": f[0] for c, f in zip(CORNERS, chains)})
        if ramped:
            refs = [body.vr(f"{c}.force") for c in CORNERS]
            body.slave.setRealInputDerivatives(refs * 2, [1] * 4 + [2] * 4, [f[1] for f in chains] + [f[2] for f in chains])
        # Before the step: the outputs that feed through the forces see them as set.
        forces = np.array([f[0] for f in chains])
        accelerations = gain @ forces
        got = body.get_reals(ACCELERATIONS + ["seat.acceleration"])
        for value, exact, scale in zip(got, list(accelerations) + [seat_row @ accelerations], [1.0, 1.0, 1.0, 1.0]):
            assert abs(value - exact) <= 1e-13 * scale  # measured 8.9e-16 of scale
        while next_sample <= t + h + 1e-12:
            y = exact_step(A, x, next_sample - t, list(zip(chains, columns)))
            samples.append(cw @ y[6:])
            next_sample += 0.004
        x = exact_step(A, x, h, list(zip(chains, columns)))
        t += h
        body.step(h)
        # After the step the forces are still as set (held values at the step's start).
        got = dict(zip(MOTION, body.get_reals(MOTION)))
        for i, name in enumerate(MOTION):
            # Measured 3.9e-14 of each scale.
            assert abs(got[name] - x[i]) <= 1e-12 * (0.01 if i < 3 else 0.1), (k, name, got[name], x[i])
        corners = body.get_reals([f"{c}.displacement" for c in CORNERS] + [f"{c}.velocity" for c in CORNERS])
        assert np.allclose(corners[:4], rows @ x[0:3], rtol=0, atol=1e-11)
        assert np.allclose(corners[4:], rows @ x[3:6], rtol=0, atol=1e-10)
        assert abs(body.get("comfort.weightedAcceleration") - cw @ x[6:]) <= 1e-9
    samples = np.array(samples)
    assert body.get("stats.sampleCount") == len(samples)
    assert body.get("comfort.weightedRms") == pytest.approx(np.sqrt(np.mean(samples**2)), rel=1e-9)
    assert body.get("comfort.vdv") == pytest.approx(np.sum(samples**4 * 0.004) ** 0.25, rel=1e-9)
    limits = [0.315, 0.63, 1.0, 1.6, 2.5]
    assert body.get("comfort.class") == 1 + sum(body.get("comfort.weightedRms") >= v for v in limits)


def test_the_body_s_derivatives_state_and_structure(make_body):
    body = make_body({"seat.x": -0.5})
    gain = inverse_inertia(BODY) @ corner_rows(BODY).T
    refs = [body.vr(f"{c}.force") for c in CORNERS]
    forces = np.array([300.0, -120.0, 80.0, 45.0])
    rates = np.array([2e3, -5e3, 1e3, 0.0])
    jerks = np.array([1e5, 0.0, -3e5, 2e4])

    def set_inputs():
        body.slave.setReal(refs, list(forces))
        body.slave.setRealInputDerivatives(refs * 2, [1] * 4 + [2] * 4, list(rates) + list(jerks))

    for _ in range(50):
        set_inputs()
        body.step(0.002)
    set_inputs()
    names = MOTION + ACCELERATIONS + ["frontLeft.velocity", "seat.acceleration", "comfort.weightedAcceleration"]
    out = [body.vr(n) for n in names]
    first = np.array(body.slave.getRealOutputDerivatives(out, [1] * len(out)))
    second = np.array(body.slave.getRealOutputDerivatives(out, [2] * len(out)))
    # Exact: the accelerations' rates are the forces' rates over the inertias.
    assert np.allclose(first[6:9], gain @ rates, rtol=1e-12)
    assert np.allclose(second[6:9], gain @ jerks, rtol=1e-12)
    assert np.allclose(first[0:3], body.get_reals(MOTION[3:]), rtol=1e-12)
    # Against finite differences of tiny steps that ramp the same way.
    state = body.slave.getFMUstate()
    t0 = body.time
    y0 = np.array(body.get_reals(names))

    def ahead(h):
        body.slave.setFMUstate(state)
        body.time = t0
        set_inputs()
        body.step(h)
        body.slave.setReal(refs, list(forces + rates * h + jerks * h * h / 2))
        return np.array(body.get_reals(names))

    h = 1e-5
    d1, d2 = right_sided_derivatives(ahead, y0, h)
    assert np.all(np.abs(first - d1) <= 1e-4 * (np.abs(first) + np.abs(second) * h + 1e-9)), (first, d1)
    assert np.all(np.abs(second - d2) <= 1e-2 * (np.abs(second) + 1e-6)), (second, d2)
    # Directional derivatives: the accelerations feed through the forces, nothing else does.
    body.slave.setFMUstate(state)
    body.time = t0
    seed = [1.0, 0.0, 0.0, 0.0]
    d = body.slave.getDirectionalDerivative(out, refs, seed)
    expected_accelerations = gain[:, 0]
    assert np.allclose(d[6:9], expected_accelerations, rtol=1e-12)
    assert d[names.index("seat.acceleration")] == pytest.approx(np.array([1, -0.5, 0]) @ expected_accelerations, rel=1e-12)
    assert all(d[i] == 0.0 for i in range(6)) and d[names.index("frontLeft.velocity")] == 0.0
    # ModelStructure says the same.
    md = fmpy.read_model_description(str(BODY_FMU))
    index = {v.name: i + 1 for i, v in enumerate(md.modelVariables)}
    # (in Model Exchange the outputs depend on the continuous states too: the inputs here)
    deps = {u.variable.name: sorted(index[d.name] for d in u.dependencies if d.causality == "input") for u in md.outputs}
    forces_index = sorted(index[f"{c}.force"] for c in CORNERS)
    for name in ACCELERATIONS + ["seat.acceleration"]:
        assert deps[name] == forces_index
    for name in MOTION + [f"{c}.velocity" for c in CORNERS] + [f"{c}.displacement" for c in CORNERS]:
        assert deps[name] == []
    # A serialized state restores bit for bit, into another instance too.
    other = make_body({"seat.x": -0.5}, name="other")
    serialized = body.slave.serializeFMUstate(state)
    restored = other.slave.deSerializeFMUstate(serialized)
    other.slave.setFMUstate(restored)
    other.time = t0
    for fmu in (body, other):
        set_inputs()
        fmu.step(0.0037)
    assert body.get_reals(names) == other.get_reals(names)
    body.slave.freeFMUstate(state)
    other.slave.freeFMUstate(restored)


def test_the_body_refuses_bad_values_by_name(make_body):
    body = Instance.open(BODY_FMU, name="strict")
    body.slave.setupExperiment(startTime=0.0)
    body.slave.enterInitializationMode()
    for name, value, words in [
        ("mass", -1.0, "mass = -1"),
        ("inertia.roll", float("nan"), "inertia.roll = NaN"),
        ("cg.toFrontAxle", 3.0, "cg.toFrontAxle = 3"),
        ("seat.y", float("inf"), "seat.y = inf"),
        ("frontLeft.force", float("nan"), "frontLeft.force = NaN"),
    ]:
        with pytest.raises(FMICallException):
            body.set_values({name: value})
        assert words in body.errors()[-1], body.errors()[-1]
    with pytest.raises(FMICallException):
        body.slave.setReal([body.vr("heave")], [1.0])
    assert "heave cannot be set (it is an output)" in body.errors()[-1]
    body.slave.exitInitializationMode()
    ref = body.vr("rearRight.force")
    with pytest.raises(FMICallException):
        body.slave.setRealInputDerivatives([ref], [3], [1.0])
    assert "order 3" in body.errors()[-1]
    with pytest.raises(FMICallException):
        body.slave.setRealInputDerivatives([body.vr("mass")], [1], [1.0])
    assert "mass is not an input that can be interpolated (frontLeft.force, frontRight.force, rearLeft.force, rearRight.force are)" in body.errors()[-1]
    with pytest.raises(FMICallException):
        body.slave.doStep(0.0, -1.0)
    assert "communicationStepSize = -1" in body.errors()[-1]
    body.slave.fmi2FreeInstance(body.slave.component)


def test_a_saved_quarter_car_state_is_refused_by_the_body(make_body, make_instance):
    body = make_body()
    car = make_instance()
    state = car.slave.getFMUstate()
    with pytest.raises(FMICallException):
        body.slave.setFMUstate(state)
    assert "not one made by this FMU's VehicleBody" in body.errors()[-1]
    serialized = car.slave.serializeFMUstate(state)
    with pytest.raises(FMICallException):
        body.slave.deSerializeFMUstate(serialized)
    assert "not a serialized VehicleBody state" in body.errors()[-1]
    car.slave.freeFMUstate(state)


# Roads that start away from 0 and differ at each corner, m.
UNEVEN_START = np.array([0.01, -0.008, 0.006, -0.01])


def zg_schedule(seed, duration, hold=0.02, start=(0.0, 0.0, 0.0, 0.0)):
    """Random roads under each corner, held over `hold` (a multiple of every step tested),
    `start` over the first hold (0: the vehicle starts on a flat road)."""
    rng = np.random.default_rng(seed)
    table = rng.uniform(-0.01, 0.01, size=(int(np.ceil(duration / hold)) + 1, 4))
    table[0] = start
    return lambda t: table[int(np.floor(t / hold + 1e-9))]


def coupled_error(make_body, make_corner, h, derivatives, duration=2.0, start=(0.0, 0.0, 0.0, 0.0)):
    """Largest difference over `duration` between the co-simulated vehicle's top-mount
    displacements and the monolithic model's, m, on roads that start at `start`."""
    zg_of = zg_schedule(31, duration, start=start)
    vehicle = Vehicle(make_body, make_corner, derivatives, start=zg_of(0.0))
    steps = int(round(duration / h))
    times = np.arange(steps + 1) * h
    exact = corner_displacements(monolithic(times, zg_of))
    worst = 0.0
    for k in range(steps):
        vehicle.step(h, zg_of(times[k]))
        worst = max(worst, np.max(np.abs(np.array(vehicle.displacements()) - exact[k + 1])))
    return worst


def test_the_coupled_vehicle_converges_to_the_monolithic_seven_dof_model(make_body, make_corner):
    """Held inputs: first order in the communication step. With the coupling signals' exact
    derivatives passed at consistent communication points, each input is the signal's Taylor
    polynomial of degree 2 over the step, so the error is of third order (at least the
    second the issue asks for)."""
    steps = (0.004, 0.002, 0.001)
    held = [coupled_error(make_body, make_corner, h, False) for h in steps]
    ramped = [coupled_error(make_body, make_corner, h, True) for h in steps]
    print(f"max top-mount displacement error at h = 4, 2, 1 ms: held {held}, with derivatives {ramped}")
    for coarse, fine in zip(held, held[1:]):
        assert 2 * 0.8 < coarse / fine < 2 * 1.25, held
    for coarse, fine in zip(ramped, ramped[1:]):
        assert 2**3 * 0.8 < coarse / fine < 2**3 * 1.25, ramped
    # The scale: the top mounts move by centimetres.
    assert held[-1] < 1e-4 and ramped[-1] < 1e-7, (held, ramped)


def test_a_coupled_vehicle_on_roads_away_from_zero_starts_where_its_body_is(make_body, make_corner):
    """Roads that start at +-1 cm, different at each corner: every corner starts with its top
    mount where the body is (0) and its wheel where spring and tire balance, so the vehicle
    converges to the monolithic model from the same rest state (seven_dof.rest_state) at the
    same orders and errors as on a flat start. A corner that started at its road's height
    would carry ks zg(0) in its strut force for the whole run (about 170 N here)."""
    corners = Vehicle(make_body, make_corner, False, start=UNEVEN_START).corners
    forces = [c.slave.getReal([c.vr("strut.force")])[0] for c in corners]
    tops = [c.slave.getReal([c.vr("strut.topDisplacement")])[0] for c in corners]
    wheels = [c.slave.getReal([c.vr("z1")])[0] for c in corners]
    for p, zg, force, top, wheel in zip(CORNER_PARAMETERS, UNEVEN_START, forces, tops, wheels):
        balanced = p["kw"] * zg / (p["ks"] + p["kw"])
        assert top == 0.0 and wheel == pytest.approx(balanced, rel=1e-14, abs=0.0)
        # The strut holds the wheel against the tire: ks z1 upward on the body.
        assert force == pytest.approx(p["ks"] * balanced, rel=1e-12)
    print(f"initial strut forces on roads starting at {UNEVEN_START} m: {forces} N")
    steps = (0.002, 0.001)
    held = [coupled_error(make_body, make_corner, h, False, start=UNEVEN_START) for h in steps]
    ramped = [coupled_error(make_body, make_corner, h, True, start=UNEVEN_START) for h in steps]
    print(f"uneven start, max top-mount displacement error at h = 2, 1 ms: held {held}, with derivatives {ramped}")
    assert 2 * 0.8 < held[0] / held[1] < 2 * 1.25, held
    assert 2**3 * 0.8 < ramped[0] / ramped[1] < 2**3 * 1.25, ramped
    assert held[-1] < 1e-4 and ramped[-1] < 1e-7, (held, ramped)


# The generated road of scripts/systems/full-vehicle: one seed, the left wheels on its track at
# road.v = 0.66 m, the right ones at -0.66 m, the rear wheels a wheelbase behind. Each starts away
# from 0 under its wheel.
FULL_VEHICLE_ROADS = [{"road.seed": 1, "road.v": 0.66}, {"road.seed": 1, "road.v": -0.66},
                      {"road.seed": 1, "road.v": 0.66, "road.offset": -2.25},
                      {"road.seed": 1, "road.v": -0.66, "road.offset": -2.25}]


def generated_coupled_error(make_body, make_corner, h, duration=2.0):
    """The co-simulated vehicle (held exchange) on the generated roads against the monolithic
    model on the same roads (read from the corners at each communication point, linear between
    them: a reference error of second order) from the rest state on their first heights: the
    largest top-mount difference, m, and the roads at t = 0."""
    vehicle = Vehicle(make_body, make_corner, False, generated=FULL_VEHICLE_ROADS)
    steps = int(round(duration / h))
    roads, ours = [vehicle.roads()], []
    for _ in range(steps):
        vehicle.step(h)
        roads.append(vehicle.roads())
        ours.append(vehicle.displacements())
    times = np.arange(steps + 1) * h
    exact = corner_displacements(monolithic_on_table(times, times, np.array(roads)))
    return np.max(np.abs(np.array(ours) - exact[1:])), roads[0], np.max(np.abs(exact))


def test_the_coupled_vehicle_on_its_generated_roads_converges_to_the_monolithic_model(make_body, make_corner):
    """The four corners of scripts/systems/full-vehicle (with the linear corner) on their own
    generated roads, which start 7 to 15 mm away from 0, under VehicleBody: the error against
    the monolithic model from the rest state converges at order 1 in the step, as on the test
    roads. A corner that started at its road's height would carry a constant ks zg(0) in its
    strut force (94 N to 230 N here), an offset no step size removes."""
    (coarse, start, _), (fine, _, scale) = (generated_coupled_error(make_body, make_corner, h) for h in (0.002, 0.001))
    print(f"generated roads starting at {np.round(start, 6)} m: max top-mount error at h = 2, 1 ms: {coarse:.3e}, "
          f"{fine:.3e} m ({fine / scale:.2e} of scale {scale:.3e} m)")
    assert min(abs(z) for z in start) > 1e-3, start
    assert 2 * 0.8 < coarse / fine < 2 * 1.25, (coarse, fine)
    # The held exchange's first-order error, as on the test roads (about 1 % of scale at 1 ms).
    assert fine < 0.02 * scale, (fine, scale)


def one_track_run(h, duration, speed):
    """The full vehicle of scripts/systems/full-vehicle in libcosim with every wheel on road
    seed 1's reference track (road.v = 0: one track, no roll) at `speed`, the rear wheels a wheelbase behind: heave, pitch
    and the road under the front wheels at each step."""
    sys.path.insert(0, str(FMU_PATH.parents[2] / "scripts"))
    import vehicle as script
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    folder = script.full_vehicle_folder(FMU_PATH.parent)
    osp = folder / "OspSystemStructure.xml"
    text = re.sub(r'<InitialValue variable="road.v"><Real value="[^"]*"/>', '<InitialValue variable="road.v"><Real value="0.0"/>', osp.read_text())
    text = text.replace('<InitialValue variable="speed"><Real value="20.0"/>', f'<InitialValue variable="speed"><Real value="{speed!r}"/>')
    osp.write_text(text.replace("<BaseStepSize>0.001</BaseStepSize>", f"<BaseStepSize>{h!r}</BaseStepSize>"))
    execution = CosimExecution.from_osp_config_file(osp_path=str(folder))
    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    steps = int(round(duration / h))
    observer = CosimObserver.create_time_series(buffer_size=steps + 10)
    execution.add_observer(observer=observer)
    signals = [("body", BODY_REFS[n]) for n in ("heave", "pitch", "roll")] + [("frontLeft", CORNER_REFS["roadDisplacement"])]
    for slave, ref in signals:
        observer.start_time_series(slave_index=index[slave], value_reference=ref, variable_type=CosimVariableType.REAL)
    execution.simulate_until(target_time=int(round(duration * 1e9)))
    columns = []
    for slave, ref in signals:
        _, _, values = observer.time_series_real_samples(slave_index=index[slave], value_reference=ref, from_step=1, sample_count=steps)
        columns.append(np.array(values))
    return np.array(columns).T


def test_the_monolithic_model_on_a_table_tends_to_the_held_roads_as_its_ramps_shrink():
    """The reference for roads read from a table (linear between rows, each jump a ramp):
    against the held roads its top-mount error is linear in the ramp's length (a road that
    differs by a triangle of height dz and width r moves the vehicle by O(dz r)), from 1e-4 s
    to 1e-10 s."""
    duration, hold = 1.0, 0.02
    full_size = zg_schedule(31, duration, hold)
    times = np.arange(201) * 0.005
    held = corner_displacements(monolithic(times, full_size))
    errors = []
    for ramp in (1e-4, 1e-7, 1e-10):
        rows = [(j * hold + offset, full_size(j * hold)) for j in range(int(round(duration / hold)) + 1)
                for offset in (0.0, hold - ramp)]
        table_times = np.array([t for t, _ in rows])
        table_roads = np.array([zg for _, zg in rows])
        errors.append(np.max(np.abs(corner_displacements(monolithic_on_table(times, table_times, table_roads)) - held)))
    scale = np.max(np.abs(held))
    assert errors[0] > 1e-4 * scale, errors
    for coarse, fine in zip(errors, errors[1:]):
        assert 1e3 * 0.99 < coarse / fine < 1e3 * 1.01, errors


def test_wheelbase_filtering_notches_the_heave_and_peaks_the_pitch():
    """On one track with the rear wheels a wheelbase L behind, the rear wheels repeat the
    front wheels' road after L / u: the heave, excited by front and rear together, has notches
    at f = (2k + 1) u / (2 L) where the two arrive in antiphase, and peaks between them near
    k u / L; the pitch, excited by their difference, the other way round. Welch's estimate of
    |heave / road|^2 from the co-simulated vehicle (libcosim) against the monolithic model's
    frequency response."""
    speed, wheelbase, h = 10.0, BODY["wheelbase"], 0.004
    rows = one_track_run(h, 160.0, speed)
    assert np.max(np.abs(rows[:, 2])) < 1e-12, "one track: no roll"
    frequency, road = scipy.signal.welch(rows[:, 3], fs=1 / h, nperseg=4096)
    estimates = {name: scipy.signal.welch(rows[:, i], fs=1 / h, nperseg=4096)[1] / road for i, name in enumerate(("heave", "pitch"))}
    A, B = seven_dof()
    delay = wheelbase / speed
    model = {"heave": [], "pitch": []}
    for f in frequency:
        w = 2 * np.pi * f
        x = np.linalg.solve(1j * w * np.eye(14) - A, B[:, 0] + B[:, 1] + (B[:, 2] + B[:, 3]) * np.exp(-1j * w * delay))
        model["heave"].append(abs(x[0]) ** 2)
        model["pitch"].append(abs(x[1]) ** 2)
    band = (frequency > 0.5) & (frequency < 12.0)
    for name in ("heave", "pitch"):
        response = np.array(model[name])
        agreement = np.median(np.abs(np.log(estimates[name][band] / response[band])))
        print(f"{name}: median |log(Welch / model)| over 0.5-12 Hz = {agreement:.3f}")
        assert agreement < 0.15, name
    heave, pitch = estimates["heave"], estimates["pitch"]

    def extreme(values, centre, lowest):
        window = (frequency > 0.8 * centre) & (frequency < 1.2 * centre)
        i = np.flatnonzero(window)[(np.argmin if lowest else np.argmax)(values[window])]
        return frequency[i], values[i]

    for k in range(3):
        notch = (2 * k + 1) * speed / (2 * wheelbase)
        # The monolithic model's notch, near the formula's (front and rear corners differ and
        # heave couples with pitch, so not exactly at it), and the co-simulated one at it.
        f_model, _ = extreme(np.array(model["heave"]), notch, lowest=True)
        f_notch, depth = extreme(heave, notch, lowest=True)
        print(f"k = {k}: heave notch at {f_notch:.2f} Hz, the model's at {f_model:.2f} Hz (u (2k+1) / 2L = {notch:.2f} Hz)")
        assert abs(f_model - notch) < 0.06 * notch, (k, f_model, notch)
        assert abs(f_notch - f_model) <= 2.5 * (frequency[1] - frequency[0]), (k, f_notch, f_model)
        if k > 0:
            between = k * speed / wheelbase
            f_peak, peak = extreme(heave, between, lowest=False)
            f_pitch, pitch_peak = extreme(pitch, notch, lowest=False)
            f_pitch_notch, pitch_depth = extreme(pitch, between, lowest=True)
            print(f"k = {k}: heave peak at {f_peak:.2f} Hz, pitch peak at {f_pitch:.2f} Hz, pitch notch at {f_pitch_notch:.2f} Hz (k u / L = {between:.2f} Hz)")
            assert peak > 5 * depth and pitch_peak > 5 * pitch_depth, (k, peak, depth, pitch_peak, pitch_depth)
            assert abs(f_peak - between) < 0.12 * between and abs(f_pitch - notch) < 0.06 * notch, (k, f_peak, f_pitch)


def test_a_corrupt_body_state_with_a_valid_checksum_is_refused(make_body):
    """A serialized state whose body time no longer fits its next comfort sample (the next
    step would take samples never due, or billions of them) is refused even with its length
    and CRC-32 made to agree; the instance is unchanged."""
    import struct
    import zlib

    body = make_body({"frontLeft.force": 50.0})
    for _ in range(100):
        body.step(0.005)
    state = body.slave.getFMUstate()
    serialized = bytes(body.slave.serializeFMUstate(state))
    # The layout (src/fmi2/saved_state.rs): magic, version, GUID, payload length; then the
    # instance (interface, state, time, last event's time, start, stop flag and time, every
    # parameter and input, the input derivatives, two flags) and the body, whose time comes
    # first.
    guid_length = struct.unpack("<H", serialized[12:14])[0]
    md = fmpy.read_model_description(str(BODY_FMU))
    width = {"Real": 8, "Integer": 4, "Boolean": 1}
    settings = sum(width[v.type] for v in md.modelVariables if v.causality in ("parameter", "input"))
    at = 14 + guid_length + 8 + 2 + 24 + 9 + settings + 8 * 8 + 2
    assert abs(struct.unpack("<d", serialized[at : at + 8])[0] - body.time) < 1e-12
    for corrupt_time in (100.0, -3.0):
        edited = serialized[:at] + struct.pack("<d", corrupt_time) + serialized[at + 8 : -4]
        edited += struct.pack("<I", zlib.crc32(edited))
        with pytest.raises(FMICallException):
            body.slave.deSerializeFMUstate(edited)
        assert "does not fit its next comfort sample" in body.errors()[-1]
    heave = body.get("heave")
    body.step(0.005)
    assert body.get("heave") != heave and np.isfinite(body.get("heave"))
    body.slave.freeFMUstate(state)


def test_a_step_beyond_floating_point_is_refused_and_the_state_kept(make_body):
    """A force beyond ±1e12 N is refused by name; a force ramped at 1e300 N/s (its derivative
    finite, so accepted) would take the motion past floating point within the step: the step
    is refused with the reason and the state kept, so that every state the body reaches is one
    a saved state can hold."""
    body = make_body()
    body.step(0.005)
    with pytest.raises(FMICallException):
        body.set_values({"frontLeft.force": 1e300})
    assert "frontLeft.force = 1e300 refused: must be from -1000000000000 to 1000000000000" in body.errors()[-1]
    before = body.get_reals(MOTION)
    ref = body.vr("frontLeft.force")
    body.slave.setRealInputDerivatives([ref], [1], [1e300])
    with pytest.raises(FMICallException):
        body.slave.doStep(body.time, 0.005)
    assert "beyond the range of floating point; the step is refused and the state kept" in body.errors()[-1]
    assert body.get_reals(MOTION) == before
    state = body.slave.getFMUstate()
    restored = body.slave.deSerializeFMUstate(body.slave.serializeFMUstate(state))
    body.slave.freeFMUstate(restored)
    body.slave.freeFMUstate(state)
    # A refusal changes nothing, the derivative set for the step included: the master sets
    # another before it steps again.
    body.set_values({"frontLeft.force": 100.0})
    body.slave.setRealInputDerivatives([ref], [1], [0.0])
    body.step(0.005)
    assert body.get("heave") > 0

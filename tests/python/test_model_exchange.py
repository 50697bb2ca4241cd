"""QuarterCar through FMI 2.0 for Model Exchange: fmpy's solvers integrate it, and the result is
held against the exact Co-Simulation step of the same FMU (an independent method: closed-form
transitions against a variable-step BDF solver), to the solver's tolerance; Euler converges at
order 1; the event iteration enters every noise cell and both bump edges; the Jacobian is the
known state matrix and matches finite differences; the state machine of section 3.2.3 and the
value rules refuse what they must."""

import ctypes
import math
import re

import fmpy
import numpy as np
import pytest

from conftest import PAPER, quarter_car_matrix
from model_exchange import ModelExchange

SIGNALS = [
    "bodyAcceleration",
    "suspensionDeflection",
    "tireDynamicLoad",
    "roadDisplacement",
    "z1",
    "z2",
    "v1",
    "v2",
    "comfort.weightedAcceleration",
]
STATISTICS = ["stats.bodyAcceleration.rms", "stats.tireDynamicLoad.max", "comfort.weightedRms", "comfort.vdv"]


def relative_error(exact, other):
    """Largest difference over the run, relative to the signal's largest magnitude."""
    return np.max(np.abs(exact - other)) / max(np.max(np.abs(exact)), 1e-300)


def on_grid(result, times, name):
    """`name` of an ME result at `times`: fmpy records each event twice (before and after); the
    value after it is the one a right-continuous sample reads."""
    t = result["time"]
    index = np.searchsorted(t, times, side="right") - 1
    return result[name][index]


def test_cvode_matches_the_exact_step_on_the_generated_road_and_enters_every_cell(fmu_path):
    outputs = SIGNALS + STATISTICS + ["roadPosition", "stats.sampleCount"]
    exact = fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", output=outputs, output_interval=0.005)
    notes = []

    def log(environment, instance, status, category, message):
        notes.append(message.decode())

    integrated = fmpy.simulate_fmu(
        fmu_path,
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-10,
        output=outputs,
        output_interval=0.005,
        debug_logging=True,
        logger=log,
    )
    times = exact["time"]
    for name in SIGNALS + STATISTICS:
        error = relative_error(exact[name], on_grid(integrated, times, name))
        assert error < 1e-8, (name, error)  # measured up to 1.4e-9 (CVode at rtol 1e-10)
    assert integrated["stats.sampleCount"][-1] == exact["stats.sampleCount"][-1] == 1001
    # Every noise cell the wheel crosses is an event, and so are the bump's two edges.
    cells = bumps = 0
    for note in notes:
        match = re.search(r"entered (\d+) noise cell\(s\), now cell (-?\d+), and reached (\d+) bump", note)
        if match:
            cells += int(match.group(1))
            bumps += int(match.group(3))
    dx = 0.1
    end = exact["roadPosition"][-1]
    assert end == pytest.approx(100.0)
    assert cells == math.floor(end / dx + 1e-9) and bumps == 2


@pytest.mark.parametrize("rtol, within", [(1e-6, 1e-4), (1e-8, 1e-6)])
def test_cvode_error_on_the_default_experiment_follows_its_tolerance(fmu_path, rtol, within):
    """docs/model-exchange.md's table: CVode at rtol 1e-6 and 1e-8 on the default experiment,
    every signal and statistic within 1e-4 and 1e-6 of its scale of the exact step (measured
    up to 1.2e-5 and 1.2e-7, comfort.weightedAcceleration the largest); rtol 1e-10 is the test
    above."""
    outputs = SIGNALS + STATISTICS
    exact = fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", output=outputs, output_interval=0.005)
    integrated = fmpy.simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=rtol,
                                   output=outputs, output_interval=0.005)
    errors = {name: relative_error(exact[name], on_grid(integrated, exact["time"], name)) for name in outputs}
    print(f"CVode at rtol {rtol:g}: largest error {max(errors.values()):.2e} of scale ({max(errors, key=errors.get)})")
    assert max(errors.values()) < within, errors


def test_cvode_matches_the_exact_step_on_the_external_road(fmu_path, make_instance):
    # A road that steps every 10 ms, 2.5 ms after the statistics' samples: fmpy makes each
    # step an event (the table repeats the time) and holds the input between; the exact step
    # holds it over each 2.5 ms step. (fmpy's CVode sets the inputs only at its root
    # function's times, so a road that ramps inside a solver step would reach the derivatives
    # inconsistently.)
    segments = 200
    rng = np.random.default_rng(8)
    levels = np.cumsum(rng.normal(0.0, 4e-4, segments))
    jumps = 0.01 * np.arange(1, segments) + 0.0025
    rows = [(0.0, levels[0])]
    for k, at in enumerate(jumps):
        rows += [(at, levels[k]), (at, levels[k + 1])]
    rows.append((0.01 * segments, levels[-1]))
    signal = np.array(rows, dtype=[("time", np.float64), ("zg", np.float64)])
    cs = make_instance({"roadSource": 1, "zg": levels[0]})
    vr = cs.vr("zg")
    exact = {name: [] for name in SIGNALS + STATISTICS}
    h = 0.0025
    for j in range(4 * segments):
        cs.slave.setReal([vr], [levels[np.searchsorted(jumps, j * h + 1e-9, side="right")]])
        cs.step(h)
        if j % 2 == 1:
            for name, value in zip(exact, cs.get_reals(list(exact))):
                exact[name].append(value)
    integrated = fmpy.simulate_fmu(
        fmu_path,
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-10,
        start_values={"roadSource": 1, "zg": levels[0]},
        input=signal,
        output=SIGNALS + STATISTICS,
        stop_time=0.01 * segments,
        output_interval=0.005,
    )
    times = 0.005 * np.arange(1, 2 * segments + 1)
    for name in SIGNALS + STATISTICS:
        error = relative_error(np.array(exact[name]), on_grid(integrated, times, name))
        print(f"external road, {name}: CVode against the exact step {error:.2e} of scale")
        assert error < 3e-8, (name, error)  # measured up to 2.6e-9


def test_euler_converges_at_order_one(fmu_path):
    # fmpy's Euler takes one step per output interval (and stops at every event).
    exact = fmpy.simulate_fmu(fmu_path, fmi_type="CoSimulation", output=["z1"], stop_time=0.5, output_interval=0.005)
    errors = []
    for h in (2e-4, 1e-4):
        euler = fmpy.simulate_fmu(
            fmu_path, fmi_type="ModelExchange", solver="Euler", step_size=h, output=["z1"], stop_time=0.5, output_interval=h
        )
        errors.append(relative_error(exact["z1"], on_grid(euler, exact["time"], "z1")))
    order = math.log2(errors[0] / errors[1])
    assert 0.9 < order < 1.1, (errors, order)


def assert_declared(me, jacobian, names):
    """Every nonzero partial derivative `jacobian[row, column]` of der(state `row`) with
    respect to `names[column]` is one ModelStructure/Derivatives declares."""
    for row, unknown in enumerate(me.md.derivatives):
        declared = {d.name for d in unknown.dependencies}
        for column, name in enumerate(names):
            if jacobian[row, column] != 0.0:
                assert name in declared, f"{unknown.variable.name} depends on {name}"


def input_columns(me, inputs):
    """The directional derivatives of every state derivative along each of `inputs`."""
    return np.array([me.fmu.getDirectionalDerivative(me.derivatives, [me.vr[name]], [1.0]) for name in inputs]).T


def test_the_jacobian_is_the_state_matrix_and_matches_finite_differences(fmu_path):
    me = ModelExchange(fmu_path)
    me.initialize({"actuator.force": 20.0})
    # Move off equilibrium, onto the bump's slope (20 m along the road is the bump's start).
    x = me.x()
    x[:4] += [0.01, 0.002, -0.03, 0.001]
    x[6] = 24.0
    me.set_x(x)
    me.fmu.setTime(0.2)
    names = [d.variable.derivative.name for d in me.md.derivatives]
    jacobian = np.array(
        [me.fmu.getDirectionalDerivative(me.derivatives, [me.states[k]], [1.0]) for k in range(me.n)]
    ).T
    # The suspension block is the paper's A (docs/DESIGN.md), exactly.
    assert np.array_equal(jacobian[:4, :4], quarter_car_matrix(PAPER))
    # Every column against central differences of fmi2GetDerivatives; the derivatives are
    # linear in the states but for the bump's cosine in the road position.
    base = me.x()
    for k in range(me.n):
        step = 1e-6 * max(abs(base[k]), 1e-2)
        plus, minus = base.copy(), base.copy()
        plus[k] += step
        minus[k] -= step
        me.set_x(plus)
        up = me.dx()
        me.set_x(minus)
        down = me.dx()
        numeric = (up - down) / (2 * step)
        scale = np.maximum(np.abs(numeric), 1e-6 * np.max(np.abs(numeric)) + 1e-12)
        assert np.all(np.abs(jacobian[:, k] - numeric) <= 1e-6 * scale + 1e-9), names[k]
    me.set_x(base)
    assert_declared(me, jacobian, names)
    assert_declared(me, input_columns(me, ["zg", "road.velocity", "strut.topVelocity", "actuator.force", "speed"]),
                    ["zg", "road.velocity", "strut.topVelocity", "actuator.force", "speed"])
    # Inputs: d der(wheel velocity) / d actuator.force = -1/m1; d der(position) / d speed = 1.
    d_force = me.fmu.getDirectionalDerivative(me.derivatives, [me.vr["actuator.force"]], [1.0])
    assert d_force[2] == -1.0 / PAPER["m1"] and d_force[0] == 1.0 / PAPER["m2"]
    d_speed = me.fmu.getDirectionalDerivative(me.derivatives, [me.vr["speed"]], [1.0])
    assert d_speed[6] == 1.0


def test_events_advance_time_and_the_state_machine_refuses_what_it_must(fmu_path):
    me = ModelExchange(fmu_path)
    info = me.initialize()
    # The first time event is the next sample (5 ms), or the next cell boundary if sooner.
    next_defined, next_time = info[4], info[5]
    assert next_defined and 0.0 < next_time <= 0.005
    # NaN from a solver is refused by name, the states kept.
    before = me.x()
    bad = before.copy()
    bad[3] = float("nan")
    with pytest.raises(Exception):
        me.set_x(bad)
    assert "state.wheelDisplacement = NaN refused" in me.last_error()
    assert np.array_equal(me.x(), before)
    # Wrong array lengths and the other interface's functions are refused.
    with pytest.raises(Exception):
        me.fmu.getContinuousStates(np.zeros(me.n).ctypes.data_as(ctypes.POINTER(ctypes.c_double)), me.n - 1)
    assert "14 continuous states given; the model has 15" in me.last_error()
    do_step = me.fmu.dll.fmi2DoStep
    do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    assert do_step(me.fmu.component, 0.0, 0.001, 1) == 3
    assert "fmi2DoStep is not a function of Model Exchange" in me.last_error()
    # Time goes forward to the event, is handled, and may not go back before it.
    me.fmu.setTime(next_time)
    me.fmu.enterEventMode()
    me.fmu.newDiscreteStates()
    me.fmu.enterContinuousTimeMode()
    with pytest.raises(Exception):
        me.fmu.setTime(0.5 * next_time)
    assert "may not go back past an event" in me.last_error()
    # Fixed parameters are refused after initialization, tunable ones only in event mode.
    with pytest.raises(Exception):
        me.fmu.setReal([me.vr["ks"]], [20000.0])
    assert "continuous-time mode" in me.last_error()
    me.fmu.enterEventMode()
    me.fmu.setReal([me.vr["ks"]], [20000.0])
    me.fmu.newDiscreteStates()
    me.fmu.enterContinuousTimeMode()
    with pytest.raises(Exception):
        me.fmu.enterContinuousTimeMode()
    assert "not allowed in the continuous-time mode" in me.last_error()


def test_a_model_exchange_state_round_trips_and_stays_with_its_interface(fmu_path, make_instance):
    me = ModelExchange(fmu_path)
    me.initialize()
    x = me.x()
    x[:4] += [0.01, 0.002, -0.03, 0.001]
    me.set_x(x)
    me.fmu.setTime(0.001)
    state = me.fmu.getFMUstate()
    serialized = me.fmu.serializeFMUstate(state)
    expected = me.dx()
    other = ModelExchange(fmu_path, name="other")
    other.initialize()
    restored = other.fmu.deSerializeFMUstate(serialized)
    other.fmu.setFMUstate(restored)
    assert np.array_equal(other.x(), x) and np.array_equal(other.dx(), expected)
    assert bytes(other.fmu.serializeFMUstate(restored)) == bytes(serialized)
    # A Co-Simulation instance refuses it, and the reverse.
    cs = make_instance()
    with pytest.raises(Exception):
        cs.slave.deSerializeFMUstate(serialized)
    assert any("saved by a Model Exchange instance; this one is for Co-Simulation" in m for _, _, m in cs.messages)
    cs_state = cs.slave.serializeFMUstate(cs.slave.getFMUstate())
    with pytest.raises(Exception):
        other.fmu.deSerializeFMUstate(cs_state)
    assert "saved by a Co-Simulation instance" in other.last_error()


def test_co_simulation_reports_the_same_states_and_derivatives(fmu_path, make_instance):
    # libcosim reads every variable: the states and their derivatives have values in
    # Co-Simulation too, the same functions of the exact state as in Model Exchange.
    cs = make_instance({"road.offset": 3.7})
    me = ModelExchange(fmu_path)
    me.initialize({"road.offset": 3.7})
    names = [d.variable.derivative.name for d in me.md.derivatives]
    derivative_names = [d.variable.name for d in me.md.derivatives]
    assert cs.get_reals(names) == list(me.x())
    assert np.allclose(cs.get_reals(derivative_names), me.dx(), rtol=1e-14, atol=1e-300)
    cs.step(0.0123)
    x = np.array(cs.get_reals(names))
    assert x[6] == pytest.approx(3.7 + 20.0 * 0.0123, rel=1e-15)


@pytest.mark.parametrize("uneven", [False, True], ids=["flat start", "uneven start"])
def test_the_seven_dof_vehicle_integrated_as_one_system_is_the_monolithic_model(fmu_path, uneven):
    """VehicleBody and four QuarterCar corners, all Model Exchange, integrated as one ODE by a
    strongly coupled master (tests/python/model_exchange.py) on held random roads, flat at the
    start or starting at +-1 cm, different at each corner: the top mounts' displacements equal
    the monolithic 7-DOF model's from the same rest state (tests/python/seven_dof.py, by matrix
    exponential) to the solver's tolerance, where a co-simulation at 1.25 ms is off by about
    1 % of scale (tests/python/test_vehicle.py, test_omsimulator.py)."""
    from model_exchange import vehicle_as_one_system
    from seven_dof import CORNER_PARAMETERS, CORNERS, corner_displacements, monolithic
    from test_vehicle import BODY_FMU, UNEVEN_START, zg_schedule

    duration, hold = 0.5, 0.02
    full_size = zg_schedule(31, duration, hold, start=UNEVEN_START / 0.2 if uneven else (0.0,) * 4)
    zg_of = lambda t: 0.2 * full_size(t)  # noqa: E731
    times = np.arange(0, int(round(duration / 0.005)) + 1) * 0.005
    ours = vehicle_as_one_system(BODY_FMU, fmu_path, CORNERS, CORNER_PARAMETERS, zg_of, hold, times, rtol=1e-10)
    exact = corner_displacements(monolithic(times, zg_of))
    scale = np.max(np.abs(exact))
    error = np.max(np.abs(ours - exact)) / scale
    print(f"7-DOF vehicle as one ME system ({'uneven' if uneven else 'flat'} start), DOP853 at rtol 1e-10: "
          f"largest top-mount error {error:.2e} of scale ({scale:.3e} m)")
    # (1e-13 measured: both exact to rounding, the solver's tolerance far above the error.)
    assert error < 1e-11, error


def test_the_body_in_model_exchange_has_the_rigid_body_jacobian_and_its_nominals(fmu_path):
    from seven_dof import CORNERS
    from test_vehicle import BODY_FMU

    body = ModelExchange(BODY_FMU, "body")
    body.initialize()
    x = body.x()
    assert len(x) == 14 and not x.any()
    nominals = body.nominals()
    declared = [d.variable.derivative.nominal for d in body.md.derivatives]
    assert [float(n) if n is not None else 1.0 for n in declared][:6] == list(nominals[:6])
    # der(heave) = heaveVelocity, and so on: the identity block; the forces' columns give the
    # accelerations of a unit force at each corner.
    jacobian = np.array([body.fmu.getDirectionalDerivative(body.derivatives, [s], [1.0]) for s in body.states]).T
    assert np.array_equal(jacobian[0:3, 3:6], np.eye(3)) and not jacobian[3:6].any()
    forces = [f"{c}.force" for c in CORNERS]
    assert_declared(body, jacobian, [d.variable.derivative.name for d in body.md.derivatives])
    force_columns = input_columns(body, forces)
    assert force_columns[3:6].all()
    assert_declared(body, force_columns, forces)
    d_force = body.fmu.getDirectionalDerivative(body.derivatives, [body.vr["frontLeft.force"]], [1.0])
    assert d_force[3] == 1.0 / 1450.0 and d_force[4] == pytest.approx(0.9 / 1761.75, rel=1e-15)
    # A step in time with a force, integrated by fmpy's CVode, equals the exact step.
    forces = np.array([(0.0, 100.0), (0.3, 100.0)], dtype=[("time", np.float64), ("frontLeft.force", np.float64)])
    exact = fmpy.simulate_fmu(str(BODY_FMU), fmi_type="CoSimulation", input=forces, output=["heave", "pitch", "comfort.weightedRms"], stop_time=0.3, output_interval=0.005)
    integrated = fmpy.simulate_fmu(str(BODY_FMU), fmi_type="ModelExchange", relative_tolerance=1e-10, input=forces, output=["heave", "pitch", "comfort.weightedRms"], stop_time=0.3, output_interval=0.005)
    # (heave and pitch are double integrals of the force: the solver's local errors add up.)
    for name in ["heave", "pitch", "comfort.weightedRms"]:
        assert relative_error(exact[name], on_grid(integrated, exact["time"], name)) < 1e-7, name

"""The physical ports (actuator.force, roadSource 3 with road.velocity, body.source 2 with
strut.topVelocity) against an independent exact solution: scipy's matrix exponential of the
quarter car augmented with each input's polynomial over the step, for random values held or
ramped (through input derivatives) over uneven steps. Then a corner under a rigid mass that
a test master integrates equals the whole quarter car, at order 1 with held inputs and order
2 when the master passes the mass's acceleration and jerk as input derivatives."""

import numpy as np
import pytest
from scipy.linalg import expm

from conftest import NONDEFAULT
from reference import LINEAR_CORNER, exact_step, quarter_car_matrix, right_sided_derivatives

G = 9.80665


def corner_matrices(p, external_body):
    """x = [z2', z2, z1', z1] (with an external body z2', z2 are the top mount's, moved by
    its input alone); the columns of B: how zg and the actuator force u enter x'."""
    m1, m2, kw, ks, c = (p[k] for k in ("m1", "m2", "kw", "ks", "c"))
    A = quarter_car_matrix(p)
    b_zg = np.array([0.0, 0.0, kw / m1, 0.0])
    b_u = np.array([1 / m2, 0.0, -1 / m1, 0.0])
    if external_body:
        A[0, :] = 0.0
        b_u[0] = 0.0
    return A, b_zg, b_u


def outputs(p, x, zg, u, v_top=None):
    m1, m2, kw, ks, c = (p[k] for k in ("m1", "m2", "kw", "ks", "c"))
    top_v = x[0] if v_top is None else v_top
    strut = -ks * (x[1] - x[3]) - c * (top_v - x[2]) + u
    return {"strut.force": strut, "tireDynamicLoad": kw * (x[3] - zg), "z1": x[3], "strut.topDisplacement": x[1]}


def check(fmu_value, exact, scale, name):
    assert abs(fmu_value - exact) <= 1e-12 * scale, (name, fmu_value, exact)  # measured 2.4e-14 of scale


@pytest.mark.parametrize("ramped", [False, True])
def test_actuator_force_on_the_external_road_is_exact(make_instance, ramped):
    p = NONDEFAULT
    # The reference is the linear corner: its tire holds the wheel to the road.
    fmu = make_instance({**p, "roadSource": 1, **LINEAR_CORNER})
    A, b_zg, b_u = corner_matrices(p, external_body=False)
    rng = np.random.default_rng(11)
    x = np.zeros(4)
    worst = {}
    for k in range(200):
        h = rng.uniform(0.0005, 0.02)
        zg = (rng.uniform(-0.01, 0.01), rng.uniform(-0.1, 0.1) * ramped, rng.uniform(-5, 5) * ramped)
        u = (rng.uniform(-800, 800), rng.uniform(-2e4, 2e4) * ramped, rng.uniform(-1e6, 1e6) * ramped)
        fmu.set(zg=zg[0], actuator__force=u[0])
        if ramped:
            fmu.slave.setRealInputDerivatives(
                [fmu.vr("zg"), fmu.vr("zg"), fmu.vr("actuator.force"), fmu.vr("actuator.force")],
                [1, 2, 1, 2],
                [zg[1], zg[2], u[1], u[2]],
            )
        fmu.step(h)
        x = exact_step(A, x, h, [(zg, b_zg), (u, b_u)])
        expected = outputs(p, x, zg[0], u[0])
        # Outputs read after the step see the inputs as set (the step's start values).
        for name, value in expected.items():
            scale = {"strut.force": 1000.0, "tireDynamicLoad": 1000.0}.get(name, 0.01)
            check(fmu.get(name), value, scale, name)
            worst[name] = max(worst.get(name, 0.0), abs(fmu.get(name) - value) / scale)
        m2 = p["m2"]
        assert fmu.get("strut.force") == pytest.approx(m2 * fmu.get("bodyAcceleration"), rel=1e-12, abs=1e-9)


@pytest.mark.parametrize("ramped", [False, True])
def test_the_road_velocity_is_integrated_exactly(make_instance, ramped):
    p = NONDEFAULT
    zg0 = 0.004
    fmu = make_instance({**p, "roadSource": 3, "zg": zg0})
    assert fmu.get("roadDisplacement") == zg0
    A, b_zg, _ = corner_matrices(p, external_body=False)
    # The road is a state: zg' = road.velocity.
    A5 = np.zeros((5, 5))
    A5[:4, :4] = A
    A5[:4, 4] = b_zg
    rng = np.random.default_rng(12)
    x = np.array([0.0, zg0, 0.0, zg0, zg0])
    for k in range(200):
        h = rng.uniform(0.0005, 0.02)
        v = (rng.uniform(-0.2, 0.2), rng.uniform(-5, 5) * ramped, rng.uniform(-100, 100) * ramped)
        fmu.set(road__velocity=v[0], zg=123.0)  # zg is not used with roadSource 3
        if ramped:
            fmu.slave.setRealInputDerivatives([fmu.vr("road.velocity")] * 2, [1, 2], [v[1], v[2]])
        fmu.step(h)
        x = exact_step(A5, x, h, [(v, np.eye(5)[4])])
        check(fmu.get("roadDisplacement"), x[4], 0.01, "roadDisplacement")
        for name, value in outputs(p, x[:4], x[4], 0.0).items():
            check(fmu.get(name), value, {"strut.force": 1000.0, "tireDynamicLoad": 1000.0}.get(name, 0.01), name)
    # road.velocity feeds through nothing: its directional derivatives are 0.
    refs = [fmu.vr(n) for n in ("tireDynamicLoad", "roadDisplacement", "strut.force")]
    assert fmu.slave.getDirectionalDerivative(refs, [fmu.vr("road.velocity")], [1.0]) == [0.0, 0.0, 0.0]


@pytest.mark.parametrize("ramped", [False, True])
def test_an_external_body_moves_the_top_mount_exactly(make_instance, ramped):
    p = NONDEFAULT
    fmu = make_instance(
        {**p, "roadSource": 1, "body.source": 2, **LINEAR_CORNER}, logging_on=True
    )
    notes = [m for s, c, m in fmu.messages if "body.source = 2" in m]
    assert len(notes) == 1 and "read 0" in notes[0]
    A, b_zg, b_u = corner_matrices(p, external_body=True)
    rng = np.random.default_rng(13)
    x = np.zeros(4)
    for k in range(200):
        h = rng.uniform(0.0005, 0.02)
        zg = (rng.uniform(-0.01, 0.01), 0.0, 0.0)
        u = (rng.uniform(-300, 300), rng.uniform(-1e4, 1e4) * ramped, 0.0)
        v = (rng.uniform(-0.3, 0.3), rng.uniform(-20, 20) * ramped, rng.uniform(-500, 500) * ramped)
        fmu.set(zg=zg[0], actuator__force=u[0], strut__topVelocity=v[0])
        if ramped:
            refs = [fmu.vr("actuator.force"), fmu.vr("strut.topVelocity"), fmu.vr("strut.topVelocity")]
            fmu.slave.setRealInputDerivatives(refs, [1, 1, 2], [u[1], v[1], v[2]])
        fmu.step(h)
        # The top mount moves with its input: z_top' = v_top, v_top' = its rate chain.
        x[0] = v[0]
        x = exact_step(A, x, h, [(zg, b_zg), (u, b_u), ((v[1], v[2], 0.0), np.eye(4)[0])])
        for name, value in outputs(p, x, zg[0], u[0], v_top=v[0]).items():
            check(fmu.get(name), value, {"strut.force": 1000.0, "tireDynamicLoad": 1000.0}.get(name, 0.01), name)
    # The body's outputs are the body FMU's: 0 here.
    for name in ["bodyAcceleration", "comfort.weightedAcceleration", "stats.bodyAcceleration.rms", "comfort.weightedRms", "analytic.bodyAccelerationRms"]:
        assert fmu.get(name) == 0.0, name
    assert fmu.get("comfort.class") == 0
    # Feedthrough of the top velocity: strut.force by -c, v2 by 1.
    d = fmu.slave.getDirectionalDerivative([fmu.vr("strut.force"), fmu.vr("v2")], [fmu.vr("strut.topVelocity")], [1.0])
    assert d == pytest.approx([-p["c"], 1.0], rel=1e-15)
    assert fmu.get("strut.staticForce") == pytest.approx(p["m2"] * G, rel=1e-15)


def whole_and_corner(make_instance, h, with_derivatives, duration=2.0):
    """The body displacement of the whole quarter car and of a corner under a rigid mass m2
    integrated by the test master (exactly for the force it is given), on the same road."""
    p = NONDEFAULT
    m2 = p["m2"]
    whole = make_instance({**p, "roadSource": 1})
    corner = make_instance({**p, "roadSource": 1, "body.source": 2})
    v, z = 0.0, 0.0  # the master's mass: deviations from static equilibrium
    errors = []
    n = int(round(duration / h))
    for k in range(n):
        t = k * h
        zg = 0.01 * np.sin(2 * np.pi * 1.5 * t) + 0.004 * np.sin(2 * np.pi * 7.0 * t)
        zg_rate = 0.01 * 2 * np.pi * 1.5 * np.cos(2 * np.pi * 1.5 * t) + 0.004 * 2 * np.pi * 7.0 * np.cos(2 * np.pi * 7.0 * t)
        for fmu in (whole, corner):
            fmu.set(zg=zg)
            fmu.slave.setRealInputDerivatives([fmu.vr("zg")], [1], [zg_rate])
        corner.set(strut__topVelocity=v)
        force = corner.get("strut.force")
        if with_derivatives:
            # The force's rate depends on the top mount's acceleration: pass that first.
            corner.slave.setRealInputDerivatives([corner.vr("strut.topVelocity")], [1], [force / m2])
            force_rate = corner.slave.getRealOutputDerivatives([corner.vr("strut.force")], [1])[0]
            corner.slave.setRealInputDerivatives([corner.vr("strut.topVelocity")], [2], [force_rate / m2])
        whole.step(h)
        corner.step(h)
        # The master's rigid mass, with the force held (or ramped, as passed to the corner).
        rate = force_rate / m2 if with_derivatives else 0.0
        z += v * h + force / m2 * h**2 / 2 + rate * h**3 / 6
        v += force / m2 * h + rate * h**2 / 2
        errors.append(abs(corner.get("strut.topDisplacement") - whole.get("z2")))
    return max(errors)


@pytest.mark.parametrize("with_derivatives, order, within_m", [(False, 1, 7e-3), (True, 2, 2.5e-5)])
def test_a_corner_under_a_rigid_mass_converges_to_the_whole_quarter_car(make_instance, with_derivatives, order, within_m):
    """docs/coupling.md's figures: the body's largest displacement error at 4 and 2 ms, held
    inputs (1.35 and 0.66 mm) and with the mass's acceleration and jerk passed (10.0 and
    2.4 um), each converging at its order."""
    coarse = whole_and_corner(make_instance, 0.004, with_derivatives)
    fine = whole_and_corner(make_instance, 0.002, with_derivatives)
    ratio = coarse / fine
    print(f"a corner under a rigid mass, {'with' if with_derivatives else 'without'} derivatives: {coarse:.3e} m at 4 ms, {fine:.3e} m at 2 ms")
    assert 2**order * 0.8 < ratio < 2**order * 1.25, (coarse, fine, ratio)
    assert fine < within_m, fine


def test_an_actuator_on_the_generated_road_superposes_on_the_passive_run(make_instance):
    """The model is linear: the generated-road run with an actuator force (first given after
    some steps, when the FMU takes on the actuator's states) is the passive run plus the
    actuator's own response on a flat road, which the exact tests above check."""
    p = NONDEFAULT
    active = make_instance({**p, "speed": 17.0})
    passive = make_instance({**p, "speed": 17.0})
    flat = make_instance({**p, "roadSource": 1})
    rng = np.random.default_rng(14)
    state = None
    for k in range(400):
        h = rng.uniform(0.0005, 0.006)
        u = 0.0 if k < 150 else rng.uniform(-500, 500)
        for fmu in (active, flat):
            fmu.set(actuator__force=u)
        if k == 100:
            state = active.slave.getFMUstate()
            saved_time = active.time
        for fmu in (active, passive, flat):
            fmu.step(h)
        for name, scale in [("z1", 0.01), ("z2", 0.01), ("strut.force", 1000.0), ("tireDynamicLoad", 1000.0), ("bodyAcceleration", 10.0)]:
            expected = passive.get(name) + flat.get(name)  # the flat road's zg is 0
            check(active.get(name), expected, scale, name)
    # A state saved before the actuator's states existed restores, and the run repeats.
    end = [active.get(n) for n in ("z1", "z2", "strut.force")]
    active.slave.setFMUstate(state)
    active.time = saved_time
    rng = np.random.default_rng(14)
    for k in range(400):
        h = rng.uniform(0.0005, 0.006)
        u = 0.0 if k < 150 else rng.uniform(-500, 500)
        if k >= 100:
            active.set(actuator__force=u)
            active.step(h)
    assert [active.get(n) for n in ("z1", "z2", "strut.force")] == end


def test_output_derivatives_follow_the_ramped_ports(make_instance):
    """Exact output derivatives with an external body and an actuator, their inputs ramped:
    against finite differences of tiny steps that ramp the same way."""
    p = NONDEFAULT
    fmu = make_instance({**p, "roadSource": 1, "body.source": 2, "zg": 0.004})
    names = ["strut.force", "strut.topDisplacement", "z1", "v1", "tireDynamicLoad", "v2"]
    refs = [fmu.vr(n) for n in names]
    ramps = {"strut.topVelocity": (0.05, 2.0, -30.0), "actuator.force": (120.0, 4000.0, -2e5)}

    def set_inputs():
        fmu.set_values({name: value for name, (value, _, _) in ramps.items()})
        for name, (_, rate, acceleration) in ramps.items():
            fmu.slave.setRealInputDerivatives([fmu.vr(name)] * 2, [1, 2], [rate, acceleration])

    for _ in range(100):
        set_inputs()
        fmu.step(0.002)
    set_inputs()
    first = np.array(fmu.slave.getRealOutputDerivatives(refs, [1] * len(refs)))
    second = np.array(fmu.slave.getRealOutputDerivatives(refs, [2] * len(refs)))
    state = fmu.slave.getFMUstate()
    t0 = fmu.time
    y0 = np.array(fmu.get_reals(names))

    def ahead(h):
        fmu.slave.setFMUstate(state)
        fmu.time = t0
        set_inputs()
        fmu.step(h)
        # The inputs where the ramps have taken them (the outputs feed through them).
        fmu.set_values({name: value + rate * h + acceleration * h * h / 2 for name, (value, rate, acceleration) in ramps.items()})
        return np.array(fmu.get_reals(names))

    h = 2e-6
    d1, d2 = right_sided_derivatives(ahead, y0, h)
    assert np.all(np.abs(first - d1) <= 1e-4 * (np.abs(first) + 1e-6) + 1e-9 * np.abs(second)), (first, d1)
    assert np.all(np.abs(second - d2) <= 2e-2 * (np.abs(second) + 1e-3)), (second, d2)
    # v2 is the top mount's velocity: its rate is the ramp's.
    assert first[names.index("v2")] == pytest.approx(2.0, rel=1e-12)


@pytest.mark.parametrize("road", [{"roadSource": 1}, {"roadSource": 3}, {"roadSource": 2, "road.seed": 2}],
                         ids=["zg", "road.velocity", "generated"])
def test_a_corner_under_an_external_body_starts_at_rest_where_the_body_is(make_instance, road):
    """With body.source = 2 the top mount starts at 0, where the body FMU's static equilibrium
    is, and the wheel at rest where the spring and the tire balance on the road's first height,
    ks z1 = kw (zg(0) - z1), on every road source, in Co-Simulation and Model Exchange, and again
    after fmi2Reset. The strut force at t = 0 is the one that holds the wheel, ks z1; held on a
    held road the corner stays there."""
    from model_exchange import ModelExchange

    from conftest import FMU_PATH

    p = NONDEFAULT
    values = {**p, **road, "body.source": 2, "zg": 0.012}
    fmu = make_instance(values)

    def expect_rest(z_top, z1, force, zg0):
        balanced = p["kw"] * zg0 / (p["ks"] + p["kw"])
        # (A step's exponential leaves the held top mount within rounding of 0.)
        assert abs(z_top) <= 1e-15 and z1 == pytest.approx(balanced, rel=1e-14, abs=0.0), (z_top, z1, balanced)
        assert force == pytest.approx(p["ks"] * balanced, rel=1e-12)

    zg0 = fmu.get("roadDisplacement")
    assert abs(zg0) > 1e-3, zg0
    expect_rest(*fmu.get("strut.topDisplacement", "z1", "strut.force"), zg0)
    if road["roadSource"] != 2:
        fmu.step(0.1)
        expect_rest(*fmu.get("strut.topDisplacement", "z1", "strut.force"), zg0)
    # fmi2Reset starts it anew the same way.
    fmu.reset().initialize(values)
    expect_rest(*fmu.get("strut.topDisplacement", "z1", "strut.force"), zg0)
    # Model Exchange: the same continuous states, and in initialization mode the wheel's
    # sensitivity to the road's first height is the balance's, kw / (ks + kw).
    me = ModelExchange(FMU_PATH)
    me.initialize(values)
    names = ["state.bodyDisplacement", "state.wheelDisplacement", "strut.force"]
    expect_rest(*me.fmu.getReal([me.vr[n] for n in names]), zg0)
    if road["roadSource"] == 1:
        probe = make_instance(initialize=False)
        probe.slave.setupExperiment(startTime=0.0)
        probe.slave.enterInitializationMode()
        probe.set_values(values)
        d = probe.slave.getDirectionalDerivative([probe.vr("z1"), probe.vr("strut.topDisplacement")], [probe.vr("zg")], [1.0])
        assert d == pytest.approx([p["kw"] / (p["ks"] + p["kw"]), 0.0], rel=1e-14, abs=0.0)

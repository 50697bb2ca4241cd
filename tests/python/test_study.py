"""The study outputs through fmpy: running statistics against numpy on the same samples, the
ISO 2631-1 weighting against an independent scipy filter, the analytic stationary RMS against
scipy's Lyapunov solver, and the physical-validity counters."""

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

from reference import wk_transfer_function

G = 9.80665
STATS = [f"stats.{s}.{k}" for s in ("bodyAcceleration", "suspensionDeflection", "tireDynamicLoad") for k in ("mean", "std", "max", "rms")]


def run(fmu, h, n, names):
    rows = [[fmu.get(name) for name in names]]
    for _ in range(n):
        fmu.step(h)
        rows.append([fmu.get(name) for name in names])
    return np.array(rows)


def test_statistics_are_the_papers_statistics_of_the_samples(make_instance):
    names = ["bodyAcceleration", "suspensionDeflection", "tireDynamicLoad"]
    fmu = make_instance()
    series = run(fmu, 0.005, 1000, names)  # 1001 samples: t = 0 .. 5 s
    assert fmu.get("stats.sampleCount") == 1001
    for column, signal in enumerate(names):
        x = series[:, column]
        expected = {
            "mean": np.mean(np.abs(x)),
            "std": np.std(np.abs(x), ddof=1),
            "max": np.max(np.abs(x)),
            "rms": np.sqrt(np.mean(x**2)),
        }
        for key, value in expected.items():
            got = fmu.get(f"stats.{signal}.{key}")
            assert got == pytest.approx(value, rel=1e-12), (signal, key)


def test_statistics_do_not_depend_on_the_communication_step(make_instance):
    def final(h, n):
        fmu = make_instance({"speed": 17.0, "stats.start": 0.5})
        for _ in range(n):
            fmu.step(h)
        return np.array([fmu.get(name) for name in STATS + ["comfort.weightedRms", "comfort.vdv"]]), fmu.get("stats.sampleCount")

    a, na = final(0.005, 600)
    b, nb = final(0.0125, 240)  # the grid falls inside steps
    c, nc = final(0.1, 30)
    assert na == nb == nc == 501
    assert np.max(np.abs(a - b) / np.abs(a)) < 1e-9
    assert np.max(np.abs(a - c) / np.abs(a)) < 1e-9


@pytest.mark.parametrize("road_source", [1, 2])
def test_samples_inside_steps_match_samples_at_step_ends(make_instance, road_source):
    """Steps that do not divide stats.interval read each sample from within the step (one
    propagation per step): the statistics equal those of 1 ms steps, which end on every
    sample. The external road holds zg = 2 cm from t = 0; the generated one crosses cells
    inside steps at 17 m/s."""

    def final(h, n):
        fmu = make_instance({"speed": 17.0, "stats.start": 0.5, "roadSource": road_source})
        if road_source == 1:
            fmu.set(zg=0.02)
        for _ in range(n):
            fmu.step(h)
        names = STATS + ["comfort.weightedRms", "comfort.vdv"]
        return np.array([fmu.get(name) for name in names]), fmu.get("stats.sampleCount")

    aligned, count = final(0.001, 3000)
    assert count == 501
    for h, n in [(0.002, 1500), (0.0015, 2000), (0.0006, 5000)]:
        inside, n_inside = final(h, n)
        assert n_inside == count, h
        assert np.max(np.abs(inside - aligned) / np.abs(aligned)) < 1e-9, h


def test_wk_weighting_agrees_with_scipy(make_instance):
    num, den = wk_transfer_function()
    # The standard's table, as a check of this independent construction.
    for f, table in [(1.0, 0.482), (6.3, 1.054), (31.5, 0.405)]:
        _, response = scipy.signal.freqs(num, den, worN=[2 * np.pi * f])
        assert abs(abs(response[0]) - table) < 0.005
    h = 0.0005
    fmu = make_instance({"stats.interval": h})
    series = run(fmu, h, 20000, ["bodyAcceleration", "comfort.weightedAcceleration"])
    t = np.arange(len(series)) * h
    _, weighted, _ = scipy.signal.lsim((num, den), series[:, 0], t)
    # lsim interpolates the input linearly between samples: agreement to its accuracy.
    error = np.abs(weighted - series[:, 1])
    assert np.max(error[2000:]) < 2e-3 * np.max(np.abs(weighted))
    aw = np.sqrt(np.mean(series[:, 1] ** 2))
    assert fmu.get("comfort.weightedRms") == pytest.approx(aw, rel=1e-12)
    vdv = (np.sum(series[:, 1] ** 4) * h) ** 0.25
    assert fmu.get("comfort.vdv") == pytest.approx(vdv, rel=1e-12)
    limits = [0.315, 0.63, 1.0, 1.6, 2.5]
    assert fmu.get("comfort.class") == 1 + sum(fmu.get("comfort.weightedRms") >= x for x in limits)


def analytic_by_scipy(params, gq, n0, n1, speed):
    """Stationary RMS two independent ways: scipy's Lyapunov solver for the suspension and road
    (5 states), and the frequency-domain integral (1/π) ∫ |Wk H_a|² q dω for the weighted
    acceleration."""
    import scipy.integrate

    m1, m2, kw, ks, c = (params[k] for k in ("m1", "m2", "kw", "ks", "c"))
    a = np.array(
        [
            [-c / m2, -ks / m2, c / m2, ks / m2, 0],
            [1, 0, 0, 0, 0],
            [c / m1, ks / m1, -c / m1, -(ks + kw) / m1, kw / m1],
            [0, 0, 1, 0, 0],
            [0, 0, 0, 0, -2 * np.pi * n1 * speed],
        ]
    )
    intensity = 0.5 * (2 * np.pi * n0) ** 2 * gq * speed
    q = np.zeros((5, 5))
    q[4, 4] = intensity
    p = scipy.linalg.solve_continuous_lyapunov(a, -q)
    rows = {
        "analytic.bodyAccelerationRms": a[0, :],
        "analytic.suspensionDeflectionRms": np.array([0, 1, 0, -1, 0.0]),
        "analytic.tireDynamicLoadRms": np.array([0, 0, 0, kw, -kw]),
        "analytic.roadRms": np.array([0, 0, 0, 0, 1.0]),
    }
    result = {name: float(np.sqrt(r @ p @ r)) for name, r in rows.items()}
    num, den = wk_transfer_function()
    b = np.zeros(5)
    b[4] = 1.0

    def weighted_power(omega):
        h_a = a[0, :] @ np.linalg.solve(1j * omega * np.eye(5) - a, b)
        wk = np.polyval(num, 1j * omega) / np.polyval(den, 1j * omega)
        return abs(wk * h_a) ** 2 * intensity / np.pi

    edges = np.logspace(-4, 5, 46)
    total = sum(scipy.integrate.quad(weighted_power, lo, hi, epsrel=1e-10, limit=200)[0] for lo, hi in zip(edges[:-1], edges[1:]))
    result["analytic.weightedRms"] = float(np.sqrt(total))
    return result


@pytest.mark.parametrize("speed", [8.33, 20.0, 30.0])
def test_analytic_rms_agrees_with_scipys_lyapunov_solver(make_instance, speed):
    params = {"m1": 32.5, "m2": 435.0, "kw": 192000.0, "ks": 21000.0, "c": 1900.0}
    fmu = make_instance({**params, "speed": speed, "road.class": 3})
    expected = analytic_by_scipy(params, 256e-6, 0.1, 0.01, speed)
    for name, value in expected.items():
        assert fmu.get(name) == pytest.approx(value, rel=1e-9), name


def test_analytic_rms_follows_speed_and_is_zero_standing(make_instance):
    fmu = make_instance()
    assert fmu.get("analytic.bodyAccelerationRms") == pytest.approx(0.5635, abs=1e-4)
    assert fmu.get("analytic.tireDynamicLoadRms") == pytest.approx(354.8, abs=0.1)
    fmu.set(speed=0.0)
    assert fmu.get("analytic.bodyAccelerationRms") == 0.0
    fmu.set(speed=10.0)
    assert 0 < fmu.get("analytic.bodyAccelerationRms") < 0.5635


def test_static_load_and_lift_off_and_travel_limit(make_instance):
    fmu = make_instance({"m1": 30.0, "m2": 400.0})
    assert fmu.get("tire.staticLoad") == pytest.approx(430.0 * G, rel=1e-15)
    # A class H road at 30 m/s lifts the tire and bottoms a 5 mm travel: with the default corner
    # (the unilateral tire, both stops) every flight and engagement is an event the model handles,
    # logged under logEvents, and every step returns fmi2OK.
    def rough_run(values):
        rough = make_instance({"road.class": 8, "speed": 30.0, "suspension.travelLimit": 0.005, **values},
                              logging_on=True)
        statuses = []
        for _ in range(400):
            statuses.append(rough.slave.fmi2DoStep(rough.slave.component, rough.time, 0.005, 1))
            rough.time += 0.005
        assert rough.get("tire.liftOffCount") > 0 and rough.get("suspension.limitHits") > 0
        return rough, statuses

    rough, statuses = rough_run({})
    events = [m for s, c, m in rough.messages if c == "logEvents"]
    assert sum("tire left the road" in m for m in events) == rough.get("tire.liftOffCount")
    assert sum("stop engaged" in m for m in events) == rough.get("suspension.limitHits")
    assert set(statuses) == {0} and not [m for s, c, m in rough.messages if s == 1]
    # The paper's linear tire with no stops leaves what the model promises: warnings, logged with
    # status fmi2Warning under logStatusWarning, one an episode; the steps return fmi2OK unless
    # returnWarnings asks for fmi2Warning.
    linear = {"tire.contact": 2, "bumpStop.stiffness": 0.0, "reboundStop.stiffness": 0.0}
    for returned in (False, True):
        rough, statuses = rough_run({**linear, "returnWarnings": returned})
        warnings = [m for s, c, m in rough.messages if s == 1 and c == "logStatusWarning"]
        assert sum("would pull the wheel down" in m for m in warnings) == rough.get("tire.liftOffCount")
        assert sum("past -suspension.travelLimit" in m or "past suspension.reboundLimit" in m
                   for m in warnings) == rough.get("suspension.limitHits")
        assert set(statuses) == ({0, 1} if returned else {0}), statuses
    # The smooth class A road at 10 m/s does neither.
    calm = make_instance({"road.class": 1, "speed": 10.0})
    for _ in range(400):
        calm.step(0.005)
    assert calm.get("tire.liftOffCount") == 0 and calm.get("suspension.limitHits") == 0


@pytest.mark.parametrize("stats_start", [0.0, 0.50123])
def test_one_long_step_equals_steps_of_the_sampling_interval(make_instance, stats_start):
    """A 30 s run in one fmi2DoStep (what ./scripts/sweep does) samples the same statistics as
    6000 steps of 5 ms, with the grid on the step ends (stats.start 0) or inside the pieces
    it is taken in (stats.start off the grid)."""

    def final(h, n):
        fmu = make_instance({"speed": 17.0, "stats.start": stats_start})
        for _ in range(n):
            fmu.step(h)
        names = STATS + ["comfort.weightedRms", "comfort.vdv"]
        return np.array([fmu.get(name) for name in names]), fmu.get("stats.sampleCount")

    stepped, count = final(0.005, 6000)
    one_step, one_count = final(30.0, 1)
    assert one_count == count == int(np.floor((30.0 - stats_start) / 0.005 + 1e-9)) + 1
    assert np.max(np.abs(one_step - stepped) / np.abs(stepped)) < 1e-9

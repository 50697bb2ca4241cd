"""The unilateral tire (tire.contact = 1, the default): the road pushes the tire and never
pulls it. Against an independent event-locating integrator (scipy's DOP853 at rtol 1e-13, the
corner's equations written out below, each lift-off, landing and change of stroke an event of
solve_ivp): a wheel dropped from a step down in the road, a bump that throws the wheel, and the
generated class E and H roads for 10 s (their noise read from the FMU's own state derivatives,
the corner integrated here). Bit for bit the linear tire where no lift-off occurs; the same at
any step sizes; saved and restored in flight; Model Exchange (CVode with the tire's force as its
fourth event indicator) as Co-Simulation."""

import re

import fmpy
import numpy as np
import pytest

from conftest import FMU_PATH, assert_restored_run_repeats, refusal_in_initialization
from corner import STATIC_LOAD, Corner, event_located, flight_time, held
from reference import LINEAR_CORNER

STATES = ["v2", "z2", "v1", "z1"]


def co_simulated(make_instance, values, times, zg_of=None, names=STATES):
    fmu = make_instance({**values}, logging_on=True)
    rows = [fmu.get_values(names)]
    for t0, t1 in zip(times[:-1], times[1:]):
        if zg_of is not None:
            fmu.set_values({"zg": zg_of(t0)})
        fmu.step(t1 - t0)
        rows.append(fmu.get_values(names))
    assert not fmu.errors(), fmu.errors()
    return np.array(rows), fmu


def test_a_wheel_dropped_from_a_step_down_flies_and_lands_where_an_event_locating_integrator_says(make_instance):
    """The road drops 5 cm at 0.1 s (kw times it is twice the static load): the wheel flies
    from 0.1 s exactly, lands inside a step, bounces. States within 5e-13 of scale of scipy's
    (measured 4.4e-14), the flights counted and their time within 1e-15 s (2.8e-17 s)."""
    h, duration = 0.001, 0.6
    times = np.arange(int(round(duration / h)) + 1) * h
    zg_of = lambda t: 0.0 if t < 0.1 - 1e-12 else -0.05  # noqa: E731
    reference, events = event_located(Corner(), times, held(zg_of), np.zeros(4))
    lift_offs = [t for t, what in events if what == "lift-off"]
    landings = [t for t, what in events if what == "landing"]
    assert lift_offs[0] == pytest.approx(0.1, abs=1e-15) and len(landings) >= 1, events
    assert all(abs(t / h - round(t / h)) > 1e-3 for t in landings), "landings fall inside steps"
    ours, fmu = co_simulated(make_instance, {"roadSource": 1}, times, zg_of,
                             STATES + ["tire.liftOffCount", "tire.flightTime", "tireDynamicLoad"])
    scale = np.max(np.abs(reference), axis=0)
    errors = np.max(np.abs(ours[:, :4] - reference), axis=0) / scale
    flown = flight_time(events, duration)
    print(f"step down: {len(lift_offs)} flights, {flown * 1e3:.3f} ms in flight, errors {dict(zip(STATES, errors))}, "
          f"flight time error {abs(ours[-1, 5] - flown):.2e} s")
    assert np.all(errors < 5e-13), errors  # measured 4.4e-14
    assert ours[-1, 4] == len(lift_offs)
    assert abs(ours[-1, 5] - flown) < 1e-15  # measured 2.8e-17 s
    # In flight the tire's load is the static load (the road's force is 0).
    first_flight_steps = [k for k, t in enumerate(times) if lift_offs[0] < t < landings[0]]
    assert np.all(ours[first_flight_steps, 6] == STATIC_LOAD)
    # Each lift-off and landing is an event the model handles, logged under logEvents at its
    # located time (not a warning).
    left = [m for s, c, m in fmu.messages if c == "logEvents" and "left the road" in m]
    landed = [m for s, c, m in fmu.messages if c == "logEvents" and "landed" in m]
    assert len(left) == len(lift_offs) and len(landed) == len(landings), (left, landed)
    logged = [float(re.match(r"at t = (\S+) s", m).group(1)) for m in left]
    assert np.allclose(logged, lift_offs, rtol=0, atol=1e-12), (logged, lift_offs)
    assert not [m for s, c, m in fmu.messages if s == 1], fmu.messages
    # The paper's linear tire pulls the wheel down with the road instead.
    linear, _ = co_simulated(make_instance, {"roadSource": 1, "tire.contact": 2}, times, zg_of)
    assert np.max(np.abs(linear - reference) / scale) > 1e-2


BUMP = {"road.class": 9, "road.GqCustom": 0.0, "bump.height": 0.08, "bump.start": 4.0, "bump.length": 1.0}


def bump_pieces(speed):
    """The raised-cosine bump alone (no noise) under a wheel at `speed`, in pieces split at its
    edges."""
    height, start, length = BUMP["bump.height"], BUMP["bump.start"], BUMP["bump.length"]
    begin, end = start / speed, (start + length) / speed
    omega = 2 * np.pi * speed / length
    on = (lambda t: 0.5 * height * (1 - np.cos(omega * (t - begin))),
          lambda t: 0.5 * height * omega * np.sin(omega * (t - begin)))
    off = (lambda t: 0.0, lambda t: 0.0)

    def pieces(t0, t1):
        edges = [t0] + [e for e in (begin, end) if t0 < e < t1] + [t1]
        return [(a, b, *(on if begin <= 0.5 * (a + b) < end else off)) for a, b in zip(edges[:-1], edges[1:])]

    return pieces


@pytest.mark.parametrize("factors", [(1.0, 1.0), (0.4, 2.5)], ids=["symmetric", "asymmetric"])
def test_a_bump_throws_the_wheel_as_an_event_locating_integrator_says(make_instance, factors):
    """An 8 cm raised-cosine bump 1 m long at 20 m/s throws the wheel off its far side; with
    the asymmetric damper the strokes change in flight too. Uneven steps (0.3 to 7 ms): states
    within 5e-13 of scale of scipy's, the time in flight within 1e-13 s."""
    speed = 20.0
    rng = np.random.default_rng(5)
    steps = np.concatenate([rng.dirichlet(np.ones(int(rng.integers(1, 8)))) * 0.02 for _ in range(20)])
    times = np.concatenate([[0.0], np.cumsum(steps)])
    corner = Corner(*factors)
    reference, events = event_located(corner, times, bump_pieces(speed), np.zeros(4))
    lift_offs = [t for t, what in events if what == "lift-off"]
    assert len(lift_offs) >= 1, events
    values = {**BUMP, "speed": speed, "c.compressionFactor": factors[0], "c.reboundFactor": factors[1]}
    ours, _ = co_simulated(make_instance, values, times, None, STATES + ["tire.liftOffCount", "tire.flightTime"])
    scale = np.max(np.abs(reference), axis=0)
    errors = np.max(np.abs(ours[:, :4] - reference), axis=0) / scale
    flown = flight_time(events, times[-1])
    print(f"bump, factors {factors}: {len(events)} events, {len(lift_offs)} flights of {flown * 1e3:.3f} ms in all, "
          f"errors {dict(zip(STATES, errors))}, flight time error {abs(ours[-1, 5] - flown):.2e} s")
    assert np.all(errors < 5e-13), errors  # measured 6.6e-14 and 2.7e-14
    assert ours[-1, 4] == len(lift_offs)
    assert abs(ours[-1, 5] - flown) < 1e-13  # measured 6.8e-15 and 1.0e-14 s


def noise_cells(make_instance, values, cells, speed):
    """The generated road's forcing per noise cell, read from a probe instance of the FMU: at
    each cell's middle, der(zn) = speed (q_k - a zn) with a = 2 pi road.n1 (the road does not
    depend on the corner). Returns zn at the start, a and the q_k."""
    probe = make_instance({**values, "tire.contact": 2}, name="road probe")
    cell_s = 0.1 / speed
    start_noise = probe.get_values(["state.roadNoise"])[0]
    decay = 2 * np.pi * 0.01
    forcing = []
    for _ in range(cells):
        probe.step(0.5 * cell_s)
        noise, rate = probe.get_values(["state.roadNoise", "der(state.roadNoise)"])
        forcing.append(rate / speed + decay * noise)
        probe.step(0.5 * cell_s)
    return start_noise, decay, np.array(forcing)


def generated_pieces(start_noise, decay, forcing, speed):
    """Pieces of the generated road, one per noise cell: within cell k the noise relaxes
    exponentially to q_k / a (solved here in closed form from its start)."""
    cell_s = 0.1 / speed
    starts = [start_noise]
    for q in forcing:
        starts.append(q / decay + (starts[-1] - q / decay) * np.exp(-decay * speed * cell_s))

    def road(k):
        t0, z0, q = k * cell_s, starts[k], forcing[k]
        zg = lambda t: q / decay + (z0 - q / decay) * np.exp(-decay * speed * (t - t0))  # noqa: E731
        return zg, lambda t: speed * (q - decay * zg(t))

    def pieces(t0, t1):
        first, last = int(np.floor(t0 / cell_s + 1e-9)), int(np.ceil(t1 / cell_s - 1e-9))
        edges = [t0] + [k * cell_s for k in range(first + 1, last)] + [t1]
        return [(a, b, *road(first + j)) for j, (a, b) in enumerate(zip(edges[:-1], edges[1:]))]

    return pieces


@pytest.mark.parametrize("road_class, factors", [(5, (1.0, 1.0)), (8, (0.5, 1.5))], ids=["E", "H asymmetric"])
def test_class_e_and_h_roads_for_10_s_as_an_event_locating_integrator_says(make_instance, road_class, factors):
    """The generated class E and H roads at 20 m/s for 10 s, stepped 10 ms (two noise cells a
    step): the wheel leaves the road again and again; every state within 2e-12 (class E) and
    2e-11 (class H) of scale of scipy's, the flights counted and their time within 5e-12 s."""
    speed, duration, step_s = 20.0, 10.0, 0.01
    values = {"road.class": road_class, "bump.height": 0.0, "speed": speed,
              "c.compressionFactor": factors[0], "c.reboundFactor": factors[1]}
    cells = int(round(duration * speed / 0.1))
    start_noise, decay, forcing = noise_cells(make_instance, values, cells, speed)
    times = np.arange(int(round(duration / step_s)) + 1) * step_s
    x0 = np.array([0.0, start_noise, 0.0, start_noise])
    corner = Corner(*factors)
    reference, events = event_located(corner, times, generated_pieces(start_noise, decay, forcing, speed), x0)
    lift_offs = [t for t, what in events if what == "lift-off"]
    ours, _ = co_simulated(make_instance, values, times, None, STATES + ["tire.liftOffCount", "tire.flightTime"])
    scale = np.max(np.abs(reference), axis=0)
    errors = np.max(np.abs(ours[:, :4] - reference), axis=0) / scale
    flown = flight_time(events, duration)
    print(f"class {'ABCDEFGH'[road_class - 1]}, factors {factors}: {len(lift_offs)} flights of {flown * 1e3:.3f} ms "
          f"in all, {len(events)} events, errors {dict(zip(STATES, errors))}, "
          f"flight time error {abs(ours[-1, 5] - flown):.2e} s")
    assert len(lift_offs) >= 3, events
    # Measured 1.7e-13 on class E and 2.0e-12 on class H (flight time 5.0e-13 s and 6.9e-14 s).
    assert np.all(errors < (2e-12 if road_class == 5 else 2e-11)), errors
    assert ours[-1, 4] == len(lift_offs)
    assert abs(ours[-1, 5] - flown) < 5e-12


OUTPUTS = ["bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "z1", "z2", "v1", "v2", "strut.force",
           "stats.bodyAcceleration.rms", "stats.tireDynamicLoad.max", "comfort.weightedRms", "comfort.vdv",
           "tire.liftOffCount", "tire.flightTime"]


def test_where_nothing_switches_the_corner_is_the_paper_s_linear_corner_bit_for_bit(make_instance):
    """The paper's defaults (class B at 20 m/s, its bump) for 5 s in 5 ms steps: every output
    after every step, statistics included, the same bits with either tire, and with the paper's
    linear corner (the linear tire, no stops: the corner without switches)."""
    unilateral = make_instance({"tire.contact": 1}, name="unilateral")
    linear = make_instance({"tire.contact": 2}, name="linear")
    paper = make_instance(LINEAR_CORNER, name="paper")
    for _ in range(1000):
        expected = np.array(paper.get_values(OUTPUTS)).tobytes()
        assert np.array(unilateral.get_values(OUTPUTS)).tobytes() == expected
        assert np.array(linear.get_values(OUTPUTS)).tobytes() == expected
        for fmu in (unilateral, linear, paper):
            fmu.step(0.005)
    assert unilateral.get_values(["tire.liftOffCount", "suspension.limitHits"]) == [0, 0]


def rough_trace(make_instance, steps, values=None):
    fmu = make_instance({"road.class": 6, "c.compressionFactor": 0.5, "c.reboundFactor": 1.5, **(values or {})})
    rows = {}
    for h in steps:
        fmu.step(h)
        rows[round(fmu.time, 9)] = fmu.get_values(OUTPUTS[2:])
    return rows, fmu


def test_flights_do_not_depend_on_the_step_sizes(make_instance):
    """Class F at 20 m/s for 2 s (dozens of flights and stroke changes, noise cells, samples
    inside steps): 1 ms steps and uneven steps from 0.3 to 7 ms agree at their common times
    within 1e-12 of scale, the flights' count and time included."""
    rng = np.random.default_rng(12)
    uneven = []
    for _ in range(100):
        uneven += list(rng.dirichlet(np.ones(int(rng.integers(1, 8)))) * 0.02)
    even, _ = rough_trace(make_instance, [0.001] * 2000)
    ragged, fmu = rough_trace(make_instance, uneven)
    common = [t for t in ragged if t in even and abs(t * 50 - round(t * 50)) < 1e-6]
    assert len(common) >= 95 and fmu.get_values(["tire.liftOffCount"])[0] >= 10
    a = np.array([even[t] for t in common])
    b = np.array([ragged[t] for t in common])
    scale = np.maximum(np.max(np.abs(a), axis=0), 1e-300)
    assert np.all(np.max(np.abs(a - b), axis=0) <= 1e-12 * scale), np.max(np.abs(a - b), axis=0) / scale
    assert a[-1, -2] == b[-1, -2]


def test_a_state_saved_in_flight_restores_and_continues_bit_for_bit(make_instance):
    fmu = make_instance({"road.class": 6})
    while fmu.get_values(["tireDynamicLoad"])[0] != STATIC_LOAD:
        fmu.step(0.005)
        assert fmu.time < 10.0, "no flight in 10 s of class F"
    assert_restored_run_repeats(make_instance, fmu, {"road.class": 6}, 200, 0.005, OUTPUTS)


def test_model_exchange_leaves_and_meets_the_road_at_its_fourth_event_indicator_as_co_simulation_does():
    """fmpy's CVode (rtol 1e-10) on class E at 20 m/s for 3 s, the linear tire's force as the
    fourth event indicator: the same flights, the states within 6e-9 of scale of the exact
    Co-Simulation step (6.1e-10 measured)."""
    values = {"road.class": 5, "c.compressionFactor": 0.5, "c.reboundFactor": 1.5}
    names = ["z1", "z2", "suspensionDeflection", "tire.liftOffCount", "tire.flightTime"]
    common = dict(start_values=values, output=names, stop_time=3.0, output_interval=0.005)
    exact = fmpy.simulate_fmu(str(FMU_PATH), fmi_type="CoSimulation", **common)
    integrated = fmpy.simulate_fmu(str(FMU_PATH), fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                                   **common)
    assert exact["tire.liftOffCount"][-1] >= 5
    assert integrated["tire.liftOffCount"][-1] == exact["tire.liftOffCount"][-1]
    assert abs(integrated["tire.flightTime"][-1] - exact["tire.flightTime"][-1]) < 1e-6
    for name in names[:3]:
        theirs = np.interp(exact["time"], integrated["time"], integrated[name])
        error = np.max(np.abs(theirs - exact[name])) / np.max(np.abs(exact[name]))
        print(f"{name}: ME against CS {error:.2e} of scale")
        assert error < 6e-9, name


@pytest.mark.parametrize("value", [0, 3])
def test_an_unknown_tire_contact_is_refused_by_name(make_instance, value):
    message = refusal_in_initialization(make_instance, "tire.contact", value)
    assert f"tire.contact = {value}" in message, message

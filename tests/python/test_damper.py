"""The asymmetric damper (c.compressionFactor, c.reboundFactor): against an independent
event-locating integrator (scipy's DOP853 with the stroke changes as events, rtol 1e-13), bit
for bit the linear damper where both factors are equal, the same at any step sizes, saved and
restored mid-stroke, in Model Exchange (CVode with the deflection rate as an event indicator)
as in Co-Simulation, and refused by name where a factor is out of range."""

import fmpy
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from conftest import FMU_PATH, PAPER, assert_restored_run_repeats, refusal_in_initialization
from reference import quarter_car_matrix

STATES = ["v2", "z2", "v1", "z1"]
COMPRESSION, REBOUND = 0.4, 2.5


def rates(x, zg, c):
    """The quarter car's equations (tests/python/reference.py's `A`, `zg` through `kw / m1`)
    with the damper coefficient c."""
    road = np.array([0.0, 0.0, PAPER["kw"] / PAPER["m1"] * zg, 0.0])
    return quarter_car_matrix({**PAPER, "c": c}) @ x + road


def event_located_reference(times, zg_of, compression, rebound):
    """The states at `times` with zg held from each time to the next, integrated by scipy's
    DOP853 (rtol 1e-13) in one stroke at a time: compression (c times `compression`) while
    z2' - z1' < 0, rebound while > 0, each change an event of solve_ivp. Returns the states and
    the event times."""
    x = np.zeros(4)
    out, changes = [x.copy()], []
    stroke = 1.0
    for t0, t1 in zip(times[:-1], times[1:]):
        zg, t = zg_of(t0), t0
        while True:
            if x[0] - x[2] == 0.0:
                # At rest: the stroke the state is about to move in.
                acceleration = rates(x, zg, PAPER["c"])
                lead = acceleration[0] - acceleration[2]
                stroke = -1.0 if lead < 0 else 1.0 if lead > 0 else stroke
            c = PAPER["c"] * (rebound if stroke > 0 else compression)

            def change(t, x, s=stroke):
                return s * (x[0] - x[2])

            change.terminal, change.direction = True, -1
            resting = not x.any() and zg == 0.0
            solution = solve_ivp(lambda t, x: rates(x, zg, c), (t, t1), x, method="DOP853", rtol=1e-13,
                                 atol=1e-16, events=None if resting else change)
            x, t = solution.y[:, -1].copy(), solution.t[-1]
            if solution.status == 1 and t < t1:
                changes.append(t)
                stroke = -stroke
                continue
            break
        out.append(x.copy())
    return np.array(out), changes


def held_random_road(seed, duration, hold=0.02):
    rng = np.random.default_rng(seed)
    table = rng.uniform(-0.01, 0.01, int(duration / hold) + 2)
    table[0] = 0.0
    return lambda t: table[int(np.floor(t / hold + 1e-9))]


def co_simulated(make_instance, values, zg_of, times, names=STATES):
    fmu = make_instance({"roadSource": 1, **values})
    rows = [fmu.get_reals(names)]
    for t0, t1 in zip(times[:-1], times[1:]):
        fmu.set_values({"zg": zg_of(t0)})
        fmu.step(t1 - t0)
        rows.append(fmu.get_reals(names))
    assert not fmu.errors(), fmu.errors()
    return np.array(rows)


@pytest.mark.parametrize("h, hold, duration, compression, rebound", [(0.001, 0.02, 1.0, COMPRESSION, REBOUND), (0.05, 0.05, 2.0, 0.2, 3.0)])
def test_an_asymmetric_damper_follows_an_event_locating_integrator(make_instance, h, hold, duration, compression, rebound):
    """A held random road (±1 cm every `hold`) at steps of `h`: every stroke change is located
    inside its step, and the states agree with scipy's within 5e-13 of scale at 1 ms steps and
    1.5e-12 at 50 ms (measured 5.4e-14 and 1.3e-13). At 50 ms a step holds two changes, a change and a change back
    that both ends of the step are blind to. The same FMU with the linear damper is far from
    that reference."""
    zg_of = held_random_road(7, duration, hold)
    times = np.arange(int(round(duration / h)) + 1) * h
    reference, changes = event_located_reference(times, zg_of, compression, rebound)
    assert len(changes) >= 15, changes
    # Most changes fall inside a step, not on its ends.
    assert sum(1 for t in changes if abs(t / h - round(t / h)) > 1e-3) >= len(changes) - 1
    if h > 0.01:
        assert np.bincount((np.array(changes) / h).astype(int)).max() >= 2
    factors = {"c.compressionFactor": compression, "c.reboundFactor": rebound}
    ours = co_simulated(make_instance, factors, zg_of, times)
    scale = np.max(np.abs(reference), axis=0)
    errors = np.max(np.abs(ours - reference), axis=0) / scale
    print(f"asymmetric damper against scipy with events, {len(changes)} changes at {h} s steps: {dict(zip(STATES, errors))}")
    # Measured 5.4e-14 at 1 ms steps, 1.3e-13 at 50 ms (two changes inside some steps).
    assert np.all(errors < (5e-13 if h <= 0.001 else 1.5e-12)), errors
    linear = co_simulated(make_instance, {}, zg_of, times)
    assert np.max(np.abs(linear - reference) / scale) > 1e-2


def test_equal_factors_are_the_linear_damper_bit_for_bit(make_instance):
    """c.compressionFactor = c.reboundFactor = 2 is c doubled (2 c is exact in floating point):
    every output after every step on the default generated road, statistics included, the same
    bits."""
    names = ["bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "z1", "z2", "v1", "v2", "strut.force",
             "stats.bodyAcceleration.rms", "comfort.weightedRms", "comfort.vdv"]
    factored = make_instance({"c.compressionFactor": 2.0, "c.reboundFactor": 2.0})
    doubled = make_instance({"c": 2 * PAPER["c"]})
    for _ in range(400):
        factored.step(0.005)
        doubled.step(0.005)
        assert np.array(factored.get_reals(names)).tobytes() == np.array(doubled.get_reals(names)).tobytes()


def generated_trace(make_instance, steps, values):
    fmu = make_instance({"road.class": 5, "c.compressionFactor": COMPRESSION, "c.reboundFactor": REBOUND, **values})
    rows = {}
    for h in steps:
        fmu.step(h)
        rows[round(fmu.time, 9)] = fmu.get_reals(STATES + ["stats.bodyAcceleration.rms", "stats.suspensionDeflection.max"])
    return rows, fmu


def test_stroke_changes_do_not_depend_on_the_step_sizes(make_instance):
    """Class E at 20 m/s for 1 s (noise cells, the bump, samples inside steps, dozens of stroke
    changes): 1 ms steps and uneven steps from 0.3 to 7 ms agree at their common times within
    1e-12 of scale, statistics included."""
    rng = np.random.default_rng(11)
    uneven = []
    for _ in range(50):
        pieces = rng.dirichlet(np.ones(int(rng.integers(1, 8)))) * 0.02
        uneven += list(pieces)
    even, _ = generated_trace(make_instance, [0.001] * 1000, {})
    ragged, _ = generated_trace(make_instance, uneven, {})
    common = [t for t in ragged if t in even and abs(t * 50 - round(t * 50)) < 1e-6]
    assert len(common) >= 45
    a = np.array([even[t] for t in common])
    b = np.array([ragged[t] for t in common])
    scale = np.max(np.abs(a), axis=0)
    assert np.all(np.max(np.abs(a - b), axis=0) <= 1e-12 * scale), np.max(np.abs(a - b), axis=0) / scale


def test_a_state_saved_in_compression_restores_and_continues_bit_for_bit(make_instance):
    values = {"road.class": 5, "c.compressionFactor": COMPRESSION, "c.reboundFactor": REBOUND}
    fmu = make_instance(values)
    while True:
        fmu.step(0.005)
        v2, _, v1, _ = fmu.get_reals(STATES)
        if v2 - v1 < -1e-3 and fmu.time > 0.2:
            break
    assert_restored_run_repeats(make_instance, fmu, values, 100, 0.005, STATES)


def test_model_exchange_changes_stroke_at_its_event_indicator_as_co_simulation_does():
    """fmpy's CVode (rtol 1e-10) on class E at 20 m/s for 2 s, the deflection rate as the
    third event indicator: within 1e-8 of scale of the exact Co-Simulation step (1.0e-9
    measured)."""
    values = {"road.class": 5, "c.compressionFactor": COMPRESSION, "c.reboundFactor": REBOUND}
    names = ["z2", "suspensionDeflection", "tireDynamicLoad"]
    common = dict(start_values=values, output=names, stop_time=2.0, output_interval=0.005)
    exact = fmpy.simulate_fmu(str(FMU_PATH), fmi_type="CoSimulation", **common)
    integrated = fmpy.simulate_fmu(str(FMU_PATH), fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10, **common)
    for name in names:
        theirs = np.interp(exact["time"], integrated["time"], integrated[name])
        error = np.max(np.abs(theirs - exact[name])) / np.max(np.abs(exact[name]))
        print(f"{name}: ME against CS {error:.2e} of scale")
        assert error < 1e-8, name


@pytest.mark.parametrize("name, value, words", [
    ("c.compressionFactor", -0.5, "must be at least 0"),
    ("c.reboundFactor", float("nan"), "must be a finite number"),
    ("c.reboundFactor", 1e4, "c times it must be at most 10000000"),
])
def test_a_factor_out_of_range_is_refused_by_name(make_instance, name, value, words):
    message = refusal_in_initialization(make_instance, name, value)
    assert name in message and words in message, message

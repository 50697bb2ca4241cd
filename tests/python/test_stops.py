"""The bump and rebound stops (bumpStop.stiffness, reboundStop.stiffness beyond
suspension.travelLimit and suspension.reboundLimit): against the independent event-locating
integrator of corner.py, a large actuator force drives the suspension into both stops and lifts
the wheel off the road; the engagements are counted, the outputs carry the stops' force; with
both stiffnesses 0 the suspension travels on as the paper's linear corner; Model Exchange
(the stops' clearances its fifth and sixth event indicators) as Co-Simulation; bad values
refused by name."""

import fmpy
import numpy as np
import pytest

from conftest import FMU_PATH, PAPER, assert_restored_run_repeats, refusal_in_initialization
from corner import Corner, event_located, held
from reference import LINEAR_CORNER

STATES = ["v2", "z2", "v1", "z1"]
OUTPUTS = ["suspensionDeflection", "strut.force", "bodyAcceleration", "tireDynamicLoad"]


def actuator_program(t):
    """Pushes the body up hard (rebound stop), then pulls it down (bump stop, the wheel
    lifted off the road by the strut), then lets go."""
    return 9000.0 if t < 0.35 else -9000.0 if t < 0.8 else 0.0


def driven(make_instance, values, times):
    fmu = make_instance({"roadSource": 1, **values}, logging_on=True)
    rows = [fmu.get_values(STATES + OUTPUTS)]
    for t0, t1 in zip(times[:-1], times[1:]):
        fmu.set_values({"actuator.force": actuator_program(t0)})
        fmu.step(t1 - t0)
        rows.append(fmu.get_values(STATES + OUTPUTS))
    assert not fmu.errors(), fmu.errors()
    return np.array(rows), fmu


@pytest.mark.parametrize("stops", [{}, {"bumpStop.stiffness": 5e5, "reboundStop.stiffness": 8e4,
                                        "suspension.travelLimit": 0.05, "suspension.reboundLimit": 0.11}],
                         ids=["defaults", "unequal"])
def test_a_large_actuator_force_drives_the_suspension_into_its_stops_as_an_event_locating_integrator_says(
        make_instance, stops):
    """Uneven steps (0.3 to 7 ms) over 1.6 s: every state within 1e-12 of scale of scipy's, the
    engagements counted, the strut's force the spring's, the damper's, the stop's and the
    actuator's."""
    rng = np.random.default_rng(8)
    steps = np.concatenate([rng.dirichlet(np.ones(int(rng.integers(1, 8)))) * 0.02 for _ in range(80)])
    times = np.concatenate([[0.0], np.cumsum(steps)])
    corner = Corner(stops=stops)
    reference, events = event_located(corner, times, held(lambda t: 0.0), np.zeros(4), actuator_program)
    kinds = {what for _, what in events}
    assert {"rebound stop", "bump stop", "lift-off"} <= kinds, events
    ours, fmu = driven(make_instance, stops, times)
    scale = np.max(np.abs(reference), axis=0)
    errors = np.max(np.abs(ours[:, :4] - reference), axis=0) / scale
    engagements = sum(what in ("bump stop", "rebound stop") for _, what in events)
    print(f"stops {stops}: {len(events)} events ({engagements} engagements), errors {dict(zip(STATES, errors))}")
    assert np.all(errors < 1e-12), errors  # measured 2.3e-14 and 1.0e-13
    assert fmu.get_values(["suspension.limitHits"])[0] == engagements
    # Each engagement is an event the model handles: logged under logEvents with status
    # fmi2OK, none a warning.
    engaged = [m for s, c, m in fmu.messages if c == "logEvents" and "stop engaged" in m]
    assert len(engaged) == engagements, [m for _, _, m in fmu.messages]
    assert all(s == 0 for s, c, _ in fmu.messages if c == "logEvents")
    assert not [m for s, c, m in fmu.messages if s == 1], fmu.messages
    # Beyond its clearance each stop pushes back: the deflection stays within a few cm of it.
    deflection = ours[:, 4]
    travel = {**{"suspension.travelLimit": 0.08, "suspension.reboundLimit": 0.08}, **stops}
    assert deflection.max() > travel["suspension.reboundLimit"] and deflection.min() < -travel["suspension.travelLimit"]
    # The strut's force (body.source = 1) is m2 times the body's acceleration, stops included.
    assert np.allclose(ours[:, 5], PAPER["m2"] * ours[:, 6], rtol=1e-12, atol=1e-6)


def test_an_external_body_lifting_the_top_mount_engages_the_rebound_stop_and_lifts_the_wheel(make_instance):
    """body.source = 2: the top mount rises at 0.5 m/s for 0.4 s (a body thrown up), then stops,
    then comes down: the rebound stop engages, pulls the wheel off the road, lets it land; the
    states within 1e-11 of scale of scipy's, the strut's force the spring's, the damper's and
    the stop's on the states the FMU reports."""
    top_velocity = lambda t: 0.5 if t < 0.4 else 0.0 if t < 0.7 else -0.5 if t < 1.0 else 0.0  # noqa: E731
    times = np.arange(601) * 0.002
    corner = Corner(external_body=True)
    reference, events = event_located(corner, times, held(lambda t: 0.0), np.zeros(4), top_velocity=top_velocity)
    kinds = {what for _, what in events}
    assert {"rebound stop", "lift-off", "landing"} <= kinds, events
    fmu = make_instance({"roadSource": 1, "body.source": 2}, logging_on=True)
    rows = [fmu.get_values(STATES + ["strut.force", "suspension.limitHits", "tire.liftOffCount"])]
    for t0, t1 in zip(times[:-1], times[1:]):
        fmu.set_values({"strut.topVelocity": top_velocity(t0)})
        fmu.step(t1 - t0)
        rows.append(fmu.get_values(STATES + ["strut.force", "suspension.limitHits", "tire.liftOffCount"]))
    ours = np.array(rows)
    # v2 after a step is the input set for the next: compare displacements and the wheel.
    scale = np.max(np.abs(reference), axis=0)
    errors = np.max(np.abs(ours[:, 1:4] - reference[:, 1:4]), axis=0) / scale[1:4]
    print(f"external body: {len(events)} events, errors {dict(zip(STATES[1:], errors))}")
    assert np.all(errors < 1e-11), errors  # measured 1.0e-12
    assert ours[-1, 5] == sum(what in ("bump stop", "rebound stop") for _, what in events)
    assert ours[-1, 6] == sum(what == "lift-off" for _, what in events)
    # strut.force from the reported states (the top mount's velocity as set for the step).
    d = ours[:, 1] - ours[:, 3]
    beyond = np.maximum(d - 0.08, 0.0) - np.maximum(-d - 0.08, 0.0)
    expected = -PAPER["c"] * (ours[:, 0] - ours[:, 2]) - PAPER["ks"] * d - 2e5 * beyond
    assert np.allclose(ours[:, 4], expected, rtol=1e-12, atol=1e-6)


def test_without_stops_the_suspension_travels_on_and_limit_hits_are_counted_at_samples(make_instance):
    """bumpStop.stiffness = reboundStop.stiffness = 0 is the paper's linear corner (with the
    linear tire, exactly the linear system): the deflection runs far past the limits, which
    suspension.limitHits counts as episodes at the statistics samples."""
    times = np.arange(321) * 0.005
    none = LINEAR_CORNER
    corner = Corner(unilateral=False, stops=none)
    reference, events = event_located(corner, times, held(lambda t: 0.0), np.zeros(4), actuator_program)
    assert events == []
    ours, fmu = driven(make_instance, none, times)
    scale = np.max(np.abs(reference), axis=0)
    assert np.all(np.max(np.abs(ours[:, :4] - reference), axis=0) / scale < 5e-13)  # measured 1.4e-14
    deflection = ours[:, 4]
    assert deflection.max() > 0.3 and deflection.min() < -0.3
    beyond = np.where(deflection > 0.08, 1, np.where(deflection < -0.08, -1, 0))
    episodes = sum(1 for a, b in zip(beyond[:-1], beyond[1:]) if b != 0 and a == 0)
    assert fmu.get_values(["suspension.limitHits"])[0] == episodes
    # Each episode is a warning (the strut travels past what it allows), logged with status
    # fmi2Warning under logStatusWarning at its sample.
    warned = [m for s, c, m in fmu.messages if s == 1 and c == "logStatusWarning" and "travels on unchecked" in m]
    assert len(warned) == episodes, warned


def test_model_exchange_engages_the_stops_at_their_event_indicators_as_co_simulation_does():
    """fmpy's CVode (rtol 1e-10) on class H at 20 m/s for 5 s (the stops and the tire's
    flights): the same engagements and flights, the states within 1e-6 of their scale."""
    values = {"road.class": 8}
    names = ["z1", "z2", "suspensionDeflection", "suspension.limitHits", "tire.liftOffCount"]
    common = dict(start_values=values, output=names, stop_time=5.0, output_interval=0.005)
    exact = fmpy.simulate_fmu(str(FMU_PATH), fmi_type="CoSimulation", **common)
    integrated = fmpy.simulate_fmu(str(FMU_PATH), fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                                   **common)
    print(f"class H, 5 s: {exact['suspension.limitHits'][-1]} stop engagements, {exact['tire.liftOffCount'][-1]} flights")
    assert exact["suspension.limitHits"][-1] >= 3
    assert integrated["suspension.limitHits"][-1] == exact["suspension.limitHits"][-1]
    assert integrated["tire.liftOffCount"][-1] == exact["tire.liftOffCount"][-1]
    # CVode's tolerance is on the states: every error is measured on the displacements' scale
    # (the deflection, a difference of two, is a sixth of it).
    scale = np.max(np.abs(exact["z2"]))
    for name in names[:3]:
        theirs = np.interp(exact["time"], integrated["time"], integrated[name])
        error = np.max(np.abs(theirs - exact[name])) / scale
        print(f"{name}: ME against CS {error:.2e} of the displacements' scale")
        assert error < 1e-6, name


@pytest.mark.parametrize("name, value, words", [
    ("bumpStop.stiffness", -1.0, "must be at least 0"),
    ("reboundStop.stiffness", float("nan"), "must be a finite number"),
    ("suspension.reboundLimit", 11.0, "must be from 0 to 10"),
    ("suspension.travelLimit", -0.01, "must be at least 0"),
])
def test_a_bad_stop_value_is_refused_by_name(make_instance, name, value, words):
    message = refusal_in_initialization(make_instance, name, value)
    assert name in message and words in message, message


def test_a_state_saved_on_a_stop_restores_and_continues_bit_for_bit(make_instance):
    fmu = make_instance({"roadSource": 1, "actuator.force": 9000.0})
    while fmu.get_values(["suspensionDeflection"])[0] <= 0.085:
        fmu.step(0.002)
        assert fmu.time < 1.0
    assert_restored_run_repeats(make_instance, fmu, {"roadSource": 1, "actuator.force": 9000.0}, 100, 0.002,
                                STATES + OUTPUTS)

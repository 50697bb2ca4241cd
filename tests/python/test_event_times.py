"""When the corner's events happen: each lift-off, landing, stop engagement and release and change
of stroke the FMU logs (logEvents, "at t = ... s"), against the event times of the corner's
equations (tests/python/corner.py, written out independently of the FMU) solved exactly: within
a mode the corner is affine, so its state is the matrix exponential of the augmented system
(scipy's expm), and each event is the root of its switching function along that exact
trajectory (brentq, to about 1e-16 s), not a root of an integrator's dense output."""

import re

import numpy as np
import pytest
from scipy.linalg import expm
from scipy.optimize import brentq

from corner import Corner

# The FMU's messages for each change, by the reference's names of corner.py's EVENT_NAMES.
MESSAGES = {
    "lift-off": "the tire left the road",
    "landing": "the wheel landed on the road",
    "bump stop": "the bump stop engaged",
    "bump stop released": "the bump stop released",
    "rebound stop": "the rebound stop engaged",
    "rebound stop released": "the rebound stop released",
    "stroke": "the damper entered",
}

ROAD = np.random.default_rng(7).uniform(-0.01, 0.01, 60)

# Sub-intervals of each communication interval on which the functions' signs are watched: a
# switch that changes and changes back within 1/64 of a step would go unseen (none does here).
WATCH = 64


def transition(corner, zg, tau):
    """e^{M tau} of the corner's affine equations in its current modes (the road held at zg),
    augmented with the unit state that carries their constant terms."""
    constant = corner.rates(np.zeros(4), zg)
    a = np.column_stack([corner.rates(unit, zg) - constant for unit in np.eye(4)])
    m = np.zeros((5, 5))
    m[:4, :4], m[:4, 4] = a, constant
    return expm(m * tau)


def exact_events(corner, times, zg_of, actuator):
    """The events of the corner driven by the road `zg_of` and the actuator force `actuator`,
    both held over each interval of `times`: [(time, what)]."""
    x = np.zeros(4)
    events = []
    for t0, t1 in zip(times[:-1], times[1:]):
        zg, corner.actuator_n = zg_of(t0), actuator(t0)
        held = (lambda t, z=zg: z, lambda t: 0.0)
        t = t0
        events += [(t, what) for _, what in corner.enter_modes_ahead(t, x, *held)]
        while t < t1:
            span = t1 - t
            sub = transition(corner, zg, span / WATCH)
            start = np.append(x, 1.0)

            def g_at(tau, name):
                state = (transition(corner, zg, tau) @ start)[:4]
                return corner.sign(name) * corner.function(name, t, state, held[0])

            # The first watched sub-interval where a function is below 0, and there the
            # earliest root among the functions that are.
            y, falling, k = start, [], 0
            while not falling and k < WATCH:
                y, k = sub @ y, k + 1
                falling = [name for name in corner.active()
                           if corner.sign(name) * corner.function(name, t, y[:4], held[0]) < 0]
            if not falling:
                # The end from one exponential, not from the watch's products.
                x, t = (transition(corner, zg, span) @ start)[:4], t1
                break
            bracket = ((k - 1) * span / WATCH, k * span / WATCH)
            tau, name = min((brentq(g_at, *bracket, args=(name,), xtol=1e-18, rtol=4 * np.finfo(float).eps), name)
                            for name in falling)
            x = (transition(corner, zg, tau) @ start)[:4]
            corner.flip(name)
            events.append((t + tau, corner.event_name(name)))
            t = t + tau
    return events


def logged_events(fmu):
    """The FMU's logged events as (time, message)."""
    found = []
    for _, category, message in fmu.messages:
        if category == "logEvents":
            match = re.match(r"at t = (\S+) s (.*)", message)
            found.append((float(match.group(1)), match.group(2)))
    return found


def run(make_instance, values, times, zg_of, actuator):
    fmu = make_instance({"roadSource": 1, **values}, logging_on=True)
    for t0, t1 in zip(times[:-1], times[1:]):
        fmu.set_values({"zg": zg_of(t0), "actuator.force": actuator(t0)})
        fmu.step(t1 - t0)
    assert not fmu.errors(), fmu.errors()
    return logged_events(fmu)


SCENARIOS = {
    # The road drops 5 cm at 0.1 s under an asymmetric damper: the wheel flies at once, lands
    # inside a step, and the stroke changes with every swing.
    "dropped wheel": (0.6, lambda t: 0.0 if t < 0.1 - 1e-12 else -0.05, lambda t: 0.0,
                      {"c.compressionFactor": 0.5, "c.reboundFactor": 1.5}),
    # An actuator pushes the body into the rebound stop, then pulls it into the bump stop (the
    # strut lifting the wheel off the road), then lets go.
    "actuator into the stops": (1.2, lambda t: 0.0, lambda t: 9000.0 if t < 0.35 else -9000.0 if t < 0.8 else 0.0, {}),
    # A road of +-1 cm held for 20 ms at a time under a damper of factors 0.4 and 2.5: the
    # stroke changes some twenty times a second.
    "asymmetric damper on a random road": (1.0, lambda t: ROAD[min(int(t / 0.02 + 1e-9), len(ROAD) - 1)], lambda t: 0.0,
                                           {"c.compressionFactor": 0.4, "c.reboundFactor": 2.5}),
}


@pytest.mark.parametrize("scenario", list(SCENARIOS))
def test_each_logged_event_is_at_the_time_of_the_exact_solution(make_instance, scenario):
    duration, zg_of, actuator, values = SCENARIOS[scenario]
    h = 0.001
    times = np.arange(int(round(duration / h)) + 1) * h
    corner = Corner(values.get("c.compressionFactor", 1.0), values.get("c.reboundFactor", 1.0))
    reference = exact_events(corner, times, zg_of, actuator)
    ours = run(make_instance, values, times, zg_of, actuator)
    kinds = {what for _, what in reference}
    assert len(ours) == len(reference), (ours, reference)
    errors = {}
    for (t_ref, what), (t_ours, message) in zip(reference, ours):
        assert message.startswith(MESSAGES[what]), (t_ref, what, message)
        errors.setdefault(what, []).append(abs(t_ours - t_ref))
    worst = {what: max(e) for what, e in errors.items()}
    print(f"{scenario}: {len(reference)} events, largest time error by kind (s): {worst}")
    # Measured up to 2.1e-14 s (the reference's own rounding is part of it).
    assert max(worst.values()) < 2e-13, worst
    assert scenario != "dropped wheel" or {"lift-off", "landing", "stroke"} <= kinds, kinds
    assert scenario != "actuator into the stops" or {"rebound stop", "bump stop", "lift-off"} <= kinds, kinds
    assert scenario != "asymmetric damper on a random road" or len(errors["stroke"]) >= 15, reference


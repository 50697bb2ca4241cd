"""The corner's piecewise-linear equations written out independently of the FMU, and an
event-locating integrator over them (scipy's DOP853 at rtol 1e-13, each lift-off, landing,
stop engagement and release and change of stroke an event of solve_ivp): the reference of
test_tire.py and test_stops.py."""

import numpy as np
from scipy.integrate import solve_ivp

from conftest import PAPER

GRAVITY = 9.80665
STATIC_LOAD = (PAPER["m1"] + PAPER["m2"]) * GRAVITY


# The FMU's start values of the stops.
STOPS = {"suspension.travelLimit": 0.08, "suspension.reboundLimit": 0.08,
         "bumpStop.stiffness": 2e5, "reboundStop.stiffness": 2e5}

# What each switch's change is called, by the mode it enters: (into the second, into the first).
EVENT_NAMES = {"contact": ("lift-off", "landing"), "bump": ("bump stop", "bump stop released"),
               "rebound": ("rebound stop", "rebound stop released"), "stroke": ("stroke", "stroke")}


class Corner:
    """The corner's equations, own body: m2 z2'' = F, m1 z1'' = -F - kw (z1 - zg) on the road or
    -tire.staticLoad in flight, F = -c_s (z2' - z1') - ks d + the engaged stops' force + u, with
    d = z2 - z1, c_s the stroke's coefficient, u the actuator force; the bump stop's force
    -k_bump (d + travelLimit) beyond the compression travel, the rebound stop's
    -k_rebound (d - reboundLimit) beyond the rebound travel. Modes: `flying`, `bump` and
    `rebound` (engaged or not), `stroke` (+1 rebound, -1 compression)."""

    def __init__(self, compression=1.0, rebound=1.0, unilateral=True, stops=None, external_body=False):
        stops = {**STOPS, **(stops or {})}
        # An external body moves the top mount: z2' is its velocity, held over each interval.
        self.external_body = external_body
        self.factors = {-1.0: compression, 1.0: rebound}
        self.unilateral = unilateral
        self.travel_m, self.rebound_travel_m = stops["suspension.travelLimit"], stops["suspension.reboundLimit"]
        self.bump_k, self.rebound_k = stops["bumpStop.stiffness"], stops["reboundStop.stiffness"]
        self.actuator_n = 0.0
        self.flying, self.bump, self.rebound, self.stroke = False, False, False, 1.0

    def rates(self, x, zg):
        v2, z2, v1, z1 = x
        d = z2 - z1
        c = PAPER["c"] * self.factors[self.stroke]
        strut = -c * (v2 - v1) - PAPER["ks"] * d + self.actuator_n
        if self.bump:
            strut -= self.bump_k * (d + self.travel_m)
        if self.rebound:
            strut -= self.rebound_k * (d - self.rebound_travel_m)
        tire = STATIC_LOAD if self.flying else PAPER["kw"] * (z1 - zg)
        body = 0.0 if self.external_body else strut / PAPER["m2"]
        return np.array([body, v2, (-strut - tire) / PAPER["m1"], v1])

    @staticmethod
    def contact_force(x, zg):
        """The linear tire's force on the wheel: >= 0 on the road, <= 0 in flight."""
        return STATIC_LOAD - PAPER["kw"] * (x[3] - zg)

    def active(self):
        """The switches this corner has."""
        return [name for name, on in [("contact", self.unilateral), ("bump", self.bump_k > 0),
                                      ("rebound", self.rebound_k > 0),
                                      ("stroke", self.factors[-1.0] != self.factors[1.0])] if on]

    def sign(self, name):
        """+1 where the switch's function is >= 0 in its current mode, -1 where it is <= 0."""
        engaged = {"contact": self.flying, "bump": self.bump, "rebound": self.rebound}.get(name)
        return self.stroke if name == "stroke" else -1.0 if engaged else 1.0

    def function(self, name, t, x, zg_of):
        """The switch's function (unsigned): the linear tire's force, the stops' clearances
        left d + travelLimit and reboundLimit - d, the deflection rate."""
        d = x[1] - x[3]
        return {"contact": lambda: self.contact_force(x, zg_of(t)), "bump": lambda: d + self.travel_m,
                "rebound": lambda: self.rebound_travel_m - d, "stroke": lambda: x[0] - x[2]}[name]()

    def function_rate(self, name, t, x, zg_of, zg_rate_of):
        if name == "contact":
            return -PAPER["kw"] * (x[2] - zg_rate_of(t))
        if name in ("bump", "rebound"):
            return (1.0 if name == "bump" else -1.0) * (x[0] - x[2])
        a = self.rates(x, zg_of(t))
        return a[0] - a[2]

    def flip(self, name):
        if name == "contact":
            self.flying = not self.flying
        elif name == "bump":
            self.bump = not self.bump
        elif name == "rebound":
            self.rebound = not self.rebound
        else:
            self.stroke = -self.stroke

    def event_name(self, name):
        """The name of the change just made to switch `name`."""
        return EVENT_NAMES[name][0 if self.sign(name) < 0 or name == "stroke" else 1]

    def enter_modes_ahead(self, t, x, zg_of, zg_rate_of):
        """The modes the state moves in from t: each switching function's sign, or its rate's
        where it is 0 (the contact and the stops first, whose changes the stroke's rate sees).
        Returns the changes made as (switch, event name)."""
        changes = []
        for name in self.active():
            value = self.sign(name) * self.function(name, t, x, zg_of)
            lead = value if value != 0.0 else self.sign(name) * self.function_rate(name, t, x, zg_of, zg_rate_of)
            if lead < 0:
                self.flip(name)
                changes.append((name, self.event_name(name)))
        return changes


def event_located(corner, times, pieces, x0, actuator=None, top_velocity=None):
    """The states at `times`, integrated by DOP853 (rtol 1e-13) piece by piece: `pieces(t0,
    t1)` gives the road over the communication interval as (start, end, zg(t), zg'(t)) pieces
    on which it is smooth; `actuator(t0)` the actuator force and `top_velocity(t0)` an external
    body's top mount velocity held over the interval. Returns the states and the events as
    (time, what)."""
    x = np.array(x0, dtype=float)
    out, events = [x.copy()], []
    for t0, t1 in zip(times[:-1], times[1:]):
        corner.actuator_n = actuator(t0) if actuator else 0.0
        if top_velocity:
            x[0] = top_velocity(t0)
        for start, end, zg_of, zg_rate_of in pieces(t0, t1):
            t = start
            # The road and the force may jump at a piece's start; after an event inside it, the
            # event's function is within rounding of 0 and the mode is the one it changed to.
            events += [(t, what) for _, what in corner.enter_modes_ahead(t, x, zg_of, zg_rate_of)]
            stalled = 0
            while t < end:
                # In flight (nothing moves the corner but a held force) a deflection rate and its
                # rate both at rounding level (the relative motion died out, the strut at rest)
                # change stroke on rounding alone; the damper's force is below 1e-8 N either way.
                relative_rest = corner.flying and abs(x[0] - x[2]) < 1e-12 and \
                    abs(corner.function_rate("stroke", t, x, zg_of, zg_rate_of)) < 1e-9
                names = [name for name in corner.active() if not (name == "stroke" and relative_rest)]
                watched = []
                for name in names:
                    # Just past an event the function in its new mode may start a rounding below
                    # 0: raised by as much, so that solve_ivp sees its next fall through 0 from
                    # the first step on (the roots move by the rounding over the rate).
                    sign = corner.sign(name)
                    lift = max(0.0, -sign * corner.function(name, t, x, zg_of))

                    def event(t, x, name=name, sign=sign, lift=lift):
                        return sign * corner.function(name, t, x, zg_of) + lift
                    event.terminal, event.direction = True, -1
                    watched.append(event)
                # At rest on a level road, no force, for the whole piece: no function changes sign.
                level = zg_rate_of(t) == zg_rate_of(end) == 0.0 and zg_of(t) == zg_of(end)
                resting = level and not x[[0, 2]].any() and zg_of(t) == x[3] == x[1] and corner.actuator_n == 0
                # Steps of at most 0.2 ms: solve_ivp sees a function's fall through 0 only at a
                # step's end, so a longer step may hide two changes (the stroke changes twice
                # within a millisecond on class H).
                solution = solve_ivp(lambda t, x: corner.rates(x, zg_of(t)), (t, end), x, method="DOP853",
                                     rtol=1e-13, atol=1e-16, max_step=2e-4,
                                     events=None if resting or not watched else watched)
                stalled = stalled + 1 if solution.t[-1] == t else 0
                assert stalled < 10, f"the reference makes no progress at t = {t} s, x = {x}"
                x, t = solution.y[:, -1].copy(), solution.t[-1]
                if solution.status == 1 and t < end:
                    fired = {}
                    for name, times_ in zip(names, solution.t_events):
                        if len(times_):
                            corner.flip(name)
                            fired[name] = (t, corner.event_name(name))
                    # A function exactly 0 at the event and turning back (a touch) returns to its
                    # mode: the change and the change back are no event. (Near 0 the located
                    # root decides, as the FMU's own bracket does.)
                    for name in list(fired):
                        if corner.function(name, t, x, zg_of) == 0.0 and \
                                corner.sign(name) * corner.function_rate(name, t, x, zg_of, zg_rate_of) < 0:
                            corner.flip(name)
                            del fired[name]
                    events += fired.values()
                    continue
                break
        out.append(x.copy())
    return np.array(out), events


def held(zg_of):
    """Pieces of a road held from each communication point to the next."""
    return lambda t0, t1: [(t0, t1, lambda t, z=zg_of(t0): z, lambda t: 0.0)]


def flight_time(events, until):
    """Time in flight over the events up to `until`."""
    total, since = 0.0, None
    for t, what in events:
        if what == "lift-off":
            since = t
        elif what == "landing" and since is not None:
            total, since = total + t - since, None
    return total + (until - since if since is not None else 0.0)

"""The seven-degree-of-freedom vehicle for the tests: an independent monolithic model written
from the equations of motion (the rigid body on four quarter-car corners, one state space,
scipy's matrix exponential), and a small test master that couples VehicleBody.fmu with four
QuarterCar.fmu corners through their strut ports, as a co-simulation engine would."""

import numpy as np
from scipy.linalg import expm

from reference import LINEAR_CORNER

CORNERS = ["frontLeft", "frontRight", "rearLeft", "rearRight"]

# The body's defaults (VehicleBody's contract) and the corners of scripts/systems/full-vehicle.
BODY = {"mass": 1450.0, "inertia.pitch": 1761.75, "inertia.roll": 600.0, "cg.toFrontAxle": 0.9, "wheelbase": 2.25, "track.front": 1.32, "track.rear": 1.37}
FRONT = {"m1": 32.5, "m2": 435.0, "kw": 192000.0, "ks": 17155.7, "c": 2165.5}
REAR = {"m1": 32.5, "m2": 290.0, "kw": 192000.0, "ks": 11449.0, "c": 1458.0}
CORNER_PARAMETERS = [FRONT, FRONT, REAR, REAR]


def corner_rows(body):
    """[1, x, y] of each strut's top mount: its vertical motion from (heave, pitch, roll)."""
    a, wheelbase = body["cg.toFrontAxle"], body["wheelbase"]
    tf, tr = body["track.front"] / 2, body["track.rear"] / 2
    return np.array([[1, a, tf], [1, a, -tf], [1, a - wheelbase, tr], [1, a - wheelbase, -tr]], dtype=float)


def inverse_inertia(body):
    return np.diag([1 / body["mass"], 1 / body["inertia.pitch"], 1 / body["inertia.roll"]])


def seven_dof(body=BODY, corners=CORNER_PARAMETERS):
    """`x' = A x + B zg` of the whole vehicle, x = [heave, pitch, roll, their rates, then for
    each corner z1, z1'], zg the four roads. Each strut pushes the body up and its wheel down
    by F = -ks (z_top - z1) - c (v_top - v1), z_top = row . (heave, pitch, roll)."""
    rows = corner_rows(body)
    m_inv = inverse_inertia(body)
    A = np.zeros((14, 14))
    B = np.zeros((14, 4))
    A[0:3, 3:6] = np.eye(3)
    for i, p in enumerate(corners):
        z1, v1 = 6 + 2 * i, 7 + 2 * i
        ks, c, m1, kw = p["ks"], p["c"], p["m1"], p["kw"]
        # F as a row over x.
        force = np.zeros(14)
        force[0:3] = -ks * rows[i]
        force[3:6] = -c * rows[i]
        force[z1] = ks
        force[v1] = c
        A[3:6, :] += np.outer(m_inv @ rows[i], force)
        A[z1, v1] = 1.0
        A[v1, :] += -force / m1
        A[v1, z1] += -kw / m1
        B[v1, i] = kw / m1
    return A, B


def rest_state(zg0, corners=CORNER_PARAMETERS):
    """The vehicle at rest on roads starting at `zg0` (one per corner), as the FMUs start it:
    the body in its static equilibrium at 0 (heave, pitch, roll and their rates 0), each wheel
    where its spring and its tire balance, ks z1 = kw (zg0 - z1), at rest."""
    x = np.zeros(14)
    for i, (p, zg) in enumerate(zip(corners, zg0)):
        x[6 + 2 * i] = p["kw"] * zg / (p["ks"] + p["kw"])
    return x


def monolithic(times, zg_of, body=BODY, corners=CORNER_PARAMETERS):
    """The exact states at `times` (increasing, from 0) with the roads `zg_of(t)` piecewise
    constant between consecutive times; from rest on the roads at the first time
    (rest_state)."""
    A, B = seven_dof(body, corners)
    M = np.zeros((18, 18))
    M[:14, :14] = A
    M[:14, 14:] = B
    x = rest_state(zg_of(times[0]), corners)
    out = [x.copy()]
    cache = {}
    for t0, t1 in zip(times[:-1], times[1:]):
        h = t1 - t0
        key = round(h, 15)
        if key not in cache:
            cache[key] = expm(M * h)
        E = cache[key]
        x = E[:14, :14] @ x + E[:14, 14:] @ zg_of(t0)
        out.append(x.copy())
    return np.array(out)


def monolithic_on_table(times, table_times, table_roads, body=BODY, corners=CORNER_PARAMETERS):
    """The exact states at `times` (increasing, from 0) with the roads interpolated linearly
    between the rows of a table (`table_times` increasing, `table_roads` one row of four roads
    for each), as OMSimulator's table component reads it; from rest on the roads at the first
    time (rest_state). Between consecutive breakpoints (table rows and requested times) the road is
    `u + s (t - t0)`, so the extended system `[x, u, s]' = [A x + B u, s, 0]` is integrated
    exactly by one matrix exponential."""
    A, B = seven_dof(body, corners)
    M = np.zeros((22, 22))
    M[:14, :14] = A
    M[:14, 14:18] = B
    M[14:18, 18:22] = np.eye(4)
    table_times = np.asarray(table_times, dtype=float)
    table_roads = np.asarray(table_roads, dtype=float)

    def road(t):
        return np.array([np.interp(t, table_times, table_roads[:, i]) for i in range(4)])

    times = np.asarray(times, dtype=float)
    inside = table_times[(table_times > times[0]) & (table_times < times[-1])]
    breakpoints = np.union1d(times, inside)
    states = np.zeros((len(breakpoints), 14))
    states[0] = rest_state(road(breakpoints[0]), corners)
    for k, (t0, t1) in enumerate(zip(breakpoints[:-1], breakpoints[1:])):
        u0, u1 = road(t0), road(t1)
        E = expm(M * (t1 - t0))
        states[k + 1] = E[:14, :14] @ states[k] + E[:14, 14:18] @ u0 + E[:14, 18:22] @ ((u1 - u0) / (t1 - t0))
    # A result file may hold a time twice (before and after an event): each row its state.
    return states[np.searchsorted(breakpoints, times)]


def corner_displacements(states, body=BODY):
    """The body's displacement at the four top mounts, from the monolithic states."""
    return states[:, 0:3] @ corner_rows(body).T


class Vehicle:
    """VehicleBody and four QuarterCar corners (body.source = 2, roadSource = 1) joined by a
    test master: at each communication point the body's top-mount velocities go to the
    corners, then the corners' strut forces (which feed through those velocities) to the
    body; with `derivatives` the master also passes each coupling signal's first and second
    time derivatives (the sender's exact output derivatives) as input derivatives."""

    def __init__(self, make_body, make_corner, derivatives, body_values=None, start=(0.0, 0.0, 0.0, 0.0),
                 generated=None):
        self.body = make_body(body_values or {})
        # The monolithic reference is linear: the corners' tires too (the test roads' held
        # centimetre jumps would make a unilateral tire fly). Each corner starts on its road's
        # first height `start` (the zg set in initialization mode), or with `generated` (one
        # mapping of road parameters a corner) on its generated road.
        roads = ([{"roadSource": 1, "zg": float(zg)} for zg in start] if generated is None
                 else [{"roadSource": 2, **road} for road in generated])
        self.corners = [make_corner({**p, "body.source": 2, **road, **LINEAR_CORNER}, name)
                        for p, name, road in zip(CORNER_PARAMETERS, CORNERS, roads)]
        self.derivatives = derivatives
        self.velocity_refs = [self.body.vr(f"{c}.velocity") for c in CORNERS]
        self.force_refs = [self.body.vr(f"{c}.force") for c in CORNERS]

    def exchange(self):
        velocities = self.body.slave.getReal(self.velocity_refs)
        for corner, v in zip(self.corners, velocities):
            corner.slave.setReal([corner.vr("strut.topVelocity")], [v])
        forces = [corner.slave.getReal([corner.vr("strut.force")])[0] for corner in self.corners]
        self.body.slave.setReal(self.force_refs, forces)
        if not self.derivatives:
            return
        # Each side's derivatives depend on the other's: two passes reach the fixed point (the
        # body's jerk needs the forces' rates, which need the velocities' accelerations).
        for _ in range(2):
            d1 = self.body.slave.getRealOutputDerivatives(self.velocity_refs, [1] * 4)
            d2 = self.body.slave.getRealOutputDerivatives(self.velocity_refs, [2] * 4)
            for corner, a, j in zip(self.corners, d1, d2):
                ref = corner.vr("strut.topVelocity")
                corner.slave.setRealInputDerivatives([ref, ref], [1, 2], [a, j])
            f1, f2 = [], []
            for corner in self.corners:
                ref = corner.vr("strut.force")
                f1.append(corner.slave.getRealOutputDerivatives([ref], [1])[0])
                f2.append(corner.slave.getRealOutputDerivatives([ref], [2])[0])
            self.body.slave.setRealInputDerivatives(self.force_refs * 2, [1] * 4 + [2] * 4, f1 + f2)

    def step(self, h, zg=None):
        """One step of `h` with the external roads at `zg` (None: the corners' own roads)."""
        for corner, value in zip(self.corners, zg if zg is not None else []):
            corner.slave.setReal([corner.vr("zg")], [float(value)])
        self.exchange()
        for fmu in [self.body, *self.corners]:
            fmu.step(h)

    def roads(self):
        """The road under each corner now, m."""
        return [c.slave.getReal([c.vr("roadDisplacement")])[0] for c in self.corners]

    def displacements(self):
        return self.body.get_reals([f"{c}.displacement" for c in CORNERS])

"""A Model Exchange instance for the tests, driven call by call through fmpy's FMU2Model, its
log kept; and a small master that integrates VehicleBody and four QuarterCar corners as one
ODE (scipy's DOP853 over all their states), as a strongly coupled engine would."""

import ctypes

import fmpy
import numpy as np
from fmpy.fmi2 import FMU2Model, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from scipy.integrate import solve_ivp

INTEGERS = ("roadSource", "body.source", "road.class", "road.seed")


def pointer(array):
    return array.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


class ModelExchange:
    """One ME instance driven call by call, its log kept."""

    def __init__(self, fmu_path, name="me"):
        fmu_path = str(fmu_path)
        self.md = fmpy.read_model_description(fmu_path)
        self.unzipdir = fmpy.extract(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []

        def log(environment, instance, status, category, message):
            self.messages.append(message.decode())

        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.fmu = FMU2Model(
            guid=self.md.guid, unzipDirectory=self.unzipdir, modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName=name
        )
        self.fmu.instantiate(callbacks=self._callbacks)
        self.n = len(self.md.derivatives)
        self.nz = self.md.numberOfEventIndicators or 0
        self.states = [d.variable.derivative.valueReference for d in self.md.derivatives]
        self.derivatives = [d.variable.valueReference for d in self.md.derivatives]

    def initialize(self, values=None):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in (values or {}).items():
            if name in INTEGERS:
                self.fmu.setInteger([self.vr[name]], [int(value)])
            else:
                self.fmu.setReal([self.vr[name]], [float(value)])
        self.fmu.exitInitializationMode()
        info = self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()
        # (needed, terminate, nominals changed, values changed, next defined, next time)
        return info

    def x(self):
        x = np.zeros(self.n)
        self.fmu.getContinuousStates(pointer(x), self.n)
        return x

    def dx(self):
        dx = np.zeros(self.n)
        self.fmu.getDerivatives(pointer(dx), self.n)
        return dx

    def set_x(self, x):
        x = np.ascontiguousarray(x, dtype=np.float64)
        self.fmu.setContinuousStates(pointer(x), self.n)

    def last_error(self):
        return self.messages[-1] if self.messages else ""


    def indicators(self):
        """The event indicators now."""
        z = np.zeros(self.nz)
        if self.nz:
            self.fmu.getEventIndicators(pointer(z), self.nz)
        return z

    def nominals(self):
        nominals = np.zeros(self.n)
        self.fmu.getNominalsOfContinuousStates(pointer(nominals), self.n)
        return nominals

    def event(self, values=None):
        """An event now: inputs `values` set in event mode; returns the next time event."""
        self.fmu.enterEventMode()
        for name, value in (values or {}).items():
            self.fmu.setReal([self.vr[name]], [float(value)])
        info = self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()
        return info[5] if info[4] else np.inf


def vehicle_as_one_system(body_path, corner_path, corners, corner_parameters, zg_of, hold, times, rtol,
                          outputs=None):
    """VehicleBody and four QuarterCar corners (body.source = 2) integrated as one ODE: every
    right-hand side sets each FMU's time and states, passes the body's top-mount velocities to
    the corners and their strut forces (which feed through the velocities) to the body, and
    gathers the derivatives. On the external roads `zg_of` (roadSource = 1), which change every
    `hold` (an event, as are the FMUs' own time events), or with `zg_of` None on the roads the
    corners' parameters give. Returns the body's `outputs` (by default the top-mount
    displacements) at `times`; with `outputs` given, also the corners."""
    body = ModelExchange(body_path, "body")
    body.initialize()
    wheels = [ModelExchange(corner_path, name) for name in corners]
    # Each corner starts on its road's first height, set in initialization mode.
    starts = zg_of(0.0) if zg_of is not None else [None] * len(corners)
    for wheel, parameters, zg in zip(wheels, corner_parameters, starts):
        road = {"roadSource": 1, "zg": float(zg)} if zg is not None else {}
        wheel.initialize({**parameters, "body.source": 2, **road})
    fmus = [body, *wheels]
    sizes = np.cumsum([0] + [f.n for f in fmus])
    velocity = [body.vr[f"{c}.velocity"] for c in corners]
    force = [body.vr[f"{c}.force"] for c in corners]
    displacement = [body.vr[name] for name in (outputs or [f"{c}.displacement" for c in corners])]

    def load(t, x):
        for k, fmu in enumerate(fmus):
            fmu.fmu.setTime(t)
            fmu.set_x(x[sizes[k]:sizes[k + 1]])
        for wheel, v in zip(wheels, body.fmu.getReal(velocity)):
            wheel.fmu.setReal([wheel.vr["strut.topVelocity"]], [v])
        forces = [wheel.fmu.getReal([wheel.vr["strut.force"]])[0] for wheel in wheels]
        body.fmu.setReal(force, forces)

    def rhs(t, x):
        load(t, x)
        return np.concatenate([fmu.dx() for fmu in fmus])

    # The state events: every FMU's event indicators, each a terminal event function of the
    # solver (one evaluation serves all of them at a point).
    last = {}

    def indicators(t, x):
        key = (t, x.tobytes())
        if last.get("key") != key:
            load(t, x)
            last["key"], last["z"] = key, np.concatenate([fmu.indicators() for fmu in fmus])
        return last["z"]

    def indicator(i):
        def event(t, x):
            return indicators(t, x)[i]
        event.terminal = True
        return event

    state_events = [indicator(i) for i in range(sum(fmu.nz for fmu in fmus))]
    state_event_count = 0

    x = np.concatenate([fmu.x() for fmu in fmus])
    atol = rtol * np.concatenate([fmu.nominals() for fmu in fmus])
    next_events = [fmu.event() for fmu in fmus]
    t, end = 0.0, times[-1]
    out, pending = [], list(times)
    if pending and pending[0] == 0.0:
        out.append(body.fmu.getReal(displacement))
        pending.pop(0)
    while t < end:
        road_event = (np.floor(t / hold + 1e-9) + 1) * hold if zg_of is not None else np.inf
        t_next = min(road_event, min(next_events), end)
        solution = solve_ivp(rhs, (t, t_next), x, method="DOP853", rtol=rtol, atol=atol, dense_output=True,
                             events=state_events)
        assert solution.success, solution.message
        if solution.status == 1:
            # A state event: its indicator's root, to the solver's precision; the modes are
            # entered just past it (an event at the root itself could leave the mode as it is).
            t_next = min(solution.t[-1] + 1e-12, t_next)
            state_event_count += 1
        while pending and pending[0] <= t_next + 1e-12:
            load(pending[0], solution.sol(pending[0]))
            out.append(body.fmu.getReal(displacement))
            pending.pop(0)
        t, x = t_next, solution.sol(t_next)
        load(t, x)
        if zg_of is not None:
            next_events = [body.event()] + [w.event({"zg": z}) for w, z in zip(wheels, zg_of(t))]
        else:
            next_events = [fmu.event() for fmu in fmus]
        # An event may move the states (it does not here: no state jumps); read them back. It
        # changes the indicators of the same time and states: forget the last ones.
        x = np.concatenate([fmu.x() for fmu in fmus])
        last.clear()
    if outputs is not None:
        return np.array(out), wheels, state_event_count
    return np.array(out)

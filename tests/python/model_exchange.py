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


def vehicle_as_one_system(body_path, corner_path, corners, corner_parameters, zg_of, hold, times, rtol):
    """VehicleBody and four QuarterCar corners (body.source = 2, roadSource = 1) integrated as
    one ODE: every right-hand side sets each FMU's time and states, passes the body's top-mount
    velocities to the corners and their strut forces (which feed through the velocities) to
    the body, and gathers the derivatives. The roads `zg_of` change every `hold` (an event, as
    are the FMUs' own time events). Returns the body's top-mount displacements at `times`."""
    body = ModelExchange(body_path, "body")
    body.initialize()
    wheels = [ModelExchange(corner_path, name) for name in corners]
    # Each corner starts on its road's first height, set in initialization mode.
    for wheel, parameters, zg in zip(wheels, corner_parameters, zg_of(0.0)):
        wheel.initialize({**parameters, "body.source": 2, "roadSource": 1, "zg": float(zg)})
    fmus = [body, *wheels]
    sizes = np.cumsum([0] + [f.n for f in fmus])
    velocity = [body.vr[f"{c}.velocity"] for c in corners]
    force = [body.vr[f"{c}.force"] for c in corners]
    displacement = [body.vr[f"{c}.displacement"] for c in corners]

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

    x = np.concatenate([fmu.x() for fmu in fmus])
    atol = rtol * np.concatenate([fmu.nominals() for fmu in fmus])
    next_events = [fmu.event() for fmu in fmus]
    t, end = 0.0, times[-1]
    out, pending = [], list(times)
    if pending and pending[0] == 0.0:
        out.append(body.fmu.getReal(displacement))
        pending.pop(0)
    while t < end:
        road_event = (np.floor(t / hold + 1e-9) + 1) * hold
        t_next = min(road_event, min(next_events), end)
        solution = solve_ivp(rhs, (t, t_next), x, method="DOP853", rtol=rtol, atol=atol, dense_output=True)
        assert solution.success, solution.message
        while pending and pending[0] <= t_next + 1e-12:
            load(pending[0], solution.sol(pending[0]))
            out.append(body.fmu.getReal(displacement))
            pending.pop(0)
        t, x = t_next, solution.y[:, -1]
        load(t, x)
        zg = zg_of(t)
        next_events = [body.event()] + [w.event({"zg": z}) for w, z in zip(wheels, zg)]
    return np.array(out)

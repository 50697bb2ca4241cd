"""Drives QuarterCar.fmu through fmpy's FMU2Slave: the one small module the scripts and the
tests share. It opens the FMU once per process (model description and extraction), sets and
gets variables by name (Real, Integer, Boolean or String as the contract says), and captures the FMU's log.

    from quartercar import Instance
    car = Instance.open("target/fmu/QuarterCar.fmu").initialize({"speed": 20.0})
    car.step(0.005)
    car.get("bodyAcceleration")
"""

import threading

import fmpy
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

_OPENED = {}
# Threads that open the same FMU at once (the sweep's worker threads) extract it once.
_OPENING = threading.Lock()
# fmpy loads an FMU's library with the process's working directory changed to the library's
# folder and back: two threads loading at once could leave it there (the second keeps the
# first's folder as the one to go back to), and the process's relative paths with it.
_LOADING = threading.Lock()


def open_fmu(fmu_path):
    """(model description, extraction folder) of an FMU, read and extracted once per process."""
    fmu_path = str(fmu_path)
    with _OPENING:
        if fmu_path not in _OPENED:
            _OPENED[fmu_path] = (fmpy.read_model_description(fmu_path), fmpy.extract(fmu_path))
        return _OPENED[fmu_path]


def value_references(fmu_path):
    """Every variable's value reference, by name."""
    model_description, _ = open_fmu(fmu_path)
    return {v.name: v.valueReference for v in model_description.modelVariables}


class Instance:
    """One FMU instance, with its log captured in `messages` as (status, category, text)."""

    def __init__(self, model_description, unzipdir, name="car", logging_on=False):
        self.md = model_description
        self.variables = {v.name: v for v in model_description.modelVariables}
        self.messages = []

        def log(environment, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        # Kept on the instance: the C side calls it for as long as the instance lives.
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(log)
        with _LOADING:
            self.slave = FMU2Slave(
                guid=model_description.guid,
                unzipDirectory=unzipdir,
                modelIdentifier=model_description.coSimulation.modelIdentifier,
                instanceName=name,
            )
        self.slave.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
        self.time = 0.0

    @classmethod
    def open(cls, fmu_path, name="car", logging_on=False):
        """An instance of the FMU at `fmu_path`."""
        model_description, unzipdir = open_fmu(fmu_path)
        return cls(model_description, unzipdir, name=name, logging_on=logging_on)

    def vr(self, name):
        return self.variables[name].valueReference

    def set_values(self, values):
        """Sets variables from a {name: value} mapping, in one call per base type."""
        by_type = {"Integer": ([], []), "Boolean": ([], []), "String": ([], []), "Real": ([], [])}
        convert = {"Integer": int, "Boolean": bool, "String": str, "Real": float}
        for name, value in values.items():
            variable = self.variables[name]
            kind = variable.type if variable.type in by_type else "Real"
            by_type[kind][0].append(variable.valueReference)
            by_type[kind][1].append(convert[kind](value))
        if by_type["Integer"][0]:
            self.slave.setInteger(*by_type["Integer"])
        if by_type["Boolean"][0]:
            self.slave.setBoolean(*by_type["Boolean"])
        if by_type["String"][0]:
            self.slave.setString(*by_type["String"])
        if by_type["Real"][0]:
            self.slave.setReal(*by_type["Real"])

    def set(self, **values):
        """Sets variables by keyword; a double underscore stands for the dot (road__class sets
        road.class)."""
        self.set_values({key.replace("__", "."): value for key, value in values.items()})

    def set_by_name(self, name, value):
        self.set_values({name: value})

    def get(self, *names):
        """The values of the named variables (one value for one name)."""
        values = self.get_values(names)
        return values[0] if len(values) == 1 else values

    def get_values(self, names):
        """The values of the named variables, as a list in their order."""
        values = []
        for name in names:
            variable = self.variables[name]
            if variable.type == "Integer":
                values.append(self.slave.getInteger([variable.valueReference])[0])
            elif variable.type == "Boolean":
                values.append(self.slave.getBoolean([variable.valueReference])[0])
            elif variable.type == "String":
                values.append(self.slave.getString([variable.valueReference])[0].decode())
            else:
                values.append(self.slave.getReal([variable.valueReference])[0])
        return values

    def get_reals(self, names):
        """The named Real variables in one fmi2GetReal."""
        return self.slave.getReal([self.vr(name) for name in names])

    def initialize(self, start_values=None, start_time=0.0, stop_time=None):
        """setupExperiment, the start values, and initialization; returns the instance."""
        self.slave.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.slave.enterInitializationMode()
        self.set_values(start_values or {})
        self.slave.exitInitializationMode()
        self.time = start_time
        return self

    def reset(self):
        """Back to the instantiated state (fmi2Reset), to initialize again."""
        self.slave.reset()
        self.time = 0.0
        return self

    def step(self, h):
        self.slave.doStep(self.time, h)
        self.time += h

    def errors(self):
        return [m for s, c, m in self.messages if s >= 3]

    def free(self):
        self.slave.terminate()
        self.slave.fmi2FreeInstance(self.slave.component)

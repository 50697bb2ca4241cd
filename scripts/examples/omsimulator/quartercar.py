"""QuarterCar.fmu in OMSimulator through its Python API, from the repository's root:
    PATH=.venv/bin:$PATH target/omsimulator/bin/OMSimulatorPython3 scripts/examples/omsimulator/quartercar.py
(OMSimulatorPython3 runs the python3 on PATH with OMSimulator's package; it needs lxml.)
A stiffer spring on the paper's road: 5 s at 1 ms; prints the tire load's RMS (N)."""

from OMSimulator import Capi
from OMSimulator.instantiated_model import SystemType

oms = Capi  # the package's one instance of OMSimulator's C API
oms.setTempDirectory("target/omsimulator-work")
oms.newModel("car")
oms.addSystem("car.root", SystemType.wc.value)  # weakly coupled: co-simulation
oms.addSubModel("car.root.frontLeft", "target/fmu/QuarterCar.fmu")
oms.setReal("car.root.frontLeft.ks", 18500.0)
oms.setFixedStepSize("car.root", 0.001)
oms.setStopTime("car", 5.0)
oms.setResultFile("car", "quartercar.mat")
oms.instantiate("car")
oms.initialize("car")
oms.simulate("car")
value, status = oms.getReal("car.root.frontLeft.stats.tireDynamicLoad.rms")
print(value)
oms.terminate("car")
oms.delete("car")

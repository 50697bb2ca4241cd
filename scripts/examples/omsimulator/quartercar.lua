-- QuarterCar.fmu in OMSimulator through its Lua commands, from the repository's root:
--   target/omsimulator/bin/OMSimulator scripts/examples/omsimulator/quartercar.lua
-- A stiffer spring on the paper's road: 5 s at 1 ms; prints the tire load's RMS (N).
oms_setTempDirectory("target/omsimulator-work")
oms_newModel("car")
oms_addSystem("car.root", oms_system_wc)
oms_addSubModel("car.root.frontLeft", "target/fmu/QuarterCar.fmu")
oms_setReal("car.root.frontLeft.ks", 18500)
oms_setFixedStepSize("car.root", 0.001)
oms_setStopTime("car", 5.0)
oms_setResultFile("car", "quartercar.mat")
oms_instantiate("car")
oms_initialize("car")
oms_simulate("car")
print(oms_getReal("car.root.frontLeft.stats.tireDynamicLoad.rms"))
oms_terminate("car")
oms_delete("car")

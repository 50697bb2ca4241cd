<?xml version="1.0" encoding="UTF-8"?>
<!-- The seven-degree-of-freedom vehicle as an Open Simulation Platform system structure: the
     same system as SystemStructure.ssd beside it, each body corner's LinearMechanicalPort
     (VehicleBody_OspModelDescription.xml) joined to a QuarterCar's "strut" port
     (QuarterCar_OspModelDescription.xml): force from the corner to the body, velocity from the
     body to the corner. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.001</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="body" source="resources/VehicleBody.fmu">
      <InitialValues>
        <InitialValue variable="seat.x"><Real value="0.0"/></InitialValue>
        <InitialValue variable="seat.y"><Real value="0.0"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="frontLeft" source="resources/QuarterCar.fmu">
      <InitialValues>
        <InitialValue variable="body.source"><Integer value="2"/></InitialValue>
        <InitialValue variable="m2"><Real value="435.0"/></InitialValue>
        <InitialValue variable="ks"><Real value="17155.7"/></InitialValue>
        <InitialValue variable="c"><Real value="2165.5"/></InitialValue>
        <InitialValue variable="road.offset"><Real value="0.0"/></InitialValue>
        <InitialValue variable="road.seed"><Integer value="1"/></InitialValue>
        <InitialValue variable="road.v"><Real value="0.66"/></InitialValue>
        <InitialValue variable="speed"><Real value="20.0"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="frontRight" source="resources/QuarterCar.fmu">
      <InitialValues>
        <InitialValue variable="body.source"><Integer value="2"/></InitialValue>
        <InitialValue variable="m2"><Real value="435.0"/></InitialValue>
        <InitialValue variable="ks"><Real value="17155.7"/></InitialValue>
        <InitialValue variable="c"><Real value="2165.5"/></InitialValue>
        <InitialValue variable="road.offset"><Real value="0.0"/></InitialValue>
        <InitialValue variable="road.seed"><Integer value="1"/></InitialValue>
        <InitialValue variable="road.v"><Real value="-0.66"/></InitialValue>
        <InitialValue variable="speed"><Real value="20.0"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="rearLeft" source="resources/QuarterCar.fmu">
      <InitialValues>
        <InitialValue variable="body.source"><Integer value="2"/></InitialValue>
        <InitialValue variable="m2"><Real value="290.0"/></InitialValue>
        <InitialValue variable="ks"><Real value="11449.0"/></InitialValue>
        <InitialValue variable="c"><Real value="1458.0"/></InitialValue>
        <InitialValue variable="road.offset"><Real value="-2.25"/></InitialValue>
        <InitialValue variable="road.seed"><Integer value="1"/></InitialValue>
        <InitialValue variable="road.v"><Real value="0.66"/></InitialValue>
        <InitialValue variable="speed"><Real value="20.0"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="rearRight" source="resources/QuarterCar.fmu">
      <InitialValues>
        <InitialValue variable="body.source"><Integer value="2"/></InitialValue>
        <InitialValue variable="m2"><Real value="290.0"/></InitialValue>
        <InitialValue variable="ks"><Real value="11449.0"/></InitialValue>
        <InitialValue variable="c"><Real value="1458.0"/></InitialValue>
        <InitialValue variable="road.offset"><Real value="-2.25"/></InitialValue>
        <InitialValue variable="road.seed"><Integer value="1"/></InitialValue>
        <InitialValue variable="road.v"><Real value="-0.66"/></InitialValue>
        <InitialValue variable="speed"><Real value="20.0"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="body" name="frontLeft"/>
      <VariableGroup simulator="frontLeft" name="strut"/>
    </VariableGroupConnection>
    <VariableGroupConnection>
      <VariableGroup simulator="body" name="frontRight"/>
      <VariableGroup simulator="frontRight" name="strut"/>
    </VariableGroupConnection>
    <VariableGroupConnection>
      <VariableGroup simulator="body" name="rearLeft"/>
      <VariableGroup simulator="rearLeft" name="strut"/>
    </VariableGroupConnection>
    <VariableGroupConnection>
      <VariableGroup simulator="body" name="rearRight"/>
      <VariableGroup simulator="rearRight" name="strut"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>

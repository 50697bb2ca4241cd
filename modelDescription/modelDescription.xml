<?xml version="1.0" encoding="UTF-8"?>
<!-- The variable contract of QuarterCar.fmu: the one place where a name, value reference, unit,
     start value or causality is written. build.rs reads this file, checks it, computes the GUID
     as a digest of it (the placeholder below is replaced) and generates the Rust variable table. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="QuarterCar"
  guid="@GUID@"
  description="Two-degree-of-freedom quarter-car model of the front MacPherson suspension of an 8-seat electric sightseeing vehicle (Li et al.), stepped exactly, with an external road input or an internal ISO 8608 random road"
  author="QuarterCar developers"
  version="0.1.0"
  generationTool="quartercar build.rs"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="QuarterCar"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="false"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="m3"><BaseUnit m="3"/></Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls and values (always reported)"/>
    <Category name="logStatusWarning" description="Warnings: values accepted but worth attention"/>
    <Category name="logCalls" description="Information: each FMI call and what it did"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.005"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="m1" valueReference="1" causality="parameter" variability="fixed" description="Unsprung (wheel) mass">
      <Real unit="kg" start="32.5" min="0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="m2" valueReference="2" causality="parameter" variability="fixed" description="Sprung (body) mass">
      <Real unit="kg" start="435" min="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="kw" valueReference="3" causality="parameter" variability="fixed" description="Tire stiffness">
      <Real unit="N/m" start="192000" min="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="ks" valueReference="4" causality="parameter" variability="tunable" description="Suspension stiffness">
      <Real unit="N/m" start="17155.7" min="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="c" valueReference="5" causality="parameter" variability="tunable" description="Damper coefficient">
      <Real unit="N.s/m" start="2165.5" min="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="roadSource" valueReference="20" causality="parameter" variability="fixed" description="Road input: 1 external (input zg), 2 generated (ISO 8608 random road with the bump)">
      <Integer start="2" min="1" max="2"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="road.class" valueReference="21" causality="parameter" variability="fixed" description="ISO 8608 road class: 1 A, 2 B, 3 C, 4 D, 5 E, 6 F, 7 G, 8 H, 9 custom (road.GqCustom)">
      <Integer start="2" min="1" max="9"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="road.GqCustom" valueReference="10" causality="parameter" variability="fixed" description="Road roughness Gq(n0) used when road.class = 9">
      <Real unit="m3" start="64e-6" min="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="road.Gq" valueReference="11" causality="calculatedParameter" variability="fixed" initial="calculated" description="Road roughness Gq(n0) in effect (ISO 8608:2016 class geometric mean, or road.GqCustom)">
      <Real unit="m3"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="road.n0" valueReference="12" causality="parameter" variability="fixed" description="Reference spatial frequency">
      <Real unit="1/m" start="0.1" min="0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="road.n1" valueReference="13" causality="parameter" variability="fixed" description="Lower cut-off spatial frequency of the road filter (at least 0.001)">
      <Real unit="1/m" start="0.01" min="0.001"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="road.dx" valueReference="14" causality="parameter" variability="fixed" description="Length of one white-noise cell along the road">
      <Real unit="m" start="0.1" min="0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="road.seed" valueReference="22" causality="parameter" variability="fixed" description="Road realization: the same seed gives the same road">
      <Integer start="1"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="road.offset" valueReference="15" causality="parameter" variability="fixed" description="Position of this wheel on the road at the start (a rear wheel: minus the wheelbase)">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="bump.height" valueReference="16" causality="parameter" variability="fixed" description="Height of the raised-cosine bump (the paper's pulse; 0.01 m is our assumption, the paper gives none)">
      <Real unit="m" start="0.01"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="bump.start" valueReference="17" causality="parameter" variability="fixed" description="Position along the road where the bump begins">
      <Real unit="m" start="20"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="bump.length" valueReference="18" causality="parameter" variability="fixed" description="Length of the bump along the road">
      <Real unit="m" start="10" min="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="zg" valueReference="30" causality="input" variability="continuous" description="Road displacement under the tire, used when roadSource = 1, held over each step">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="speed" valueReference="31" causality="input" variability="continuous" description="Vehicle speed, at least 0, held over each step">
      <Real unit="m/s" start="20" min="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="bodyAcceleration" valueReference="40" causality="output" variability="continuous" initial="calculated" description="Body (sprung mass) vertical acceleration z2''">
      <Real unit="m/s2"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="suspensionDeflection" valueReference="41" causality="output" variability="continuous" initial="calculated" description="Suspension deflection z2 - z1">
      <Real unit="m"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="tireDynamicLoad" valueReference="42" causality="output" variability="continuous" initial="calculated" description="Tire dynamic load kw (z1 - zg)">
      <Real unit="N"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="roadDisplacement" valueReference="43" causality="output" variability="continuous" initial="calculated" description="Road displacement zg in effect (the input or the generated road)">
      <Real unit="m"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="z1" valueReference="44" causality="output" variability="continuous" initial="calculated" description="Wheel (unsprung mass) displacement">
      <Real unit="m"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="z2" valueReference="45" causality="output" variability="continuous" initial="calculated" description="Body (sprung mass) displacement">
      <Real unit="m"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="v1" valueReference="46" causality="output" variability="continuous" initial="calculated" description="Wheel (unsprung mass) velocity">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="v2" valueReference="47" causality="output" variability="continuous" initial="calculated" description="Body (sprung mass) velocity">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="roadPosition" valueReference="48" causality="output" variability="continuous" initial="calculated" description="Position of the wheel on the road: road.offset plus the distance travelled">
      <Real unit="m"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies="18" dependenciesKind="fixed"/>
      <Unknown index="23" dependencies="18" dependenciesKind="constant"/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9" dependencies="7 8"/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies="6 7 8 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="24" dependencies="6 7 8 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="25" dependencies="6 7 8 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies="14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

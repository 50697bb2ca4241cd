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
  numberOfEventIndicators="6">

  <ModelExchange
    modelIdentifier="QuarterCar"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <CoSimulation
    modelIdentifier="QuarterCar"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="2"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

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
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <!-- The vibration dose value's unit has a fractional exponent, which BaseUnit cannot hold. -->
    <Unit name="m/s1.75"/>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls and values (always reported)"/>
    <Category name="logStatusWarning" description="Warnings: values accepted, or results beyond what the model promises, worth attention (logged with status fmi2Warning; the call returns fmi2OK unless returnWarnings is true)"/>
    <Category name="logEvents" description="Information: each event the model handles (the tire lifting off or landing, a stop engaging or releasing, a change of the damper's stroke), with its time and values"/>
    <Category name="logCalls" description="Information: each FMI call and what it did"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.005"/>

  <ModelVariables>
    <ScalarVariable name="m1" valueReference="1" causality="parameter" variability="fixed" field="suspension.unsprung_mass_kg" description="Unsprung (wheel) mass">
      <Real unit="kg" start="32.5" min="0.001" max="1e6"/></ScalarVariable>
    <ScalarVariable name="m2" valueReference="2" causality="parameter" variability="fixed" field="suspension.sprung_mass_kg" description="Sprung (body) mass">
      <Real unit="kg" start="435" min="0.001" max="1e6"/></ScalarVariable>
    <ScalarVariable name="kw" valueReference="3" causality="parameter" variability="fixed" field="suspension.tire_stiffness_n_per_m" description="Tire stiffness">
      <Real unit="N/m" start="192000" min="0" max="1e9"/></ScalarVariable>
    <ScalarVariable name="ks" valueReference="4" causality="parameter" variability="tunable" field="suspension.suspension_stiffness_n_per_m" description="Suspension stiffness">
      <Real unit="N/m" start="17155.7" min="0" max="1e9"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="5" causality="parameter" variability="tunable" field="suspension.damping_n_s_per_m" description="Damper coefficient">
      <Real unit="N.s/m" start="2165.5" min="0" max="1e7"/></ScalarVariable>
    <ScalarVariable name="c.compressionFactor" valueReference="6" causality="parameter" variability="tunable" field="suspension.compression_damping_factor" description="Damper asymmetry: in compression (the wheel moving up toward the body, der(z2 - z1) &lt; 0) the damper coefficient is c times this. 1 with c.reboundFactor = 1 is the paper's linear damper; unequal factors make each change of stroke an event, located exactly inside a step">
      <Real start="1" min="0"/></ScalarVariable>
    <ScalarVariable name="c.reboundFactor" valueReference="7" causality="parameter" variability="tunable" field="suspension.rebound_damping_factor" description="Damper asymmetry: in rebound (the wheel moving away from the body, der(z2 - z1) &gt; 0) the damper coefficient is c times this">
      <Real start="1" min="0"/></ScalarVariable>
    <ScalarVariable name="tire.contact" valueReference="8" causality="parameter" variability="fixed" field="tire_contact" description="Tire: 1 unilateral, the road pushes the tire and never pulls it (where the linear tire's force tire.staticLoad - kw (z1 - zg) would turn negative the wheel flies, under gravity and the strut alone, until it meets the road again; lift-off and landing are events, located exactly inside a step); 2 the paper's linear tire, which holds the wheel to the road">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <ScalarVariable name="roadSource" valueReference="20" causality="parameter" variability="fixed" field="road_source" description="Road input: 1 external (input zg), 2 generated (ISO 8608 random road with the bump), 3 external velocity (input road.velocity, integrated from the zg of the end of initialization), 4 measured (one track of the ASAM OpenCRG file road.file, at the lateral position road.v, from u = road.offset)">
      <Integer start="2" min="1" max="4"/></ScalarVariable>
    <ScalarVariable name="road.file" valueReference="24" causality="parameter" variability="fixed" field="road_file" description="The measured road (roadSource = 4): an ASAM OpenCRG file (.crg: LRFI, LDFI, KRBI or KDBI, as ASAM's C library reads them, with the file's modifiers and options), an absolute path or a path inside this FMU's resources folder; the start value, road.crg, is a road packed in the FMU as resources/road.crg (for importers that set no String parameters). Read at the end of initialization; a file that cannot be read, a damaged binary block or an unknown format is refused there, naming the file">
      <String start="road.crg"/></ScalarVariable>
    <ScalarVariable name="road.v" valueReference="25" causality="parameter" variability="fixed" field="road.lateral_m" description="Lateral position of the wheel on the road, positive to the left: on the measured road (roadSource = 4) OpenCRG's v from the reference line, within the road's width (the wheel follows the line v = road.v, its u the distance travelled from road.offset); on the generated road (roadSource = 2) the track beside the reference track (road.v = 0, the road of road.seed) that a homogeneous isotropic road surface has there: its own PSD the class's, its coherence with the track at -road.v that of the isotropic surface a distance 2 |road.v| apart (the wheels of an axle: plus and minus half the track width, one seed)">
      <Real unit="m" start="0" min="-1e3" max="1e3"/></ScalarVariable>
    <ScalarVariable name="road.border" valueReference="26" causality="parameter" variability="fixed" field="road_border" description="The measured road beyond its first and last rows in u (roadSource = 4): 0 as the file's options say (OpenCRG's default: the border height kept), 1 zero, 2 the border height kept, 3 the rows repeated (to drive a short road for a long time), 4 the rows mirrored at each end">
      <Integer start="0" min="0" max="4"/></ScalarVariable>
    <ScalarVariable name="road.class" valueReference="21" causality="parameter" variability="fixed" field="road_class" description="ISO 8608 road class: 1 A, 2 B, 3 C, 4 D, 5 E, 6 F, 7 G, 8 H, 9 custom (road.GqCustom)">
      <Integer start="2" min="1" max="9"/></ScalarVariable>
    <ScalarVariable name="road.GqCustom" valueReference="10" causality="parameter" variability="fixed" field="road_gq_custom_m3" description="Road roughness Gq(n0) used when road.class = 9">
      <Real unit="m3" start="64e-6" min="0"/></ScalarVariable>
    <ScalarVariable name="road.Gq" valueReference="11" causality="calculatedParameter" variability="fixed" initial="calculated" initiallyDependsOn="road.class road.GqCustom" description="Road roughness Gq(n0) in effect (ISO 8608:2016 class geometric mean, or road.GqCustom)">
      <Real unit="m3"/></ScalarVariable>
    <ScalarVariable name="road.n0" valueReference="12" causality="parameter" variability="fixed" field="road.reference_frequency_per_m" description="Reference spatial frequency">
      <Real unit="1/m" start="0.1" min="0"/></ScalarVariable>
    <ScalarVariable name="road.n1" valueReference="13" causality="parameter" variability="fixed" field="road.cutoff_frequency_per_m" description="Lower cut-off spatial frequency of the road filter (0.001 to 10)">
      <Real unit="1/m" start="0.01" min="0.001" max="10"/></ScalarVariable>
    <ScalarVariable name="road.dx" valueReference="14" causality="parameter" variability="fixed" field="road.cell_length_m" description="Length of one white-noise cell along the road">
      <Real unit="m" start="0.1" min="0"/></ScalarVariable>
    <ScalarVariable name="road.seed" valueReference="22" causality="parameter" variability="fixed" field="road.seed" description="Road realization: the same seed gives the same road">
      <Integer start="1"/></ScalarVariable>
    <ScalarVariable name="road.offset" valueReference="15" causality="parameter" variability="fixed" field="road.offset_m" description="Position of this wheel on the road at the start (a rear wheel: minus the wheelbase)">
      <Real unit="m" start="0" min="-1e9" max="1e9"/></ScalarVariable>
    <ScalarVariable name="bump.height" valueReference="16" causality="parameter" variability="fixed" field="bump.height_m" description="Height of the raised-cosine bump (the paper's pulse; 0.01 m is our assumption, the paper gives none)">
      <Real unit="m" start="0.01"/></ScalarVariable>
    <ScalarVariable name="bump.start" valueReference="17" causality="parameter" variability="fixed" field="bump.start_m" description="Position along the road where the bump begins">
      <Real unit="m" start="20"/></ScalarVariable>
    <ScalarVariable name="bump.length" valueReference="18" causality="parameter" variability="fixed" field="bump.length_m" description="Length of the bump along the road">
      <Real unit="m" start="10" min="0"/></ScalarVariable>
    <ScalarVariable name="zg" valueReference="30" causality="input" variability="continuous" field="zg_m" description="Road displacement under the tire, used when roadSource = 1, held over each step">
      <Real unit="m" start="0" min="-10000" max="10000"/></ScalarVariable>
    <ScalarVariable name="body.source" valueReference="23" causality="parameter" variability="fixed" field="body_source" description="Body: 1 the quarter car's own sprung mass m2, 2 an external body FMU at the strut's top mount (input strut.topVelocity; bodyAcceleration, comfort.*, stats.bodyAcceleration.* and analytic.* then read 0)">
      <Integer start="1" min="1" max="2"/></ScalarVariable>
    <ScalarVariable name="road.velocity" valueReference="32" causality="input" variability="continuous" field="road_velocity_m_per_s" description="Vertical velocity of the ground under the tire, used when roadSource = 3 (integrated inside: roadDisplacement shows it); held, or ramped with its derivatives">
      <Real unit="m/s" start="0" min="-1000" max="1000"/></ScalarVariable>
    <ScalarVariable name="strut.topVelocity" valueReference="33" causality="input" variability="continuous" field="top_velocity_m_per_s" description="Vertical velocity of the strut's top mount (the body at this corner), used when body.source = 2 (its displacement is integrated inside); held, or ramped with its derivatives">
      <Real unit="m/s" start="0" min="-1000" max="1000"/></ScalarVariable>
    <ScalarVariable name="actuator.force" valueReference="34" causality="input" variability="continuous" field="actuator_force_n" description="Force of an active suspension actuator between body and wheel, positive pushing them apart; held, or ramped with its derivatives">
      <Real unit="N" start="0" min="-1e12" max="1e12"/></ScalarVariable>
    <ScalarVariable name="speed" valueReference="31" causality="input" variability="continuous" field="speed_m_per_s" description="Vehicle speed, 0 to 1000 m/s, held over each step">
      <Real unit="m/s" start="20" min="0" max="1000"/></ScalarVariable>
    <ScalarVariable name="bodyAcceleration" valueReference="40" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="actuator.force state.bodyVelocity state.bodyDisplacement state.wheelVelocity state.wheelDisplacement" dependsOnKind="fixed discrete discrete discrete discrete" initiallyDependsOn="m2 body.source actuator.force" description="Body (sprung mass) vertical acceleration z2'' (0 when body.source = 2)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="suspensionDeflection" valueReference="41" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="state.bodyDisplacement state.wheelDisplacement" dependsOnKind="constant constant" initiallyDependsOn="m1 m2 kw ks tire.contact body.source suspension.travelLimit suspension.reboundLimit bumpStop.stiffness reboundStop.stiffness roadSource road.file road.v road.border road.class road.GqCustom road.n0 road.n1 road.dx road.seed road.offset bump.height bump.start bump.length zg" description="Suspension deflection z2 - z1">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="tireDynamicLoad" valueReference="42" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="zg state.wheelDisplacement state.roadNoise state.roadDisplacement state.roadPosition" dependsOnKind="discrete discrete discrete discrete dependent" initiallyDependsOn="m1 m2 kw ks tire.contact body.source suspension.travelLimit suspension.reboundLimit bumpStop.stiffness reboundStop.stiffness roadSource road.file road.v road.border road.class road.GqCustom road.n0 road.n1 road.dx road.seed road.offset bump.height bump.start bump.length zg" description="Tire dynamic load, the change of the road's force on the tire from tire.staticLoad (positive unloading it): kw (z1 - zg) on the road; tire.staticLoad in flight (tire.contact = 1), where the road's force is 0">
      <Real unit="N"/></ScalarVariable>
    <ScalarVariable name="roadDisplacement" valueReference="43" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="zg state.roadNoise state.roadDisplacement state.roadPosition" dependsOnKind="constant constant constant dependent" initiallyDependsOn="roadSource road.file road.v road.border road.class road.GqCustom road.n0 road.n1 road.dx road.seed road.offset bump.height bump.start bump.length zg" description="Road displacement zg in effect (the input or the generated road)">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="z1" valueReference="44" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="state.wheelDisplacement" dependsOnKind="constant" initiallyDependsOn="m1 m2 kw ks tire.contact body.source suspension.travelLimit suspension.reboundLimit bumpStop.stiffness reboundStop.stiffness roadSource road.file road.v road.border road.class road.GqCustom road.n0 road.n1 road.dx road.seed road.offset bump.height bump.start bump.length zg" description="Wheel (unsprung mass) displacement">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="z2" valueReference="45" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="state.bodyDisplacement" dependsOnKind="constant" initiallyDependsOn="roadSource road.file road.v road.border road.class road.GqCustom road.n0 road.n1 road.dx road.seed road.offset bump.height bump.start bump.length zg" description="Body (sprung mass) displacement">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="v1" valueReference="46" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="state.wheelVelocity" dependsOnKind="constant" initiallyDependsOn="" description="Wheel (unsprung mass) velocity">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="v2" valueReference="47" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="strut.topVelocity state.bodyVelocity" dependsOnKind="constant constant" initiallyDependsOn="body.source strut.topVelocity" description="Body (sprung mass) velocity; with body.source = 2 the top mount's, strut.topVelocity">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="roadPosition" valueReference="48" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="state.roadPosition" dependsOnKind="constant" initiallyDependsOn="road.offset" description="Position of the wheel on the road: road.offset plus the distance travelled">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="strut.topDisplacement" valueReference="87" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="state.bodyDisplacement" dependsOnKind="constant" initiallyDependsOn="roadSource road.file road.v road.border road.class road.GqCustom road.n0 road.n1 road.dx road.seed road.offset bump.height bump.start bump.length zg" description="Displacement of the strut's top mount: z2, or with body.source = 2 the integral of strut.topVelocity">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="strut.force" valueReference="88" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="strut.topVelocity actuator.force state.bodyVelocity state.bodyDisplacement state.wheelVelocity state.wheelDisplacement" dependsOnKind="discrete constant discrete discrete discrete discrete" initiallyDependsOn="c m1 m2 kw ks tire.contact body.source suspension.travelLimit suspension.reboundLimit bumpStop.stiffness reboundStop.stiffness roadSource road.file road.v road.border road.class road.GqCustom road.n0 road.n1 road.dx road.seed road.offset bump.height bump.start bump.length zg strut.topVelocity actuator.force" description="Dynamic force of the strut on the body, upward: -ks (z_top - z1) - c (v_top - v1) + actuator.force, plus an engaged stop's force (c in the damper's stroke; with body.source = 1: m2 bodyAcceleration)">
      <Real unit="N"/></ScalarVariable>
    <ScalarVariable name="stats.interval" valueReference="50" causality="parameter" variability="fixed" field="stats_interval_s" description="Sampling interval of the running statistics and comfort measures, on the FMU's own time grid (the paper's 0.005 s)">
      <Real unit="s" start="0.005" min="1e-6"/></ScalarVariable>
    <ScalarVariable name="stats.start" valueReference="51" causality="parameter" variability="fixed" field="stats_start_s" description="Time of the first statistics sample">
      <Real unit="s" start="0"/></ScalarVariable>
    <ScalarVariable name="suspension.travelLimit" valueReference="52" causality="parameter" variability="fixed" field="suspension.stops.compression_clearance_m" description="Suspension travel in compression from the static deflection: where the bump stop engages, at suspensionDeflection = -suspension.travelLimit (0.08 m: our assumption)">
      <Real unit="m" start="0.08" min="0" max="10"/></ScalarVariable>
    <ScalarVariable name="suspension.reboundLimit" valueReference="55" causality="parameter" variability="fixed" field="suspension.stops.rebound_clearance_m" description="Suspension travel in rebound from the static deflection: where the rebound stop engages, at suspensionDeflection = suspension.reboundLimit (0.08 m: our assumption)">
      <Real unit="m" start="0.08" min="0" max="10"/></ScalarVariable>
    <ScalarVariable name="bumpStop.stiffness" valueReference="56" causality="parameter" variability="fixed" field="suspension.stops.bump_stiffness_n_per_m" description="Bump stop: beyond suspension.travelLimit in compression a linear spring of this stiffness acts in parallel with ks, its force bumpStop.stiffness (-suspensionDeflection - suspension.travelLimit) pushing body and wheel apart; its engagement and release are events, located exactly inside a step. 0: no bump stop (the paper's corner). 200 kN/m: our assumption">
      <Real unit="N/m" start="200000" min="0" max="1e9"/></ScalarVariable>
    <ScalarVariable name="reboundStop.stiffness" valueReference="57" causality="parameter" variability="fixed" field="suspension.stops.rebound_stiffness_n_per_m" description="Rebound stop: beyond suspension.reboundLimit in rebound a linear spring of this stiffness acts in parallel with ks, its force reboundStop.stiffness (suspensionDeflection - suspension.reboundLimit) pulling body and wheel together; 0: no rebound stop. 200 kN/m: our assumption">
      <Real unit="N/m" start="200000" min="0" max="1e9"/></ScalarVariable>
    <ScalarVariable name="returnWarnings" valueReference="9" causality="parameter" variability="tunable" field="return_warnings" description="false (the default): every call that computed what the FMU promises returns fmi2OK, and a result beyond what the model promises (the linear tire, tire.contact = 2, pulling the wheel down; travel past suspension.travelLimit or suspension.reboundLimit on a side without a stop) is logged with status fmi2Warning under logStatusWarning. true: the fmi2DoStep or fmi2NewDiscreteStates in which such a result begins also returns fmi2Warning, for a master that acts on it. The events the model handles (lift-off, landing, a stop engaging or releasing, a change of stroke) are never warnings: they are logged under logEvents">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="tire.staticLoad" valueReference="53" causality="calculatedParameter" variability="fixed" initial="calculated" initiallyDependsOn="m1 m2" description="Static tire load (m1 + m2) g, g = 9.80665 m/s2">
      <Real unit="N"/></ScalarVariable>
    <ScalarVariable name="strut.staticForce" valueReference="54" causality="calculatedParameter" variability="fixed" initial="calculated" initiallyDependsOn="m2" description="Static load of the strut, m2 g (g = 9.80665 m/s2): what a body FMU that includes gravity adds to strut.force; with body.source = 2, m2 is this corner's share of the body">
      <Real unit="N"/></ScalarVariable>
    <ScalarVariable name="stats.bodyAcceleration.mean" valueReference="60" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Mean of |body acceleration| over the samples so far (0 when body.source = 2)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="stats.bodyAcceleration.std" valueReference="61" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Standard deviation (n - 1) of |body acceleration| over the samples so far (0 when body.source = 2)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="stats.bodyAcceleration.max" valueReference="62" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Maximum of |body acceleration| over the samples so far (0 when body.source = 2)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="stats.bodyAcceleration.rms" valueReference="63" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="RMS of body acceleration over the samples so far (0 when body.source = 2)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="stats.suspensionDeflection.mean" valueReference="64" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Mean of |suspension deflection| over the samples so far">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="stats.suspensionDeflection.std" valueReference="65" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Standard deviation (n - 1) of |suspension deflection| over the samples so far">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="stats.suspensionDeflection.max" valueReference="66" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Maximum of |suspension deflection| over the samples so far">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="stats.suspensionDeflection.rms" valueReference="67" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="RMS of suspension deflection over the samples so far">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="stats.tireDynamicLoad.mean" valueReference="68" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Mean of |tire dynamic load| over the samples so far">
      <Real unit="N"/></ScalarVariable>
    <ScalarVariable name="stats.tireDynamicLoad.std" valueReference="69" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Standard deviation (n - 1) of |tire dynamic load| over the samples so far">
      <Real unit="N"/></ScalarVariable>
    <ScalarVariable name="stats.tireDynamicLoad.max" valueReference="70" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Maximum of |tire dynamic load| over the samples so far">
      <Real unit="N"/></ScalarVariable>
    <ScalarVariable name="stats.tireDynamicLoad.rms" valueReference="71" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="RMS of tire dynamic load over the samples so far">
      <Real unit="N"/></ScalarVariable>
    <ScalarVariable name="stats.sampleCount" valueReference="72" causality="output" variability="discrete" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Number of statistics samples taken so far">
      <Integer/></ScalarVariable>
    <ScalarVariable name="comfort.weightedAcceleration" valueReference="73" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="state.wk[5] state.wk[6] state.wk[7] state.wk[8]" dependsOnKind="constant constant constant constant" initiallyDependsOn="" description="Body acceleration weighted by ISO 2631-1 Wk (vertical, seated) (0 when body.source = 2)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="comfort.weightedRms" valueReference="74" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="ISO 2631-1 frequency-weighted RMS acceleration aw over the samples so far (0 when body.source = 2)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="comfort.vdv" valueReference="75" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="ISO 2631-1 vibration dose value (sum of aw^4 dt over the samples)^(1/4) (0 when body.source = 2)">
      <Real unit="m/s1.75"/></ScalarVariable>
    <ScalarVariable name="comfort.class" valueReference="76" causality="output" variability="discrete" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="ISO 2631-1 Annex C comfort band of comfort.weightedRms: 1 below 0.315 m/s2 (not uncomfortable), 2 below 0.63, 3 below 1.0, 4 below 1.6, 5 below 2.5, 6 at or above 2.5 (extremely uncomfortable) (0 when body.source = 2)">
      <Integer min="1" max="6"/></ScalarVariable>
    <ScalarVariable name="analytic.bodyAccelerationRms" valueReference="80" causality="output" variability="continuous" initial="calculated" quantity="analytic" dependsOn="speed" dependsOnKind="dependent" initiallyDependsOn="m1 m2 kw ks c road.class road.GqCustom road.n0 road.n1 road.dx speed" description="Stationary RMS body acceleration on the generated road (continuous white noise, no bump), from the Lyapunov equation (of the passive suspension; 0 when body.source = 2)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="analytic.suspensionDeflectionRms" valueReference="81" causality="output" variability="continuous" initial="calculated" quantity="analytic" dependsOn="speed" dependsOnKind="dependent" initiallyDependsOn="m1 m2 kw ks c road.class road.GqCustom road.n0 road.n1 road.dx speed" description="Stationary RMS suspension deflection on the generated road (of the passive suspension; 0 when body.source = 2)">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="analytic.tireDynamicLoadRms" valueReference="82" causality="output" variability="continuous" initial="calculated" quantity="analytic" dependsOn="speed" dependsOnKind="dependent" initiallyDependsOn="m1 m2 kw ks c road.class road.GqCustom road.n0 road.n1 road.dx speed" description="Stationary RMS tire dynamic load on the generated road (of the passive suspension; 0 when body.source = 2)">
      <Real unit="N"/></ScalarVariable>
    <ScalarVariable name="analytic.roadRms" valueReference="83" causality="output" variability="continuous" initial="calculated" quantity="analytic" dependsOn="speed" dependsOnKind="dependent" initiallyDependsOn="m1 m2 kw ks c road.class road.GqCustom road.n0 road.n1 road.dx speed" description="Stationary RMS of the generated road (of the passive suspension; 0 when body.source = 2)">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="analytic.weightedRms" valueReference="84" causality="output" variability="continuous" initial="calculated" quantity="analytic" dependsOn="speed" dependsOnKind="dependent" initiallyDependsOn="m1 m2 kw ks c road.class road.GqCustom road.n0 road.n1 road.dx speed" description="Stationary ISO 2631-1 weighted RMS body acceleration on the generated road (of the passive suspension; 0 when body.source = 2)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="tire.liftOffCount" valueReference="85" causality="output" variability="discrete" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Number of times the tire left the road: with tire.contact = 1 its flights, each lift-off located exactly; with the linear tire (tire.contact = 2) the episodes of tireDynamicLoad above tire.staticLoad begun at a statistics sample">
      <Integer/></ScalarVariable>
    <ScalarVariable name="tire.flightTime" valueReference="89" causality="output" variability="discrete" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Time the wheel has spent in flight so far (tire.contact = 1; 0 with the linear tire): exact at each communication point in Co-Simulation; in Model Exchange updated at each event (every landing and every statistics sample)">
      <Real unit="s"/></ScalarVariable>
    <ScalarVariable name="suspension.limitHits" valueReference="86" causality="output" variability="discrete" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Number of times the suspension reached the end of its travel: the engagements of the bump and rebound stops, each located exactly; on a side without a stop (its stiffness 0) the episodes of suspensionDeflection beyond -suspension.travelLimit or suspension.reboundLimit begun at a statistics sample">
      <Integer/></ScalarVariable>

    <!-- Model Exchange: the continuous states, then their derivatives. A variable der(x) is the
         derivative of x (build.rs writes FMI's derivative index from the name); the order of
         the derivatives is the order of the state vector. dependsOn on a derivative names the
         states and inputs it depends on directly. -->
    <ScalarVariable name="state.bodyVelocity" valueReference="100" causality="local" variability="continuous" initial="calculated" description="Continuous state: the body velocity z2&apos; (unused, held, with body.source = 2: the top mount moves with strut.topVelocity)">
      <Real unit="m/s" nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.bodyDisplacement" valueReference="101" causality="local" variability="continuous" initial="calculated" description="Continuous state: the body displacement z2, or with body.source = 2 the top mount&apos;s (the integral of strut.topVelocity)">
      <Real unit="m" nominal="0.01"/></ScalarVariable>
    <ScalarVariable name="state.wheelVelocity" valueReference="102" causality="local" variability="continuous" initial="calculated" description="Continuous state: the wheel velocity z1&apos;">
      <Real unit="m/s" nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wheelDisplacement" valueReference="103" causality="local" variability="continuous" initial="calculated" description="Continuous state: the wheel displacement z1">
      <Real unit="m" nominal="0.01"/></ScalarVariable>
    <ScalarVariable name="state.roadNoise" valueReference="104" causality="local" variability="continuous" initial="calculated" description="Continuous state: the generated road&apos;s filtered noise zn, zg without the bump (roadSource = 2; held otherwise)">
      <Real unit="m" nominal="0.01"/></ScalarVariable>
    <ScalarVariable name="state.roadDisplacement" valueReference="105" causality="local" variability="continuous" initial="calculated" description="Continuous state: the road displacement integrated from road.velocity (roadSource = 3; held otherwise)">
      <Real unit="m" nominal="0.01"/></ScalarVariable>
    <ScalarVariable name="state.roadPosition" valueReference="106" causality="local" variability="continuous" initial="calculated" description="Continuous state: the wheel&apos;s position on the road, road.offset plus the distance travelled (its derivative is speed)">
      <Real unit="m" nominal="100"/></ScalarVariable>
    <ScalarVariable name="state.wk[1]" valueReference="107" causality="local" variability="continuous" initial="calculated" description="Continuous state 1 of the ISO 2631-1 Wk weighting filter of the body acceleration (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[2]" valueReference="108" causality="local" variability="continuous" initial="calculated" description="Continuous state 2 of the ISO 2631-1 Wk weighting filter of the body acceleration (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[3]" valueReference="109" causality="local" variability="continuous" initial="calculated" description="Continuous state 3 of the ISO 2631-1 Wk weighting filter of the body acceleration (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[4]" valueReference="110" causality="local" variability="continuous" initial="calculated" description="Continuous state 4 of the ISO 2631-1 Wk weighting filter of the body acceleration (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[5]" valueReference="111" causality="local" variability="continuous" initial="calculated" description="Continuous state 5 of the ISO 2631-1 Wk weighting filter of the body acceleration (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[6]" valueReference="112" causality="local" variability="continuous" initial="calculated" description="Continuous state 6 of the ISO 2631-1 Wk weighting filter of the body acceleration (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[7]" valueReference="113" causality="local" variability="continuous" initial="calculated" description="Continuous state 7 of the ISO 2631-1 Wk weighting filter of the body acceleration (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[8]" valueReference="114" causality="local" variability="continuous" initial="calculated" description="Continuous state 8 of the ISO 2631-1 Wk weighting filter of the body acceleration (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="der(state.bodyVelocity)" valueReference="120" causality="local" variability="continuous" initial="calculated" dependsOn="state.bodyVelocity state.bodyDisplacement state.wheelVelocity state.wheelDisplacement actuator.force" description="Time derivative of state.bodyVelocity">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="der(state.bodyDisplacement)" valueReference="121" causality="local" variability="continuous" initial="calculated" dependsOn="state.bodyVelocity strut.topVelocity" description="Time derivative of state.bodyDisplacement">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="der(state.wheelVelocity)" valueReference="122" causality="local" variability="continuous" initial="calculated" dependsOn="state.bodyVelocity state.bodyDisplacement state.wheelVelocity state.wheelDisplacement state.roadNoise state.roadDisplacement state.roadPosition zg strut.topVelocity actuator.force" description="Time derivative of state.wheelVelocity">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="der(state.wheelDisplacement)" valueReference="123" causality="local" variability="continuous" initial="calculated" dependsOn="state.wheelVelocity" description="Time derivative of state.wheelDisplacement">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="der(state.roadNoise)" valueReference="124" causality="local" variability="continuous" initial="calculated" dependsOn="state.roadNoise speed" description="Time derivative of state.roadNoise">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="der(state.roadDisplacement)" valueReference="125" causality="local" variability="continuous" initial="calculated" dependsOn="road.velocity" description="Time derivative of state.roadDisplacement">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="der(state.roadPosition)" valueReference="126" causality="local" variability="continuous" initial="calculated" dependsOn="speed" description="Time derivative of state.roadPosition">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="der(state.wk[1])" valueReference="127" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[2]" description="Time derivative of state.wk[1]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[2])" valueReference="128" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[1] state.wk[2] state.bodyVelocity state.bodyDisplacement state.wheelVelocity state.wheelDisplacement actuator.force" description="Time derivative of state.wk[2]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[3])" valueReference="129" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[4]" description="Time derivative of state.wk[3]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[4])" valueReference="130" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[1] state.wk[2] state.wk[3] state.wk[4] state.bodyVelocity state.bodyDisplacement state.wheelVelocity state.wheelDisplacement actuator.force" description="Time derivative of state.wk[4]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[5])" valueReference="131" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[6]" description="Time derivative of state.wk[5]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[6])" valueReference="132" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[3] state.wk[5] state.wk[6]" description="Time derivative of state.wk[6]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[7])" valueReference="133" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[8]" description="Time derivative of state.wk[7]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[8])" valueReference="134" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[5] state.wk[6] state.wk[7] state.wk[8]" description="Time derivative of state.wk[8]">
      <Real/></ScalarVariable>
  </ModelVariables>

  <!-- build.rs writes the ModelStructure from the variables: Outputs lists every output with
       its dependsOn (the inputs it depends on directly, by name; dependsOnKind as FMI's
       dependenciesKind), InitialUnknowns every output and calculatedParameter with its
       initiallyDependsOn. The attributes quantity (how an output is computed: "state", linear
       in the model's state; "sampled", from the statistics; "analytic", from the stationary
       covariance), dependsOn, dependsOnKind, initiallyDependsOn and field (where a parameter or
       input is kept in the Rust Settings) are this project's and do not reach the packaged
       file. -->
  <ModelStructure/>
</fmiModelDescription>

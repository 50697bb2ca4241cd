<?xml version="1.0" encoding="UTF-8"?>
<!-- The variable contract of VehicleBody.fmu: the one place where a name, value reference, unit,
     start value or causality is written. build.rs reads this file, checks it, computes the GUID
     as a digest of it (the placeholder below is replaced) and generates the Rust variable table. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="VehicleBody"
  guid="@GUID@"
  description="Rigid sprung body (heave, pitch, roll; small angles, linear) of the sightseeing vehicle of Li et al., driven by the dynamic forces of its four struts: with four QuarterCar corners (body.source = 2) the seven-degree-of-freedom vehicle. Stepped exactly, with the ISO 2631-1 comfort of a seat"
  author="QuarterCar developers"
  version="0.1.0"
  generationTool="quartercar build.rs"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <ModelExchange
    modelIdentifier="VehicleBody"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <CoSimulation
    modelIdentifier="VehicleBody"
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
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <!-- The vibration dose value's unit has a fractional exponent, which BaseUnit cannot hold. -->
    <Unit name="m/s1.75"/>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Errors: refused calls and values (always reported)"/>
    <Category name="logStatusWarning" description="Warnings: values accepted but worth attention"/>
    <Category name="logEvents" description="Information: events the model handles (the rigid body has none of its own: its corners' FMUs log theirs)"/>
    <Category name="logCalls" description="Information: each FMI call and what it did"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.005"/>

  <ModelVariables>
    <ScalarVariable name="mass" valueReference="1" causality="parameter" variability="fixed" field="body.mass_kg" description="Sprung mass of the whole vehicle, fully loaded: the paper's 970 kg plus 8 occupants of 60 kg">
      <Real unit="kg" start="1450" min="0.001" max="1e7"/></ScalarVariable>
    <ScalarVariable name="inertia.pitch" valueReference="2" causality="parameter" variability="fixed" field="body.pitch_inertia_kg_m2" description="Pitch moment of inertia about the centre of gravity: mass a b with a = 0.9 m, b = 1.35 m (the paper's mass distribution coefficient taken as 1)">
      <Real unit="kg.m2" start="1761.75" min="0.001" max="1e8"/></ScalarVariable>
    <ScalarVariable name="inertia.roll" valueReference="3" causality="parameter" variability="fixed" field="body.roll_inertia_kg_m2" description="Roll moment of inertia about the centre of gravity: our assumption, the paper gives none">
      <Real unit="kg.m2" start="600" min="0.001" max="1e8"/></ScalarVariable>
    <ScalarVariable name="cg.toFrontAxle" valueReference="4" causality="parameter" variability="fixed" field="body.cg_to_front_axle_m" description="a: distance from the centre of gravity forward to the front axle (the paper's 60 percent front axle load on its 2.25 m wheelbase); between 0 and the wheelbase">
      <Real unit="m" start="0.9" min="0" max="100"/></ScalarVariable>
    <ScalarVariable name="wheelbase" valueReference="5" causality="parameter" variability="fixed" field="body.wheelbase_m" description="L: distance from the front axle to the rear axle">
      <Real unit="m" start="2.25" min="0.001" max="100"/></ScalarVariable>
    <ScalarVariable name="track.front" valueReference="6" causality="parameter" variability="fixed" field="body.front_track_m" description="Front track: lateral distance between the front struts (the paper's Table 2)">
      <Real unit="m" start="1.32" min="0.001" max="100"/></ScalarVariable>
    <ScalarVariable name="track.rear" valueReference="7" causality="parameter" variability="fixed" field="body.rear_track_m" description="Rear track: lateral distance between the rear struts (the paper's Table 2)">
      <Real unit="m" start="1.37" min="0.001" max="100"/></ScalarVariable>
    <ScalarVariable name="seat.x" valueReference="8" causality="parameter" variability="fixed" field="body.seat_x_m" description="Seat position forward of the centre of gravity, where seat.acceleration and comfort.* are taken">
      <Real unit="m" start="0" min="-100" max="100"/></ScalarVariable>
    <ScalarVariable name="seat.y" valueReference="9" causality="parameter" variability="fixed" field="body.seat_y_m" description="Seat position to the left of the centre of gravity">
      <Real unit="m" start="0" min="-100" max="100"/></ScalarVariable>
    <ScalarVariable name="stats.interval" valueReference="10" causality="parameter" variability="fixed" field="stats_interval_s" description="Sampling interval of the comfort measures, on the FMU's own time grid (the paper's 0.005 s)">
      <Real unit="s" start="0.005" min="1e-6"/></ScalarVariable>
    <ScalarVariable name="stats.start" valueReference="11" causality="parameter" variability="fixed" field="stats_start_s" description="Time of the first comfort sample">
      <Real unit="s" start="0"/></ScalarVariable>
    <ScalarVariable name="returnWarnings" valueReference="14" causality="parameter" variability="tunable" field="return_warnings" description="false (the default): every call that computed what the FMU promises returns fmi2OK, and a result beyond what the model promises (pitch or roll past 0.25 rad, beyond the small angles of the linear rigid body, checked at each communication point and each event) is logged with status fmi2Warning under logStatusWarning, one an episode. true: the fmi2DoStep or fmi2NewDiscreteStates in which such an episode begins also returns fmi2Warning">
      <Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="sprungMass.front" valueReference="12" causality="calculatedParameter" variability="fixed" initial="calculated" initiallyDependsOn="mass cg.toFrontAxle wheelbase" description="Each front corner's share of the mass, mass (L - a) / (2 L): the m2 of a front QuarterCar corner, whose strut.staticForce is then this share's weight">
      <Real unit="kg"/></ScalarVariable>
    <ScalarVariable name="sprungMass.rear" valueReference="13" causality="calculatedParameter" variability="fixed" initial="calculated" initiallyDependsOn="mass cg.toFrontAxle wheelbase" description="Each rear corner's share of the mass, mass a / (2 L): the m2 of a rear QuarterCar corner">
      <Real unit="kg"/></ScalarVariable>
    <ScalarVariable name="frontLeft.force" valueReference="20" causality="input" variability="continuous" field="front_left_force_n" description="Upward dynamic force of the front left strut on the body (a QuarterCar corner's strut.force, gravity and the static load excluded); held, or ramped with its derivatives">
      <Real unit="N" start="0" min="-1e12" max="1e12"/></ScalarVariable>
    <ScalarVariable name="frontRight.force" valueReference="21" causality="input" variability="continuous" field="front_right_force_n" description="Upward dynamic force of the front right strut on the body (a QuarterCar corner's strut.force, gravity and the static load excluded); held, or ramped with its derivatives">
      <Real unit="N" start="0" min="-1e12" max="1e12"/></ScalarVariable>
    <ScalarVariable name="rearLeft.force" valueReference="22" causality="input" variability="continuous" field="rear_left_force_n" description="Upward dynamic force of the rear left strut on the body (a QuarterCar corner's strut.force, gravity and the static load excluded); held, or ramped with its derivatives">
      <Real unit="N" start="0" min="-1e12" max="1e12"/></ScalarVariable>
    <ScalarVariable name="rearRight.force" valueReference="23" causality="input" variability="continuous" field="rear_right_force_n" description="Upward dynamic force of the rear right strut on the body (a QuarterCar corner's strut.force, gravity and the static load excluded); held, or ramped with its derivatives">
      <Real unit="N" start="0" min="-1e12" max="1e12"/></ScalarVariable>
    <ScalarVariable name="frontLeft.velocity" valueReference="30" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="heaveVelocity pitchRate rollRate" dependsOnKind="fixed fixed fixed" initiallyDependsOn="" description="Vertical velocity of the body at the front left strut's top mount, heaveVelocity + x pitchRate + y rollRate: a QuarterCar corner's strut.topVelocity">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="frontRight.velocity" valueReference="31" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="heaveVelocity pitchRate rollRate" dependsOnKind="fixed fixed fixed" initiallyDependsOn="" description="Vertical velocity of the body at the front right strut's top mount, heaveVelocity + x pitchRate + y rollRate: a QuarterCar corner's strut.topVelocity">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="rearLeft.velocity" valueReference="32" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="heaveVelocity pitchRate rollRate" dependsOnKind="fixed fixed fixed" initiallyDependsOn="" description="Vertical velocity of the body at the rear left strut's top mount, heaveVelocity + x pitchRate + y rollRate: a QuarterCar corner's strut.topVelocity">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="rearRight.velocity" valueReference="33" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="heaveVelocity pitchRate rollRate" dependsOnKind="fixed fixed fixed" initiallyDependsOn="" description="Vertical velocity of the body at the rear right strut's top mount, heaveVelocity + x pitchRate + y rollRate: a QuarterCar corner's strut.topVelocity">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="frontLeft.displacement" valueReference="34" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="heave pitch roll" dependsOnKind="fixed fixed fixed" initiallyDependsOn="" description="Vertical displacement of the body at the front left strut's top mount from static equilibrium, heave + x pitch + y roll">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="frontRight.displacement" valueReference="35" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="heave pitch roll" dependsOnKind="fixed fixed fixed" initiallyDependsOn="" description="Vertical displacement of the body at the front right strut's top mount from static equilibrium, heave + x pitch + y roll">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="rearLeft.displacement" valueReference="36" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="heave pitch roll" dependsOnKind="fixed fixed fixed" initiallyDependsOn="" description="Vertical displacement of the body at the rear left strut's top mount from static equilibrium, heave + x pitch + y roll">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="rearRight.displacement" valueReference="37" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="heave pitch roll" dependsOnKind="fixed fixed fixed" initiallyDependsOn="" description="Vertical displacement of the body at the rear right strut's top mount from static equilibrium, heave + x pitch + y roll">
      <Real unit="m"/></ScalarVariable>
    <ScalarVariable name="heave" valueReference="40" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="" initiallyDependsOn="" description="Vertical displacement of the centre of gravity from static equilibrium, up">
      <Real unit="m" nominal="0.01"/></ScalarVariable>
    <ScalarVariable name="pitch" valueReference="41" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="" initiallyDependsOn="" description="Pitch angle, nose up (small angles)">
      <Real unit="rad" nominal="0.01"/></ScalarVariable>
    <ScalarVariable name="roll" valueReference="42" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="" initiallyDependsOn="" description="Roll angle, left side up (small angles)">
      <Real unit="rad" nominal="0.01"/></ScalarVariable>
    <ScalarVariable name="heaveVelocity" valueReference="43" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="" initiallyDependsOn="" description="Vertical velocity of the centre of gravity">
      <Real unit="m/s" nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="pitchRate" valueReference="44" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="" initiallyDependsOn="" description="Pitch rate">
      <Real unit="rad/s" nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="rollRate" valueReference="45" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="" initiallyDependsOn="" description="Roll rate">
      <Real unit="rad/s" nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="heaveAcceleration" valueReference="46" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="frontLeft.force frontRight.force rearLeft.force rearRight.force" dependsOnKind="fixed fixed fixed fixed" initiallyDependsOn="mass frontLeft.force frontRight.force rearLeft.force rearRight.force" description="Vertical acceleration of the centre of gravity: the sum of the corner forces over mass">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="pitchAcceleration" valueReference="47" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="frontLeft.force frontRight.force rearLeft.force rearRight.force" dependsOnKind="fixed fixed fixed fixed" initiallyDependsOn="inertia.pitch cg.toFrontAxle wheelbase frontLeft.force frontRight.force rearLeft.force rearRight.force" description="Pitch acceleration: the corner forces' moment about the lateral axis over inertia.pitch">
      <Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="rollAcceleration" valueReference="48" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="frontLeft.force frontRight.force rearLeft.force rearRight.force" dependsOnKind="fixed fixed fixed fixed" initiallyDependsOn="inertia.roll track.front track.rear frontLeft.force frontRight.force rearLeft.force rearRight.force" description="Roll acceleration: the corner forces' moment about the longitudinal axis over inertia.roll">
      <Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="seat.acceleration" valueReference="50" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="frontLeft.force frontRight.force rearLeft.force rearRight.force" dependsOnKind="fixed fixed fixed fixed" initiallyDependsOn="mass inertia.pitch inertia.roll cg.toFrontAxle wheelbase track.front track.rear seat.x seat.y frontLeft.force frontRight.force rearLeft.force rearRight.force" description="Vertical acceleration at the seat (seat.x, seat.y): heaveAcceleration + seat.x pitchAcceleration + seat.y rollAcceleration">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="comfort.weightedAcceleration" valueReference="51" causality="output" variability="continuous" initial="calculated" quantity="state" dependsOn="state.wk[5] state.wk[6] state.wk[7] state.wk[8]" dependsOnKind="constant constant constant constant" initiallyDependsOn="" description="Seat acceleration weighted by ISO 2631-1 Wk (vertical, seated)">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="comfort.weightedRms" valueReference="52" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="ISO 2631-1 frequency-weighted RMS seat acceleration aw over the samples so far">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="comfort.vdv" valueReference="53" causality="output" variability="continuous" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="ISO 2631-1 vibration dose value of the seat, (sum of aw^4 dt over the samples)^(1/4)">
      <Real unit="m/s1.75"/></ScalarVariable>
    <ScalarVariable name="comfort.class" valueReference="54" causality="output" variability="discrete" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="ISO 2631-1 Annex C comfort band of comfort.weightedRms: 1 below 0.315 m/s2 (not uncomfortable), 2 below 0.63, 3 below 1.0, 4 below 1.6, 5 below 2.5, 6 at or above 2.5 (extremely uncomfortable)">
      <Integer min="1" max="6"/></ScalarVariable>
    <ScalarVariable name="stats.sampleCount" valueReference="55" causality="output" variability="discrete" initial="calculated" quantity="sampled" dependsOn="" initiallyDependsOn="" description="Number of comfort samples taken so far">
      <Integer/></ScalarVariable>

    <!-- Model Exchange: heave, pitch, roll and their rates are the outputs of those names; the
         seat's Wk filter states follow, then every state's derivative. A variable der(x) is
         the derivative of x (build.rs writes FMI's derivative index from the name). -->
    <ScalarVariable name="state.wk[1]" valueReference="100" causality="local" variability="continuous" initial="calculated" description="Continuous state 1 of the seat acceleration's ISO 2631-1 Wk weighting filter (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[2]" valueReference="101" causality="local" variability="continuous" initial="calculated" description="Continuous state 2 of the seat acceleration's ISO 2631-1 Wk weighting filter (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[3]" valueReference="102" causality="local" variability="continuous" initial="calculated" description="Continuous state 3 of the seat acceleration's ISO 2631-1 Wk weighting filter (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[4]" valueReference="103" causality="local" variability="continuous" initial="calculated" description="Continuous state 4 of the seat acceleration's ISO 2631-1 Wk weighting filter (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[5]" valueReference="104" causality="local" variability="continuous" initial="calculated" description="Continuous state 5 of the seat acceleration's ISO 2631-1 Wk weighting filter (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[6]" valueReference="105" causality="local" variability="continuous" initial="calculated" description="Continuous state 6 of the seat acceleration's ISO 2631-1 Wk weighting filter (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[7]" valueReference="106" causality="local" variability="continuous" initial="calculated" description="Continuous state 7 of the seat acceleration's ISO 2631-1 Wk weighting filter (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="state.wk[8]" valueReference="107" causality="local" variability="continuous" initial="calculated" description="Continuous state 8 of the seat acceleration's ISO 2631-1 Wk weighting filter (four second-order sections, two states each)">
      <Real nominal="0.1"/></ScalarVariable>
    <ScalarVariable name="der(heave)" valueReference="120" causality="local" variability="continuous" initial="calculated" dependsOn="heaveVelocity" description="Time derivative of heave">
      <Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="der(pitch)" valueReference="121" causality="local" variability="continuous" initial="calculated" dependsOn="pitchRate" description="Time derivative of pitch">
      <Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="der(roll)" valueReference="122" causality="local" variability="continuous" initial="calculated" dependsOn="rollRate" description="Time derivative of roll">
      <Real unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="der(heaveVelocity)" valueReference="123" causality="local" variability="continuous" initial="calculated" dependsOn="frontLeft.force frontRight.force rearLeft.force rearRight.force" description="Time derivative of heaveVelocity">
      <Real unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="der(pitchRate)" valueReference="124" causality="local" variability="continuous" initial="calculated" dependsOn="frontLeft.force frontRight.force rearLeft.force rearRight.force" description="Time derivative of pitchRate">
      <Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="der(rollRate)" valueReference="125" causality="local" variability="continuous" initial="calculated" dependsOn="frontLeft.force frontRight.force rearLeft.force rearRight.force" description="Time derivative of rollRate">
      <Real unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="der(state.wk[1])" valueReference="126" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[2]" description="Time derivative of state.wk[1]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[2])" valueReference="127" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[1] state.wk[2] frontLeft.force frontRight.force rearLeft.force rearRight.force" description="Time derivative of state.wk[2]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[3])" valueReference="128" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[4]" description="Time derivative of state.wk[3]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[4])" valueReference="129" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[1] state.wk[2] state.wk[3] state.wk[4] frontLeft.force frontRight.force rearLeft.force rearRight.force" description="Time derivative of state.wk[4]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[5])" valueReference="130" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[6]" description="Time derivative of state.wk[5]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[6])" valueReference="131" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[3] state.wk[5] state.wk[6]" description="Time derivative of state.wk[6]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[7])" valueReference="132" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[8]" description="Time derivative of state.wk[7]">
      <Real/></ScalarVariable>
    <ScalarVariable name="der(state.wk[8])" valueReference="133" causality="local" variability="continuous" initial="calculated" dependsOn="state.wk[5] state.wk[6] state.wk[7] state.wk[8]" description="Time derivative of state.wk[8]">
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

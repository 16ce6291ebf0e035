<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Element" guid="{a5629971-3218-c206-f118-757899bcbfb7}" description="One torsional drivetrain element: speed-source or PI speed-controlled motor, shaft, load inertia or torque source" author="GearMesh developers" version="0.1.0" generationTool="GearMesh modelDescription 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Element" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid parameters, wrong calls, failed steps"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialization and step summaries"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.05" stepSize="0.00001"/>
  <ModelVariables>
    <ScalarVariable name="torque_in" valueReference="0" description="Torque on the element: driving an inertia, or taken from a PI motor by its shaft" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_in" valueReference="1" description="Speed a torque source's law reads (speed-proportional load)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_a" valueReference="2" description="Shaft: angle of side a" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_a" valueReference="3" description="Shaft: speed of side a" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_b" valueReference="4" description="Shaft: angle of side b" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_b" valueReference="5" description="Shaft: speed of side b" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="6" description="Angle of a motor or an inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="7" description="Speed of a motor or an inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="torque" valueReference="8" description="A shaft's torque from a to b, a torque source's torque, an inertia's load torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="command" valueReference="9" description="A PI motor's air-gap torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="element" valueReference="10" description="0 speed source, 1 PI motor, 2 shaft, 3 inertia, 4 torque source" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_ramp_start" valueReference="11" description="Motor speed STEP ramp: start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_from" valueReference="12" description="Motor speed STEP ramp: speed before" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_ramp_end" valueReference="13" description="Motor speed STEP ramp: end time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_to" valueReference="14" description="Motor speed STEP ramp: speed after" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="angle_offset" valueReference="15" description="Speed source: angle at t = 0 (added to the ramp's integral)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia" valueReference="16" description="PI motor or inertia: polar moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="kp" valueReference="17" description="PI motor: proportional gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ki" valueReference="18" description="PI motor: integral gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_limit" valueReference="19" description="PI motor: torque command limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="phi_start" valueReference="20" description="PI motor or inertia: initial angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w_start" valueReference="21" description="PI motor or inertia: initial speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="integral_start" valueReference="22" description="PI motor: initial integral of the speed error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness" valueReference="23" description="Shaft: torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="damping" valueReference="24" description="Shaft: torsional damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load_kind" valueReference="25" description="Inertia or torque source: 0 constant load_torque, 1 STEP ramp load_from to load_to, 2 load_coefficient*w" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load_torque" valueReference="26" description="Constant load torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load_ramp_start" valueReference="27" description="Load STEP ramp: start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load_from" valueReference="28" description="Load STEP ramp: torque before" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load_ramp_end" valueReference="29" description="Load STEP ramp: end time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load_to" valueReference="30" description="Load STEP ramp: torque after" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load_coefficient" valueReference="31" description="Speed-proportional load: torque per speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies="2 3 4 5 6"/>
      <Unknown index="10" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

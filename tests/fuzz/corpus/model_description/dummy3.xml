<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Dummy3"
    instantiationToken="{3c2a1b00-0000-4000-8000-00000000f3f3}" description="FMI 3.0 test FMU"
    generationTool="hand" variableNamingConvention="structured" someVendorAttribute="x">
  <CoSimulation modelIdentifier="Dummy3" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUState="true" canSerializeFMUState="true" maxOutputDerivativeOrder="0"
      providesIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="0.001" inverse="false"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Length" unit="m" min="0"/>
    <Int64Type name="Wide" max="9000000000"/>
    <EnumerationType name="Mode"><Item name="off" value="0"/><Item name="on" value="1"/></EnumerationType>
    <ClockType name="Tick"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logAll"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="u" valueReference="1" causality="input" start="0"/>
    <Float64 name="y" valueReference="2" causality="output" declaredType="Length" initial="exact" start="0">
      <Alias name="y_alias"/>
    </Float64>
    <UInt64 name="n" valueReference="3" causality="structuralParameter" variability="fixed" start="3"/>
    <Float64 name="a" valueReference="4" causality="parameter" variability="tunable" start="1 2 3">
      <Dimension valueReference="3"/>
    </Float64>
    <Boolean name="on" valueReference="5" causality="parameter" variability="fixed" start="true"/>
    <Int64 name="big" valueReference="6" causality="output" start="0"/>
    <String name="s" valueReference="7" causality="parameter" variability="fixed"><Start value="hello"/></String>
    <Int32 name="m" valueReference="8" causality="output">
      <Dimension start="2"/>
      <Dimension valueReference="3"/>
    </Int32>
    <Binary name="blob" valueReference="9" causality="local"/>
    <UInt8 name="level" valueReference="10" causality="parameter" variability="tunable" start="5"/>
    <Int64 name="wide" valueReference="11" causality="local" max="9000000000"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies="1 4" dependenciesKind="dependent constant"/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="8" dependencies="3"/>
    <InitialUnknown valueReference="2" dependencies="9"/>
  </ModelStructure>
</fmiModelDescription>

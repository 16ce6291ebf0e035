<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="GearMesh" guid="{8c85b71a-0b3a-eabb-3be8-89543e3c4f61}" description="Nonlinear spur gear-mesh dynamics: time-varying mesh stiffness, backlash and static transmission error with manufacturing errors" author="GearMesh developers" version="0.1.0" generationTool="GearMesh modelDescription 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="GearMesh" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid parameters, wrong calls, failed steps"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialization and step summaries"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.01" stepSize="0.0001"/>
  <ModelVariables>
    <ScalarVariable name="tau1" valueReference="0" description="Pinion shaft torque, driving: positive accelerates the pinion" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau2" valueReference="1" description="Gear shaft torque, load: positive decelerates the gear" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi1" valueReference="2" description="Pinion rotation angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="w1" valueReference="3" description="Pinion angular speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi2" valueReference="4" description="Gear rotation angle (positive in the driven sense)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="w2" valueReference="5" description="Gear angular speed (positive in the driven sense)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_force" valueReference="6" description="Mesh force along the line of action, k(psi)*g(x) + c*dx/dt; positive on the drive flank" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="dte" valueReference="7" description="Dynamic transmission error x = rb1*phi1 - rb2*phi2 - e(psi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dte_rate" valueReference="8" description="Rate of the dynamic transmission error dx/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_stiffness" valueReference="9" description="Mesh stiffness k(psi) at the current mesh phase" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="te" valueReference="10" description="Static transmission error e(psi) incl. runout and pitch deviations" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_phase" valueReference="11" description="Mesh phase psi = z1*phi1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_force_max" valueReference="12" description="Maximum mesh force within the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_force_min" valueReference="13" description="Minimum mesh force within the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_force_mean" valueReference="14" description="Time-averaged mesh force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="dte_max" valueReference="15" description="Maximum dynamic transmission error within the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dte_min" valueReference="16" description="Minimum dynamic transmission error within the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="time_separated" valueReference="17" description="Time spent with the teeth separated (|x| &lt;= b) within the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="time_back_contact" valueReference="18" description="Time spent in back-flank contact (x &lt; -b) within the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="contact_state" valueReference="19" description="Contact state at the end of the step: 1 drive flank, 0 separated, -1 back flank" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contact_losses" valueReference="20" description="Number of drive-flank separations within the last communication step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="back_impacts" valueReference="21" description="Number of back-flank impacts within the last communication step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="substeps" valueReference="22" description="Number of internal integration steps taken in the last communication step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="J1" valueReference="23" description="Pinion polar moment of inertia incl. hub and shaft share" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0000025"/>
    </ScalarVariable>
    <ScalarVariable name="J2" valueReference="24" description="Gear polar moment of inertia incl. hub and shaft share" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.00000535"/>
    </ScalarVariable>
    <ScalarVariable name="rb1" valueReference="25" description="Pinion base-circle radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.0135946"/>
    </ScalarVariable>
    <ScalarVariable name="rb2" valueReference="26" description="Gear base-circle radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.017673"/>
    </ScalarVariable>
    <ScalarVariable name="z1" valueReference="27" description="Pinion number of teeth (mesh phase psi = z1*phi1)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="z2" valueReference="28" description="Gear number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="26"/>
    </ScalarVariable>
    <ScalarVariable name="k_mean" valueReference="29" description="Mean mesh stiffness over one mesh cycle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="50000000"/>
    </ScalarVariable>
    <ScalarVariable name="k_harmonics" valueReference="30" description="Number of stiffness harmonics used (0..32)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="32" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[1]" valueReference="31" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[2]" valueReference="32" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[3]" valueReference="33" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[4]" valueReference="34" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[5]" valueReference="35" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[6]" valueReference="36" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[7]" valueReference="37" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[8]" valueReference="38" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[9]" valueReference="39" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[10]" valueReference="40" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[11]" valueReference="41" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[12]" valueReference="42" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[13]" valueReference="43" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[14]" valueReference="44" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[15]" valueReference="45" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[16]" valueReference="46" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[17]" valueReference="47" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[18]" valueReference="48" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[19]" valueReference="49" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[20]" valueReference="50" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[21]" valueReference="51" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[22]" valueReference="52" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[23]" valueReference="53" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[24]" valueReference="54" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[25]" valueReference="55" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[26]" valueReference="56" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[27]" valueReference="57" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[28]" valueReference="58" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[29]" valueReference="59" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[30]" valueReference="60" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[31]" valueReference="61" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_cos[32]" valueReference="62" description="Stiffness Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[1]" valueReference="63" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[2]" valueReference="64" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[3]" valueReference="65" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[4]" valueReference="66" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[5]" valueReference="67" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[6]" valueReference="68" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[7]" valueReference="69" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[8]" valueReference="70" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[9]" valueReference="71" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[10]" valueReference="72" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[11]" valueReference="73" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[12]" valueReference="74" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[13]" valueReference="75" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[14]" valueReference="76" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[15]" valueReference="77" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[16]" valueReference="78" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[17]" valueReference="79" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[18]" valueReference="80" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[19]" valueReference="81" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[20]" valueReference="82" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[21]" valueReference="83" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[22]" valueReference="84" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[23]" valueReference="85" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[24]" valueReference="86" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[25]" valueReference="87" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[26]" valueReference="88" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[27]" valueReference="89" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[28]" valueReference="90" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[29]" valueReference="91" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[30]" valueReference="92" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[31]" valueReference="93" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="k_sin[32]" valueReference="94" description="Stiffness Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_harmonics" valueReference="95" description="Number of TE harmonics used (0..32)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="32" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[1]" valueReference="96" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[2]" valueReference="97" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[3]" valueReference="98" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[4]" valueReference="99" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[5]" valueReference="100" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[6]" valueReference="101" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[7]" valueReference="102" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[8]" valueReference="103" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[9]" valueReference="104" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[10]" valueReference="105" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[11]" valueReference="106" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[12]" valueReference="107" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[13]" valueReference="108" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[14]" valueReference="109" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[15]" valueReference="110" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[16]" valueReference="111" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[17]" valueReference="112" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[18]" valueReference="113" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[19]" valueReference="114" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[20]" valueReference="115" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[21]" valueReference="116" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[22]" valueReference="117" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[23]" valueReference="118" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[24]" valueReference="119" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[25]" valueReference="120" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[26]" valueReference="121" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[27]" valueReference="122" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[28]" valueReference="123" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[29]" valueReference="124" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[30]" valueReference="125" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[31]" valueReference="126" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_cos[32]" valueReference="127" description="TE Fourier coefficient of cos(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[1]" valueReference="128" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[2]" valueReference="129" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[3]" valueReference="130" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[4]" valueReference="131" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[5]" valueReference="132" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[6]" valueReference="133" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[7]" valueReference="134" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[8]" valueReference="135" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[9]" valueReference="136" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[10]" valueReference="137" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[11]" valueReference="138" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[12]" valueReference="139" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[13]" valueReference="140" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[14]" valueReference="141" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[15]" valueReference="142" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[16]" valueReference="143" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[17]" valueReference="144" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[18]" valueReference="145" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[19]" valueReference="146" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[20]" valueReference="147" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[21]" valueReference="148" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[22]" valueReference="149" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[23]" valueReference="150" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[24]" valueReference="151" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[25]" valueReference="152" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[26]" valueReference="153" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[27]" valueReference="154" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[28]" valueReference="155" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[29]" valueReference="156" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[30]" valueReference="157" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[31]" valueReference="158" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="te_sin[32]" valueReference="159" description="TE Fourier coefficient of sin(n psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="runout1_amplitude" valueReference="160" description="Pinion once-per-revolution TE amplitude (runout along the line of action)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="runout1_phase" valueReference="161" description="Pinion runout phase: e1 = A1*cos(phi1 + phase1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="runout2_amplitude" valueReference="162" description="Gear once-per-revolution TE amplitude (runout along the line of action)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="runout2_phase" valueReference="163" description="Gear runout phase: e2 = A2*cos(phi1*z1/z2 + phase2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[1]" valueReference="164" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[2]" valueReference="165" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[3]" valueReference="166" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[4]" valueReference="167" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[5]" valueReference="168" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[6]" valueReference="169" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[7]" valueReference="170" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[8]" valueReference="171" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[9]" valueReference="172" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[10]" valueReference="173" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[11]" valueReference="174" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[12]" valueReference="175" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[13]" valueReference="176" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[14]" valueReference="177" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[15]" valueReference="178" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[16]" valueReference="179" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[17]" valueReference="180" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[18]" valueReference="181" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[19]" valueReference="182" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[20]" valueReference="183" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[21]" valueReference="184" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[22]" valueReference="185" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[23]" valueReference="186" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[24]" valueReference="187" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[25]" valueReference="188" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[26]" valueReference="189" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[27]" valueReference="190" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[28]" valueReference="191" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[29]" valueReference="192" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[30]" valueReference="193" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[31]" valueReference="194" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[32]" valueReference="195" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[33]" valueReference="196" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[34]" valueReference="197" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[35]" valueReference="198" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[36]" valueReference="199" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[37]" valueReference="200" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[38]" valueReference="201" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[39]" valueReference="202" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[40]" valueReference="203" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[41]" valueReference="204" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[42]" valueReference="205" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[43]" valueReference="206" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[44]" valueReference="207" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[45]" valueReference="208" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[46]" valueReference="209" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[47]" valueReference="210" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[48]" valueReference="211" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[49]" valueReference="212" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[50]" valueReference="213" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[51]" valueReference="214" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[52]" valueReference="215" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[53]" valueReference="216" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[54]" valueReference="217" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[55]" valueReference="218" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[56]" valueReference="219" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[57]" valueReference="220" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[58]" valueReference="221" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[59]" valueReference="222" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[60]" valueReference="223" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[61]" valueReference="224" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[62]" valueReference="225" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[63]" valueReference="226" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[64]" valueReference="227" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[65]" valueReference="228" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[66]" valueReference="229" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[67]" valueReference="230" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[68]" valueReference="231" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[69]" valueReference="232" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[70]" valueReference="233" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[71]" valueReference="234" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[72]" valueReference="235" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[73]" valueReference="236" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[74]" valueReference="237" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[75]" valueReference="238" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[76]" valueReference="239" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[77]" valueReference="240" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[78]" valueReference="241" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[79]" valueReference="242" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[80]" valueReference="243" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[81]" valueReference="244" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[82]" valueReference="245" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[83]" valueReference="246" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[84]" valueReference="247" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[85]" valueReference="248" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[86]" valueReference="249" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[87]" valueReference="250" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[88]" valueReference="251" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[89]" valueReference="252" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[90]" valueReference="253" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[91]" valueReference="254" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[92]" valueReference="255" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[93]" valueReference="256" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[94]" valueReference="257" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[95]" valueReference="258" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[96]" valueReference="259" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[97]" valueReference="260" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[98]" valueReference="261" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[99]" valueReference="262" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[100]" valueReference="263" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[101]" valueReference="264" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[102]" valueReference="265" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[103]" valueReference="266" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[104]" valueReference="267" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[105]" valueReference="268" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[106]" valueReference="269" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[107]" valueReference="270" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[108]" valueReference="271" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[109]" valueReference="272" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[110]" valueReference="273" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[111]" valueReference="274" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[112]" valueReference="275" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[113]" valueReference="276" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[114]" valueReference="277" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[115]" valueReference="278" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[116]" valueReference="279" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[117]" valueReference="280" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[118]" valueReference="281" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[119]" valueReference="282" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[120]" valueReference="283" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[121]" valueReference="284" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[122]" valueReference="285" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[123]" valueReference="286" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[124]" valueReference="287" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[125]" valueReference="288" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[126]" valueReference="289" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[127]" valueReference="290" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_dev[128]" valueReference="291" description="Position deviation of pinion tooth j along the line of action (cumulative pitch deviation); only the first z1 are used" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="backlash_half" valueReference="292" description="Half the backlash along the line of action, b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.000025"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="293" description="Mesh damping ratio zeta: c = 2*zeta*sqrt(k_mean*m_e)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_damping" valueReference="294" description="Mesh damping coefficient c, used when use_damping_ratio is false" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="use_damping_ratio" valueReference="295" description="Derive c from damping_ratio (true) or take mesh_damping (false)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="damping_in_backlash" valueReference="296" description="Damping acts inside the backlash gap too (true, as in the seed's eq. 9) or only in contact" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="phi1_start" valueReference="297" description="Initial pinion angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w1_start" valueReference="298" description="Initial pinion speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi2_start" valueReference="299" description="Initial gear angle (ignored when start_in_equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w2_start" valueReference="300" description="Initial gear speed (ignored when start_in_equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start_in_equilibrium" valueReference="301" description="Start at the static deflection under tau1 at the start phase, the pair turning rigidly at w1_start (same angular momentum)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="step_fraction_mesh" valueReference="302" description="Largest internal step as a fraction of the mesh period" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0001" max="0.25" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="step_fraction_natural" valueReference="303" description="Largest internal step as a fraction of the mesh's natural period" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0001" max="0.25" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="max_substeps" valueReference="304" description="Most internal steps allowed in one communication step (guards against a hang)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="shaft1_stiffness" valueReference="305" description="Stiffness of a shaft from the pinion to its drive side (phi1_drive, w1_drive), integrated with the pair: it adds k*(phi1_drive - phi1) + c*(w1_drive - w1) to tau1; 0: no shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shaft1_damping" valueReference="306" description="Damping of the pinion's shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shaft2_stiffness" valueReference="307" description="Stiffness of a shaft from the gear to its load side (phi2_load, w2_load), integrated with the pair: it adds k*(phi2 - phi2_load) + c*(w2 - w2_load) to tau2; 0: no shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shaft2_damping" valueReference="308" description="Damping of the gear's shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi1_drive" valueReference="309" description="Angle of the drive end of the pinion's shaft (a motor), positive in the driven sense" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w1_drive" valueReference="310" description="Speed of the drive end of the pinion's shaft" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi2_load" valueReference="311" description="Angle of the load end of the gear's shaft (a load, the next stage's pinion), positive in the driven sense" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w2_load" valueReference="312" description="Speed of the load end of the gear's shaft" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shaft1_torque" valueReference="313" description="Torque the pinion's shaft delivers to the pinion (its reaction on the drive); 0 without a shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="shaft2_torque" valueReference="314" description="Torque the gear delivers into its shaft (to the load or the next stage); 0 without a shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="314" dependencies="310 311"/>
      <Unknown index="315" dependencies="312 313"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

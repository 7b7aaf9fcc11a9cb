<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="road" guid="{44eb31c7-1ea5-28a5-66e8-179ba2a4033c}" description="Road elevation under up to ten wheels from a roughness PSD (Dodds &amp; Robson / ISO 8608)" version="0.1.0" generationTool="bridge-cosim fmi2-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="road" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m3/cycle">
      <BaseUnit m="3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events of the glue (initialization done)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="A" valueReference="0" description="Roughness coefficient of S(phi) = A (phi/phi0)^-w, phi0 = 1/(2 pi) cycle/m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/cycle" min="0" max="1" start="0.000005"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="1" description="Waviness exponent w" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000" max="1000000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="iso_class" valueReference="2" description="0 = use A; 1..8 = ISO 8608 class A..H" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="8" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="method" valueReference="3" description="1 = white noise through the first-order recursive filter (dissertation eq. 3.4); 2 = sum of cosines with random phases" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="length" valueReference="4" description="Length of the generated road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="256"/>
    </ScalarVariable>
    <ScalarVariable name="samples" valueReference="5" description="Number of sample intervals (spacing = length/samples)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="16777216" start="2048"/>
    </ScalarVariable>
    <ScalarVariable name="x_start" valueReference="6" description="Position of the first road sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="7" description="Seed of the random stream (&gt;= 0; ChaCha8)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tracks" valueReference="8" description="1 = one profile under both wheel tracks; 2 = independent left/right profiles" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="detrend" valueReference="9" description="Remove each track's least-squares line (the random walk of method 1 is not stationary)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="10" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="11" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="12" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[4]" valueReference="13" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[5]" valueReference="14" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[6]" valueReference="15" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[7]" valueReference="16" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[8]" valueReference="17" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[9]" valueReference="18" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[10]" valueReference="19" description="Wheel position along the road" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="z[1]" valueReference="20" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z[2]" valueReference="21" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z[3]" valueReference="22" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z[4]" valueReference="23" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z[5]" valueReference="24" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z[6]" valueReference="25" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z[7]" valueReference="26" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z[8]" valueReference="27" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z[9]" valueReference="28" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z[10]" valueReference="29" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

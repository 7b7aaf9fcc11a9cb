<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="road" instantiationToken="{4aefa104-0c46-fd06-dcb6-00b6002bd8fb}" description="Road elevation under up to ten wheels from a roughness PSD (Dodds &amp; Robson / ISO 8608)" version="0.1.0" generationTool="bridge-cosim fmi3-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="road" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m3/cycle">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events of the glue (initialization done)"/>
    <Category name="logStatusError" description="Calls that return fmi3Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="A" valueReference="0" description="Roughness coefficient of S(phi) = A (phi/phi0)^-w, phi0 = 1/(2 pi) cycle/m" causality="parameter" variability="fixed" initial="exact" unit="m3/cycle" min="0" max="1" start="0.000005"/>
    <Float64 name="w" valueReference="1" description="Waviness exponent w" causality="parameter" variability="fixed" initial="exact" min="-1000000" max="1000000" start="2"/>
    <Int32 name="iso_class" valueReference="2" description="0 = use A; 1..8 = ISO 8608 class A..H" causality="parameter" variability="fixed" initial="exact" min="0" max="8" start="0"/>
    <Int32 name="method" valueReference="3" description="1 = white noise through the first-order recursive filter (dissertation eq. 3.4); 2 = sum of cosines with random phases" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="length" valueReference="4" description="Length of the generated road" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="256"/>
    <Int32 name="samples" valueReference="5" description="Number of sample intervals (spacing = length/samples)" causality="parameter" variability="fixed" initial="exact" min="2" max="16777216" start="2048"/>
    <Float64 name="x_start" valueReference="6" description="Position of the first road sample" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Int32 name="seed" valueReference="7" description="Seed of the random stream (&gt;= 0; ChaCha8)" causality="parameter" variability="fixed" initial="exact" min="0" max="2147483647" start="0"/>
    <Int32 name="tracks" valueReference="8" description="1 = one profile under both wheel tracks; 2 = independent left/right profiles" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Boolean name="detrend" valueReference="9" description="Remove each track's least-squares line (the random walk of method 1 is not stationary)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="x[1]" valueReference="10" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[2]" valueReference="11" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[3]" valueReference="12" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[4]" valueReference="13" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[5]" valueReference="14" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[6]" valueReference="15" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[7]" valueReference="16" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[8]" valueReference="17" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[9]" valueReference="18" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[10]" valueReference="19" description="Wheel position along the road" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="z[1]" valueReference="20" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z[2]" valueReference="21" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z[3]" valueReference="22" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z[4]" valueReference="23" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z[5]" valueReference="24" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z[6]" valueReference="25" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z[7]" valueReference="26" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z[8]" valueReference="27" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z[9]" valueReference="28" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z[10]" valueReference="29" description="Road elevation under the wheel (up)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="time" valueReference="30" description="Simulation time (the independent variable)" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="22"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="25"/>
    <Output valueReference="26"/>
    <Output valueReference="27"/>
    <Output valueReference="28"/>
    <Output valueReference="29"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
  </ModelStructure>
</fmiModelDescription>

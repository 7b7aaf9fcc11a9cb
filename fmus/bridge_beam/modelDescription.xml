<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bridge_beam" guid="{bf736660-9638-2c05-0900-dad125dce3a8}" description="Simply supported Euler-Bernoulli beam by its exact modes under up to ten moving loads (y ignored), exact modal stepping" version="0.1.0" generationTool="bridge-cosim fmi2-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="bridge_beam" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events of the glue (initialization done)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="L" valueReference="0" description="Span (supports at x = 0 and x = L)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="25"/>
    </ScalarVariable>
    <ScalarVariable name="EI" valueReference="1" description="Bending rigidity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" min="0" max="1000000000000000000" start="85347000000"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="2" description="Mass per length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0" max="1000000000" start="2303"/>
    </ScalarVariable>
    <ScalarVariable name="zeta" valueReference="3" description="Modal damping ratio of every mode, in [0, 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="modes" valueReference="4" description="Number of modes kept (sin(n pi x / L), n = 1..modes)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="x_mon" valueReference="5" description="Monitor point along the span (default midspan of the default beam)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="12.5"/>
    </ScalarVariable>
    <ScalarVariable name="F[1]" valueReference="6" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[2]" valueReference="7" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[3]" valueReference="8" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[4]" valueReference="9" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[5]" valueReference="10" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[6]" valueReference="11" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[7]" valueReference="12" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[8]" valueReference="13" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[9]" valueReference="14" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[10]" valueReference="15" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="16" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="17" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="18" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[4]" valueReference="19" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[5]" valueReference="20" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[6]" valueReference="21" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[7]" valueReference="22" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[8]" valueReference="23" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[9]" valueReference="24" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[10]" valueReference="25" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[1]" valueReference="26" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[2]" valueReference="27" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[3]" valueReference="28" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[4]" valueReference="29" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[5]" valueReference="30" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[6]" valueReference="31" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[7]" valueReference="32" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[8]" valueReference="33" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[9]" valueReference="34" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[10]" valueReference="35" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w[1]" valueReference="36" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[2]" valueReference="37" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[3]" valueReference="38" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[4]" valueReference="39" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[5]" valueReference="40" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[6]" valueReference="41" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[7]" valueReference="42" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[8]" valueReference="43" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[9]" valueReference="44" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[10]" valueReference="45" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_mon" valueReference="46" description="Deflection at the monitor point (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="f[1]" valueReference="47" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[2]" valueReference="48" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[3]" valueReference="49" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[4]" valueReference="50" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[5]" valueReference="51" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[6]" valueReference="52" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[7]" valueReference="53" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[8]" valueReference="54" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[9]" valueReference="55" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[10]" valueReference="56" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

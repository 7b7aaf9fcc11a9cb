<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="bridge_beam" instantiationToken="{d28e3c19-4cca-6eb2-1305-ca380c35c5b1}" description="Simply supported Euler-Bernoulli beam by its exact modes under up to ten moving loads (y ignored), exact modal stepping" version="0.1.0" generationTool="bridge-cosim fmi3-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="bridge_beam" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="L" valueReference="0" description="Span (supports at x = 0 and x = L)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="25"/>
    <Float64 name="EI" valueReference="1" description="Bending rigidity" causality="parameter" variability="fixed" initial="exact" unit="N.m2" min="0" max="1000000000000000000" start="85347000000"/>
    <Float64 name="m" valueReference="2" description="Mass per length" causality="parameter" variability="fixed" initial="exact" unit="kg/m" min="0" max="1000000000" start="2303"/>
    <Float64 name="zeta" valueReference="3" description="Modal damping ratio of every mode, in [0, 1)" causality="parameter" variability="fixed" initial="exact" min="-1000000" max="1000000" start="0"/>
    <Int32 name="modes" valueReference="4" description="Number of modes kept (sin(n pi x / L), n = 1..modes)" causality="parameter" variability="fixed" initial="exact" min="1" max="1000" start="10"/>
    <Float64 name="x_mon" valueReference="5" description="Monitor point along the span (default midspan of the default beam)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="12.5"/>
    <Float64 name="F[1]" valueReference="6" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[2]" valueReference="7" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[3]" valueReference="8" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[4]" valueReference="9" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[5]" valueReference="10" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[6]" valueReference="11" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[7]" valueReference="12" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[8]" valueReference="13" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[9]" valueReference="14" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[10]" valueReference="15" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="x[1]" valueReference="16" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[2]" valueReference="17" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[3]" valueReference="18" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[4]" valueReference="19" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[5]" valueReference="20" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[6]" valueReference="21" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[7]" valueReference="22" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[8]" valueReference="23" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[9]" valueReference="24" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[10]" valueReference="25" description="Load position along the span (off the beam outside [0, L])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[1]" valueReference="26" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[2]" valueReference="27" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[3]" valueReference="28" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[4]" valueReference="29" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[5]" valueReference="30" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[6]" valueReference="31" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[7]" valueReference="32" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[8]" valueReference="33" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[9]" valueReference="34" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[10]" valueReference="35" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="w[1]" valueReference="36" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[2]" valueReference="37" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[3]" valueReference="38" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[4]" valueReference="39" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[5]" valueReference="40" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[6]" valueReference="41" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[7]" valueReference="42" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[8]" valueReference="43" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[9]" valueReference="44" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[10]" valueReference="45" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_mon" valueReference="46" description="Deflection at the monitor point (down)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="f[1]" valueReference="47" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[2]" valueReference="48" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[3]" valueReference="49" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[4]" valueReference="50" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[5]" valueReference="51" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[6]" valueReference="52" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[7]" valueReference="53" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[8]" valueReference="54" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[9]" valueReference="55" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[10]" valueReference="56" description="Natural frequencies (n pi / L)^2 sqrt(EI/m) / (2 pi) of the modes kept; 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="time" valueReference="57" description="Simulation time (the independent variable)" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="36"/>
    <Output valueReference="37"/>
    <Output valueReference="38"/>
    <Output valueReference="39"/>
    <Output valueReference="40"/>
    <Output valueReference="41"/>
    <Output valueReference="42"/>
    <Output valueReference="43"/>
    <Output valueReference="44"/>
    <Output valueReference="45"/>
    <Output valueReference="46"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
  </ModelStructure>
</fmiModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="bridge_plate" instantiationToken="{7b66f32d-49ca-b7f7-61a1-2a6572508a70}" description="Orthotropic Kirchhoff plate deck (x = 0, a simply supported; y = +-b/2 free) under up to ten moving loads, Levy modes and exact modal stepping" version="0.1.0" generationTool="bridge-cosim fmi3-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="bridge_plate" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
  <DefaultExperiment startTime="0" stopTime="3.5" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="a" valueReference="0" description="Span along x (simply supported edges x = 0 and x = a)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="34.29"/>
    <Float64 name="b" valueReference="1" description="Width along y (free edges y = -b/2 and y = +b/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="13.002768"/>
    <Float64 name="h" valueReference="2" description="Thickness (only the mass per area rho*h enters)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0.176784"/>
    <Float64 name="rho" valueReference="3" description="Density" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" min="0" max="1000000" start="2400.6345360755076"/>
    <Float64 name="Dx" valueReference="4" description="Flexural rigidity along the span" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000000000000" max="10000000000000000" start="3157022092.689666"/>
    <Float64 name="Dy" valueReference="5" description="Flexural rigidity across the span" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000000000000" max="10000000000000000" start="349123121.69533557"/>
    <Float64 name="H" valueReference="6" description="Torsional rigidity H = D1 + 2 Dxy" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000000000000" max="10000000000000000" start="23184486.916466948"/>
    <Float64 name="D1" valueReference="7" description="Poisson coupling rigidity (chapter V: nu_xy*Dy; default 0, since nu_xy*Dy &gt; H for the T-beam deck)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000000000000" max="10000000000000000" start="0"/>
    <Float64 name="nu_xy" valueReference="8" description="Poisson ratio; not used by the Levy plate (set D1 = nu_xy*Dy for chapter V), shared by both decks" causality="parameter" variability="fixed" initial="exact" min="-1000000" max="1000000" start="0.2"/>
    <Float64 name="zeta" valueReference="9" description="Modal damping ratio of every mode, 0 &lt;= zeta &lt; 1" causality="parameter" variability="fixed" initial="exact" min="-1000000" max="1000000" start="0"/>
    <Int32 name="modes_m" valueReference="10" description="Half-waves along the span kept, m = 1..modes_m" causality="parameter" variability="fixed" initial="exact" min="1" max="500" start="8"/>
    <Int32 name="modes_n" valueReference="11" description="Lateral modes kept per m (lowest in frequency, symmetric and antisymmetric together)" causality="parameter" variability="fixed" initial="exact" min="1" max="500" start="6"/>
    <Float64 name="x_mon" valueReference="12" description="Monitor point along the span (on the deck; default: centre of the default deck)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="17.145"/>
    <Float64 name="y_mon" valueReference="13" description="Monitor point across the deck from the centre line" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Boolean name="allow_negative_twist" valueReference="14" description="Accept D1 &gt; H (negative twisting rigidity Dxy) instead of refusing it" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="F[1]" valueReference="15" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[2]" valueReference="16" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[3]" valueReference="17" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[4]" valueReference="18" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[5]" valueReference="19" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[6]" valueReference="20" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[7]" valueReference="21" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[8]" valueReference="22" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[9]" valueReference="23" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[10]" valueReference="24" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="x[1]" valueReference="25" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[2]" valueReference="26" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[3]" valueReference="27" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[4]" valueReference="28" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[5]" valueReference="29" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[6]" valueReference="30" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[7]" valueReference="31" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[8]" valueReference="32" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[9]" valueReference="33" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[10]" valueReference="34" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[1]" valueReference="35" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[2]" valueReference="36" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[3]" valueReference="37" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[4]" valueReference="38" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[5]" valueReference="39" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[6]" valueReference="40" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[7]" valueReference="41" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[8]" valueReference="42" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[9]" valueReference="43" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[10]" valueReference="44" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="w[1]" valueReference="45" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[2]" valueReference="46" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[3]" valueReference="47" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[4]" valueReference="48" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[5]" valueReference="49" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[6]" valueReference="50" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[7]" valueReference="51" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[8]" valueReference="52" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[9]" valueReference="53" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[10]" valueReference="54" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_mon" valueReference="55" description="Deck deflection at the monitor point (down)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="f[1]" valueReference="56" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[2]" valueReference="57" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[3]" valueReference="58" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[4]" valueReference="59" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[5]" valueReference="60" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[6]" valueReference="61" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[7]" valueReference="62" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[8]" valueReference="63" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[9]" valueReference="64" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[10]" valueReference="65" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="Dxy" valueReference="66" description="Twisting rigidity Dxy = (H - D1)/2 of the plate rigidities" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.m"/>
    <Float64 name="time" valueReference="67" description="Simulation time (the independent variable)" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="45"/>
    <Output valueReference="46"/>
    <Output valueReference="47"/>
    <Output valueReference="48"/>
    <Output valueReference="49"/>
    <Output valueReference="50"/>
    <Output valueReference="51"/>
    <Output valueReference="52"/>
    <Output valueReference="53"/>
    <Output valueReference="54"/>
    <Output valueReference="55"/>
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
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
  </ModelStructure>
</fmiModelDescription>

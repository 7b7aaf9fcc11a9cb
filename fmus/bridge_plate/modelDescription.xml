<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bridge_plate" guid="{ec85eef5-cc28-1e39-dde3-578b0a151955}" description="Orthotropic Kirchhoff plate deck (x = 0, a simply supported; y = +-b/2 free) under up to ten moving loads, Levy modes and exact modal stepping" version="0.1.0" generationTool="bridge-cosim fmi2-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="bridge_plate" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events of the glue (initialization done)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3.5" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="0" description="Span along x (simply supported edges x = 0 and x = a)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="34.29"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="1" description="Width along y (free edges y = -b/2 and y = +b/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="13.002768"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="2" description="Thickness (only the mass per area rho*h enters)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0.176784"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="3" description="Density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" max="1000000" start="2400.6345360755076"/>
    </ScalarVariable>
    <ScalarVariable name="Dx" valueReference="4" description="Flexural rigidity along the span" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-10000000000000000" max="10000000000000000" start="3157022092.689666"/>
    </ScalarVariable>
    <ScalarVariable name="Dy" valueReference="5" description="Flexural rigidity across the span" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-10000000000000000" max="10000000000000000" start="349123121.69533557"/>
    </ScalarVariable>
    <ScalarVariable name="H" valueReference="6" description="Torsional rigidity H = D1 + 2 Dxy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-10000000000000000" max="10000000000000000" start="23184486.916466948"/>
    </ScalarVariable>
    <ScalarVariable name="D1" valueReference="7" description="Poisson coupling rigidity (chapter V: nu_xy*Dy; default 0, since nu_xy*Dy &gt; H for the T-beam deck)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-10000000000000000" max="10000000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="nu_xy" valueReference="8" description="Poisson ratio; not used by the Levy plate (set D1 = nu_xy*Dy for chapter V), shared by both decks" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000" max="1000000" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="zeta" valueReference="9" description="Modal damping ratio of every mode, 0 &lt;= zeta &lt; 1" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="modes_m" valueReference="10" description="Half-waves along the span kept, m = 1..modes_m" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="500" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="modes_n" valueReference="11" description="Lateral modes kept per m (lowest in frequency, symmetric and antisymmetric together)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="500" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="x_mon" valueReference="12" description="Monitor point along the span (on the deck; default: centre of the default deck)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="17.145"/>
    </ScalarVariable>
    <ScalarVariable name="y_mon" valueReference="13" description="Monitor point across the deck from the centre line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="allow_negative_twist" valueReference="14" description="Accept D1 &gt; H (negative twisting rigidity Dxy) instead of refusing it" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="F[1]" valueReference="15" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[2]" valueReference="16" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[3]" valueReference="17" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[4]" valueReference="18" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[5]" valueReference="19" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[6]" valueReference="20" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[7]" valueReference="21" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[8]" valueReference="22" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[9]" valueReference="23" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[10]" valueReference="24" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="25" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="26" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="27" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[4]" valueReference="28" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[5]" valueReference="29" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[6]" valueReference="30" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[7]" valueReference="31" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[8]" valueReference="32" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[9]" valueReference="33" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[10]" valueReference="34" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[1]" valueReference="35" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[2]" valueReference="36" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[3]" valueReference="37" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[4]" valueReference="38" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[5]" valueReference="39" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[6]" valueReference="40" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[7]" valueReference="41" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[8]" valueReference="42" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[9]" valueReference="43" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[10]" valueReference="44" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w[1]" valueReference="45" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[2]" valueReference="46" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[3]" valueReference="47" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[4]" valueReference="48" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[5]" valueReference="49" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[6]" valueReference="50" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[7]" valueReference="51" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[8]" valueReference="52" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[9]" valueReference="53" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[10]" valueReference="54" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_mon" valueReference="55" description="Deck deflection at the monitor point (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="f[1]" valueReference="56" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[2]" valueReference="57" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[3]" valueReference="58" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[4]" valueReference="59" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[5]" valueReference="60" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[6]" valueReference="61" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[7]" valueReference="62" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[8]" valueReference="63" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[9]" valueReference="64" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[10]" valueReference="65" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="Dxy" valueReference="66" description="Twisting rigidity Dxy = (H - D1)/2 of the plate rigidities" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="bridge_fe" instantiationToken="{4c07c5f6-d572-d661-b9e2-56de75b4b860}" description="Bridge deck by finite elements (orthotropic plate or T-beam slab with girders and diaphragms; x = 0, a simply supported; y = +-b/2 free) under up to ten moving loads, exact modal stepping" version="0.1.0" generationTool="bridge-cosim fmi3-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="bridge_fe" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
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
    <Float64 name="h" valueReference="2" description="Thickness (model 1: only the mass per area rho*h enters; model 2: slab thickness)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0.176784"/>
    <Float64 name="rho" valueReference="3" description="Density (model 2: of the concrete)" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" min="0" max="1000000" start="2400.6345360755076"/>
    <Float64 name="Dx" valueReference="4" description="Flexural rigidity along the span (model 1)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000000000000" max="10000000000000000" start="3157022092.689666"/>
    <Float64 name="Dy" valueReference="5" description="Flexural rigidity across the span (model 1)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000000000000" max="10000000000000000" start="349123121.69533557"/>
    <Float64 name="H" valueReference="6" description="Torsional rigidity H = D1 + 2 Dxy (model 1)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000000000000" max="10000000000000000" start="23184486.916466948"/>
    <Float64 name="D1" valueReference="7" description="Poisson coupling rigidity (model 1; default 0, since nu_xy*Dy &gt; H for the T-beam deck)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-10000000000000000" max="10000000000000000" start="0"/>
    <Float64 name="nu_xy" valueReference="8" description="Poisson ratio; not used (model 1 takes D1, model 2 its section's), shared with bridge_plate" causality="parameter" variability="fixed" initial="exact" min="-1000000" max="1000000" start="0.2"/>
    <Float64 name="zeta" valueReference="9" description="Modal damping ratio of every mode, 0 &lt;= zeta &lt; 1" causality="parameter" variability="fixed" initial="exact" min="-1000000" max="1000000" start="0"/>
    <Int32 name="modes_m" valueReference="10" description="Ignored (bridge_plate's half-waves along the span; here modes rules)" causality="parameter" variability="fixed" initial="exact" min="1" max="500" start="8"/>
    <Int32 name="modes_n" valueReference="11" description="Ignored (bridge_plate's lateral modes per half-wave; here modes rules)" causality="parameter" variability="fixed" initial="exact" min="1" max="500" start="6"/>
    <Float64 name="x_mon" valueReference="12" description="Monitor point along the span (on the deck; default: centre of the default deck)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="17.145"/>
    <Float64 name="y_mon" valueReference="13" description="Monitor point across the deck from the centre line" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Boolean name="allow_negative_twist" valueReference="14" description="Accept D1 &gt; H (negative twisting rigidity Dxy) instead of refusing it" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="model" valueReference="15" description="Structural model: 1 = orthotropic plate (BFS elements), 2 = T-beam (slab shell, eccentric girders and diaphragms)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="nx" valueReference="16" description="Elements along the span (model 2: a multiple of 10)" causality="parameter" variability="fixed" initial="exact" min="1" max="400" start="20"/>
    <Int32 name="ny" valueReference="17" description="Elements across the width (model 2: a multiple of 8)" causality="parameter" variability="fixed" initial="exact" min="1" max="400" start="8"/>
    <Int32 name="modes" valueReference="18" description="Modes kept, the lowest of the mesh" causality="parameter" variability="fixed" initial="exact" min="1" max="500" start="20"/>
    <Int32 name="girders" valueReference="19" description="Model 2: longitudinal girders, equally spaced at b/girders (the outer ones half a spacing from the edges)" causality="parameter" variability="fixed" initial="exact" min="1" max="100" start="4"/>
    <Float64 name="girder_width" valueReference="20" description="Model 2: girder web width" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0.21717"/>
    <Float64 name="girder_height" valueReference="21" description="Model 2: girder web height below the slab" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="1.9753579999999997"/>
    <Int32 name="diaphragms" valueReference="22" description="Model 2: transverse diaphragms, at x = (k + 1/2) a/diaphragms" causality="parameter" variability="fixed" initial="exact" min="1" max="100" start="5"/>
    <Float64 name="diaphragm_width" valueReference="23" description="Model 2: diaphragm web width" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0.21589999999999998"/>
    <Float64 name="diaphragm_height" valueReference="24" description="Model 2: diaphragm web height below the slab" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="1.064514"/>
    <Float64 name="E" valueReference="25" description="Model 2: Young's modulus of the concrete" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="0" max="10000000000000" start="24131650526.089264"/>
    <Float64 name="nu" valueReference="26" description="Model 2: Poisson's ratio of the concrete, in [0, 0.5)" causality="parameter" variability="fixed" initial="exact" min="-1000000" max="1000000" start="0.15"/>
    <Float64 name="F[1]" valueReference="27" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[2]" valueReference="28" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[3]" valueReference="29" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[4]" valueReference="30" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[5]" valueReference="31" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[6]" valueReference="32" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[7]" valueReference="33" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[8]" valueReference="34" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[9]" valueReference="35" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[10]" valueReference="36" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="x[1]" valueReference="37" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[2]" valueReference="38" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[3]" valueReference="39" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[4]" valueReference="40" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[5]" valueReference="41" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[6]" valueReference="42" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[7]" valueReference="43" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[8]" valueReference="44" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[9]" valueReference="45" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[10]" valueReference="46" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[1]" valueReference="47" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[2]" valueReference="48" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[3]" valueReference="49" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[4]" valueReference="50" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[5]" valueReference="51" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[6]" valueReference="52" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[7]" valueReference="53" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[8]" valueReference="54" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[9]" valueReference="55" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[10]" valueReference="56" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="w[1]" valueReference="57" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[2]" valueReference="58" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[3]" valueReference="59" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[4]" valueReference="60" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[5]" valueReference="61" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[6]" valueReference="62" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[7]" valueReference="63" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[8]" valueReference="64" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[9]" valueReference="65" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[10]" valueReference="66" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_mon" valueReference="67" description="Deck deflection at the monitor point (down)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="f[1]" valueReference="68" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[2]" valueReference="69" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[3]" valueReference="70" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[4]" valueReference="71" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[5]" valueReference="72" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[6]" valueReference="73" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[7]" valueReference="74" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[8]" valueReference="75" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[9]" valueReference="76" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[10]" valueReference="77" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="Dxy" valueReference="78" description="Twisting rigidity Dxy = (H - D1)/2 of the plate rigidities" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.m"/>
    <Float64 name="time" valueReference="79" description="Simulation time (the independent variable)" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="57"/>
    <Output valueReference="58"/>
    <Output valueReference="59"/>
    <Output valueReference="60"/>
    <Output valueReference="61"/>
    <Output valueReference="62"/>
    <Output valueReference="63"/>
    <Output valueReference="64"/>
    <Output valueReference="65"/>
    <Output valueReference="66"/>
    <Output valueReference="67"/>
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
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
  </ModelStructure>
</fmiModelDescription>

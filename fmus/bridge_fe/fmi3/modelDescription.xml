<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="bridge_fe" instantiationToken="{4ebfe3c0-e3bb-1c66-2545-45760d6ac0b9}" description="Bridge deck by finite elements (orthotropic plate or T-beam slab with girders and diaphragms; x = 0, a simply supported; y = +-b/2 free) under up to forty moving loads, exact modal stepping" version="0.1.0" generationTool="bridge-cosim fmi3-export" variableNamingConvention="structured">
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <Float64 name="F[11]" valueReference="37" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[12]" valueReference="38" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[13]" valueReference="39" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[14]" valueReference="40" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[15]" valueReference="41" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[16]" valueReference="42" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[17]" valueReference="43" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[18]" valueReference="44" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[19]" valueReference="45" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[20]" valueReference="46" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[21]" valueReference="47" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[22]" valueReference="48" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[23]" valueReference="49" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[24]" valueReference="50" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[25]" valueReference="51" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[26]" valueReference="52" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[27]" valueReference="53" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[28]" valueReference="54" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[29]" valueReference="55" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[30]" valueReference="56" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[31]" valueReference="57" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[32]" valueReference="58" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[33]" valueReference="59" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[34]" valueReference="60" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[35]" valueReference="61" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[36]" valueReference="62" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[37]" valueReference="63" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[38]" valueReference="64" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[39]" valueReference="65" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[40]" valueReference="66" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="x[1]" valueReference="67" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[2]" valueReference="68" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[3]" valueReference="69" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[4]" valueReference="70" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[5]" valueReference="71" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[6]" valueReference="72" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[7]" valueReference="73" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[8]" valueReference="74" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[9]" valueReference="75" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[10]" valueReference="76" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[11]" valueReference="77" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[12]" valueReference="78" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[13]" valueReference="79" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[14]" valueReference="80" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[15]" valueReference="81" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[16]" valueReference="82" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[17]" valueReference="83" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[18]" valueReference="84" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[19]" valueReference="85" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[20]" valueReference="86" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[21]" valueReference="87" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[22]" valueReference="88" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[23]" valueReference="89" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[24]" valueReference="90" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[25]" valueReference="91" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[26]" valueReference="92" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[27]" valueReference="93" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[28]" valueReference="94" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[29]" valueReference="95" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[30]" valueReference="96" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[31]" valueReference="97" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[32]" valueReference="98" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[33]" valueReference="99" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[34]" valueReference="100" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[35]" valueReference="101" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[36]" valueReference="102" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[37]" valueReference="103" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[38]" valueReference="104" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[39]" valueReference="105" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[40]" valueReference="106" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[1]" valueReference="107" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[2]" valueReference="108" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[3]" valueReference="109" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[4]" valueReference="110" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[5]" valueReference="111" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[6]" valueReference="112" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[7]" valueReference="113" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[8]" valueReference="114" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[9]" valueReference="115" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[10]" valueReference="116" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[11]" valueReference="117" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[12]" valueReference="118" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[13]" valueReference="119" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[14]" valueReference="120" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[15]" valueReference="121" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[16]" valueReference="122" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[17]" valueReference="123" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[18]" valueReference="124" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[19]" valueReference="125" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[20]" valueReference="126" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[21]" valueReference="127" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[22]" valueReference="128" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[23]" valueReference="129" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[24]" valueReference="130" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[25]" valueReference="131" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[26]" valueReference="132" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[27]" valueReference="133" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[28]" valueReference="134" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[29]" valueReference="135" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[30]" valueReference="136" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[31]" valueReference="137" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[32]" valueReference="138" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[33]" valueReference="139" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[34]" valueReference="140" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[35]" valueReference="141" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[36]" valueReference="142" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[37]" valueReference="143" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[38]" valueReference="144" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[39]" valueReference="145" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[40]" valueReference="146" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="w[1]" valueReference="147" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[2]" valueReference="148" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[3]" valueReference="149" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[4]" valueReference="150" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[5]" valueReference="151" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[6]" valueReference="152" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[7]" valueReference="153" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[8]" valueReference="154" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[9]" valueReference="155" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[10]" valueReference="156" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[11]" valueReference="157" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[12]" valueReference="158" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[13]" valueReference="159" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[14]" valueReference="160" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[15]" valueReference="161" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[16]" valueReference="162" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[17]" valueReference="163" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[18]" valueReference="164" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[19]" valueReference="165" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[20]" valueReference="166" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[21]" valueReference="167" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[22]" valueReference="168" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[23]" valueReference="169" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[24]" valueReference="170" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[25]" valueReference="171" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[26]" valueReference="172" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[27]" valueReference="173" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[28]" valueReference="174" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[29]" valueReference="175" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[30]" valueReference="176" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[31]" valueReference="177" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[32]" valueReference="178" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[33]" valueReference="179" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[34]" valueReference="180" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[35]" valueReference="181" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[36]" valueReference="182" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[37]" valueReference="183" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[38]" valueReference="184" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[39]" valueReference="185" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[40]" valueReference="186" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_mon" valueReference="187" description="Deck deflection at the monitor point (down)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="f[1]" valueReference="188" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[2]" valueReference="189" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[3]" valueReference="190" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[4]" valueReference="191" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[5]" valueReference="192" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[6]" valueReference="193" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[7]" valueReference="194" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[8]" valueReference="195" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[9]" valueReference="196" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[10]" valueReference="197" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="Dxy" valueReference="198" description="Twisting rigidity Dxy = (H - D1)/2 of the plate rigidities" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.m"/>
    <Float64 name="x_sec[1]" valueReference="199" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[2]" valueReference="200" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[3]" valueReference="201" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[4]" valueReference="202" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[5]" valueReference="203" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="y_sec[1]" valueReference="204" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[2]" valueReference="205" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[3]" valueReference="206" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[4]" valueReference="207" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[5]" valueReference="208" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="M_mon" valueReference="209" description="Bending moment of the whole cross-section at the monitor point (sagging +; static solution + dynamic modal part)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="V_mon" valueReference="210" description="Shear force of the whole cross-section at the monitor point (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="a_mon" valueReference="211" description="Vertical acceleration at the monitor point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="m_mon" valueReference="212" description="Bending moment per unit width -(Dx w_xx + D1 w_yy) at the monitor point (N.m/m, sagging +; modal sum, no static correction)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="w_sec[1]" valueReference="213" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[2]" valueReference="214" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[3]" valueReference="215" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[4]" valueReference="216" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[5]" valueReference="217" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="M_sec[1]" valueReference="218" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[2]" valueReference="219" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[3]" valueReference="220" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[4]" valueReference="221" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[5]" valueReference="222" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="V_sec[1]" valueReference="223" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[2]" valueReference="224" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[3]" valueReference="225" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[4]" valueReference="226" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[5]" valueReference="227" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="a_sec[1]" valueReference="228" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[2]" valueReference="229" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[3]" valueReference="230" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[4]" valueReference="231" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[5]" valueReference="232" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="time" valueReference="233" description="Simulation time (the independent variable)" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="147"/>
    <Output valueReference="148"/>
    <Output valueReference="149"/>
    <Output valueReference="150"/>
    <Output valueReference="151"/>
    <Output valueReference="152"/>
    <Output valueReference="153"/>
    <Output valueReference="154"/>
    <Output valueReference="155"/>
    <Output valueReference="156"/>
    <Output valueReference="157"/>
    <Output valueReference="158"/>
    <Output valueReference="159"/>
    <Output valueReference="160"/>
    <Output valueReference="161"/>
    <Output valueReference="162"/>
    <Output valueReference="163"/>
    <Output valueReference="164"/>
    <Output valueReference="165"/>
    <Output valueReference="166"/>
    <Output valueReference="167"/>
    <Output valueReference="168"/>
    <Output valueReference="169"/>
    <Output valueReference="170"/>
    <Output valueReference="171"/>
    <Output valueReference="172"/>
    <Output valueReference="173"/>
    <Output valueReference="174"/>
    <Output valueReference="175"/>
    <Output valueReference="176"/>
    <Output valueReference="177"/>
    <Output valueReference="178"/>
    <Output valueReference="179"/>
    <Output valueReference="180"/>
    <Output valueReference="181"/>
    <Output valueReference="182"/>
    <Output valueReference="183"/>
    <Output valueReference="184"/>
    <Output valueReference="185"/>
    <Output valueReference="186"/>
    <Output valueReference="187"/>
    <Output valueReference="209"/>
    <Output valueReference="210"/>
    <Output valueReference="211"/>
    <Output valueReference="212"/>
    <Output valueReference="213"/>
    <Output valueReference="214"/>
    <Output valueReference="215"/>
    <Output valueReference="216"/>
    <Output valueReference="217"/>
    <Output valueReference="218"/>
    <Output valueReference="219"/>
    <Output valueReference="220"/>
    <Output valueReference="221"/>
    <Output valueReference="222"/>
    <Output valueReference="223"/>
    <Output valueReference="224"/>
    <Output valueReference="225"/>
    <Output valueReference="226"/>
    <Output valueReference="227"/>
    <Output valueReference="228"/>
    <Output valueReference="229"/>
    <Output valueReference="230"/>
    <Output valueReference="231"/>
    <Output valueReference="232"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="232"/>
  </ModelStructure>
</fmiModelDescription>

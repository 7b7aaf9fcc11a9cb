<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="bridge_plate" instantiationToken="{7666ed36-c4eb-28d6-0578-73886739c367}" description="Orthotropic Kirchhoff plate deck (x = 0, a simply supported; y = +-b/2 free) under up to forty moving loads, Levy modes and exact modal stepping" version="0.1.0" generationTool="bridge-cosim fmi3-export" variableNamingConvention="structured">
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
    <Float64 name="F[11]" valueReference="25" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[12]" valueReference="26" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[13]" valueReference="27" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[14]" valueReference="28" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[15]" valueReference="29" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[16]" valueReference="30" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[17]" valueReference="31" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[18]" valueReference="32" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[19]" valueReference="33" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[20]" valueReference="34" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[21]" valueReference="35" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[22]" valueReference="36" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[23]" valueReference="37" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[24]" valueReference="38" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[25]" valueReference="39" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[26]" valueReference="40" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[27]" valueReference="41" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[28]" valueReference="42" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[29]" valueReference="43" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[30]" valueReference="44" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[31]" valueReference="45" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[32]" valueReference="46" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[33]" valueReference="47" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[34]" valueReference="48" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[35]" valueReference="49" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[36]" valueReference="50" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[37]" valueReference="51" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[38]" valueReference="52" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[39]" valueReference="53" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[40]" valueReference="54" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="x[1]" valueReference="55" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[2]" valueReference="56" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[3]" valueReference="57" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[4]" valueReference="58" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[5]" valueReference="59" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[6]" valueReference="60" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[7]" valueReference="61" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[8]" valueReference="62" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[9]" valueReference="63" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[10]" valueReference="64" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[11]" valueReference="65" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[12]" valueReference="66" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[13]" valueReference="67" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[14]" valueReference="68" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[15]" valueReference="69" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[16]" valueReference="70" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[17]" valueReference="71" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[18]" valueReference="72" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[19]" valueReference="73" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[20]" valueReference="74" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[21]" valueReference="75" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[22]" valueReference="76" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[23]" valueReference="77" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[24]" valueReference="78" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[25]" valueReference="79" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[26]" valueReference="80" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[27]" valueReference="81" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[28]" valueReference="82" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[29]" valueReference="83" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[30]" valueReference="84" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[31]" valueReference="85" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[32]" valueReference="86" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[33]" valueReference="87" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[34]" valueReference="88" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[35]" valueReference="89" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[36]" valueReference="90" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[37]" valueReference="91" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[38]" valueReference="92" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[39]" valueReference="93" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[40]" valueReference="94" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[1]" valueReference="95" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[2]" valueReference="96" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[3]" valueReference="97" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[4]" valueReference="98" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[5]" valueReference="99" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[6]" valueReference="100" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[7]" valueReference="101" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[8]" valueReference="102" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[9]" valueReference="103" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[10]" valueReference="104" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[11]" valueReference="105" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[12]" valueReference="106" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[13]" valueReference="107" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[14]" valueReference="108" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[15]" valueReference="109" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[16]" valueReference="110" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[17]" valueReference="111" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[18]" valueReference="112" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[19]" valueReference="113" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[20]" valueReference="114" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[21]" valueReference="115" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[22]" valueReference="116" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[23]" valueReference="117" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[24]" valueReference="118" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[25]" valueReference="119" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[26]" valueReference="120" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[27]" valueReference="121" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[28]" valueReference="122" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[29]" valueReference="123" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[30]" valueReference="124" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[31]" valueReference="125" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[32]" valueReference="126" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[33]" valueReference="127" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[34]" valueReference="128" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[35]" valueReference="129" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[36]" valueReference="130" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[37]" valueReference="131" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[38]" valueReference="132" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[39]" valueReference="133" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[40]" valueReference="134" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="w[1]" valueReference="135" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[2]" valueReference="136" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[3]" valueReference="137" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[4]" valueReference="138" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[5]" valueReference="139" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[6]" valueReference="140" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[7]" valueReference="141" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[8]" valueReference="142" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[9]" valueReference="143" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[10]" valueReference="144" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[11]" valueReference="145" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[12]" valueReference="146" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[13]" valueReference="147" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[14]" valueReference="148" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[15]" valueReference="149" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[16]" valueReference="150" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[17]" valueReference="151" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[18]" valueReference="152" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[19]" valueReference="153" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[20]" valueReference="154" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[21]" valueReference="155" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[22]" valueReference="156" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[23]" valueReference="157" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[24]" valueReference="158" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[25]" valueReference="159" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[26]" valueReference="160" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[27]" valueReference="161" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[28]" valueReference="162" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[29]" valueReference="163" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[30]" valueReference="164" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[31]" valueReference="165" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[32]" valueReference="166" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[33]" valueReference="167" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[34]" valueReference="168" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[35]" valueReference="169" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[36]" valueReference="170" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[37]" valueReference="171" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[38]" valueReference="172" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[39]" valueReference="173" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[40]" valueReference="174" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_mon" valueReference="175" description="Deck deflection at the monitor point (down)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="f[1]" valueReference="176" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[2]" valueReference="177" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[3]" valueReference="178" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[4]" valueReference="179" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[5]" valueReference="180" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[6]" valueReference="181" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[7]" valueReference="182" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[8]" valueReference="183" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[9]" valueReference="184" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[10]" valueReference="185" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="Dxy" valueReference="186" description="Twisting rigidity Dxy = (H - D1)/2 of the plate rigidities" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N.m"/>
    <Float64 name="x_sec[1]" valueReference="187" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[2]" valueReference="188" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[3]" valueReference="189" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[4]" valueReference="190" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[5]" valueReference="191" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="y_sec[1]" valueReference="192" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[2]" valueReference="193" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[3]" valueReference="194" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[4]" valueReference="195" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[5]" valueReference="196" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="M_mon" valueReference="197" description="Bending moment of the whole cross-section at the monitor point (sagging +; static solution + dynamic modal part)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="V_mon" valueReference="198" description="Shear force of the whole cross-section at the monitor point (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="a_mon" valueReference="199" description="Vertical acceleration at the monitor point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="m_mon" valueReference="200" description="Bending moment per unit width -(Dx w_xx + D1 w_yy) at the monitor point (N.m/m, sagging +; modal sum, no static correction)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="w_sec[1]" valueReference="201" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[2]" valueReference="202" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[3]" valueReference="203" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[4]" valueReference="204" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[5]" valueReference="205" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="M_sec[1]" valueReference="206" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[2]" valueReference="207" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[3]" valueReference="208" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[4]" valueReference="209" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[5]" valueReference="210" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="V_sec[1]" valueReference="211" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[2]" valueReference="212" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[3]" valueReference="213" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[4]" valueReference="214" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[5]" valueReference="215" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="a_sec[1]" valueReference="216" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[2]" valueReference="217" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[3]" valueReference="218" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[4]" valueReference="219" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[5]" valueReference="220" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="time" valueReference="221" description="Simulation time (the independent variable)" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="135"/>
    <Output valueReference="136"/>
    <Output valueReference="137"/>
    <Output valueReference="138"/>
    <Output valueReference="139"/>
    <Output valueReference="140"/>
    <Output valueReference="141"/>
    <Output valueReference="142"/>
    <Output valueReference="143"/>
    <Output valueReference="144"/>
    <Output valueReference="145"/>
    <Output valueReference="146"/>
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
    <Output valueReference="197"/>
    <Output valueReference="198"/>
    <Output valueReference="199"/>
    <Output valueReference="200"/>
    <Output valueReference="201"/>
    <Output valueReference="202"/>
    <Output valueReference="203"/>
    <Output valueReference="204"/>
    <Output valueReference="205"/>
    <Output valueReference="206"/>
    <Output valueReference="207"/>
    <Output valueReference="208"/>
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
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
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
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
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
  </ModelStructure>
</fmiModelDescription>

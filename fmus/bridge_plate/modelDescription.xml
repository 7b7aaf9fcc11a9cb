<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bridge_plate" guid="{6e00aafb-77b2-ebb1-a50d-45909a8c0aba}" description="Orthotropic Kirchhoff plate deck (x = 0, a simply supported; y = +-b/2 free) under up to forty moving loads, Levy modes and exact modal stepping" version="0.1.0" generationTool="bridge-cosim fmi2-export" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <ScalarVariable name="F[11]" valueReference="25" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[12]" valueReference="26" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[13]" valueReference="27" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[14]" valueReference="28" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[15]" valueReference="29" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[16]" valueReference="30" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[17]" valueReference="31" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[18]" valueReference="32" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[19]" valueReference="33" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[20]" valueReference="34" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[21]" valueReference="35" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[22]" valueReference="36" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[23]" valueReference="37" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[24]" valueReference="38" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[25]" valueReference="39" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[26]" valueReference="40" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[27]" valueReference="41" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[28]" valueReference="42" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[29]" valueReference="43" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[30]" valueReference="44" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[31]" valueReference="45" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[32]" valueReference="46" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[33]" valueReference="47" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[34]" valueReference="48" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[35]" valueReference="49" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[36]" valueReference="50" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[37]" valueReference="51" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[38]" valueReference="52" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[39]" valueReference="53" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F[40]" valueReference="54" description="Load (down), held over the communication step (linear with an input derivative); 0 when unconnected" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="55" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="56" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="57" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[4]" valueReference="58" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[5]" valueReference="59" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[6]" valueReference="60" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[7]" valueReference="61" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[8]" valueReference="62" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[9]" valueReference="63" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[10]" valueReference="64" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[11]" valueReference="65" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[12]" valueReference="66" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[13]" valueReference="67" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[14]" valueReference="68" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[15]" valueReference="69" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[16]" valueReference="70" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[17]" valueReference="71" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[18]" valueReference="72" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[19]" valueReference="73" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[20]" valueReference="74" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[21]" valueReference="75" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[22]" valueReference="76" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[23]" valueReference="77" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[24]" valueReference="78" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[25]" valueReference="79" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[26]" valueReference="80" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[27]" valueReference="81" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[28]" valueReference="82" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[29]" valueReference="83" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[30]" valueReference="84" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[31]" valueReference="85" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[32]" valueReference="86" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[33]" valueReference="87" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[34]" valueReference="88" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[35]" valueReference="89" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[36]" valueReference="90" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[37]" valueReference="91" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[38]" valueReference="92" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[39]" valueReference="93" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x[40]" valueReference="94" description="Load position along the span (off the deck outside [0, a])" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[1]" valueReference="95" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[2]" valueReference="96" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[3]" valueReference="97" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[4]" valueReference="98" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[5]" valueReference="99" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[6]" valueReference="100" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[7]" valueReference="101" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[8]" valueReference="102" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[9]" valueReference="103" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[10]" valueReference="104" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[11]" valueReference="105" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[12]" valueReference="106" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[13]" valueReference="107" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[14]" valueReference="108" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[15]" valueReference="109" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[16]" valueReference="110" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[17]" valueReference="111" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[18]" valueReference="112" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[19]" valueReference="113" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[20]" valueReference="114" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[21]" valueReference="115" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[22]" valueReference="116" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[23]" valueReference="117" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[24]" valueReference="118" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[25]" valueReference="119" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[26]" valueReference="120" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[27]" valueReference="121" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[28]" valueReference="122" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[29]" valueReference="123" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[30]" valueReference="124" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[31]" valueReference="125" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[32]" valueReference="126" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[33]" valueReference="127" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[34]" valueReference="128" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[35]" valueReference="129" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[36]" valueReference="130" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[37]" valueReference="131" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[38]" valueReference="132" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[39]" valueReference="133" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y[40]" valueReference="134" description="Load position across the deck from the centre line (off the deck beyond +-b/2)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w[1]" valueReference="135" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[2]" valueReference="136" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[3]" valueReference="137" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[4]" valueReference="138" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[5]" valueReference="139" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[6]" valueReference="140" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[7]" valueReference="141" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[8]" valueReference="142" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[9]" valueReference="143" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[10]" valueReference="144" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[11]" valueReference="145" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[12]" valueReference="146" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[13]" valueReference="147" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[14]" valueReference="148" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[15]" valueReference="149" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[16]" valueReference="150" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[17]" valueReference="151" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[18]" valueReference="152" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[19]" valueReference="153" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[20]" valueReference="154" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[21]" valueReference="155" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[22]" valueReference="156" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[23]" valueReference="157" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[24]" valueReference="158" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[25]" valueReference="159" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[26]" valueReference="160" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[27]" valueReference="161" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[28]" valueReference="162" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[29]" valueReference="163" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[30]" valueReference="164" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[31]" valueReference="165" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[32]" valueReference="166" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[33]" valueReference="167" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[34]" valueReference="168" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[35]" valueReference="169" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[36]" valueReference="170" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[37]" valueReference="171" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[38]" valueReference="172" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[39]" valueReference="173" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w[40]" valueReference="174" description="Deck deflection under the load (down; 0 off the deck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_mon" valueReference="175" description="Deck deflection at the monitor point (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="f[1]" valueReference="176" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[2]" valueReference="177" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[3]" valueReference="178" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[4]" valueReference="179" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[5]" valueReference="180" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[6]" valueReference="181" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[7]" valueReference="182" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[8]" valueReference="183" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[9]" valueReference="184" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="f[10]" valueReference="185" description="Natural frequencies of the modes kept, ascending; 0 beyond the modes kept" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="Dxy" valueReference="186" description="Twisting rigidity Dxy = (H - D1)/2 of the plate rigidities" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="x_sec[1]" valueReference="187" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="x_sec[2]" valueReference="188" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="x_sec[3]" valueReference="189" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="x_sec[4]" valueReference="190" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="x_sec[5]" valueReference="191" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="y_sec[1]" valueReference="192" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_sec[2]" valueReference="193" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_sec[3]" valueReference="194" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_sec[4]" valueReference="195" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y_sec[5]" valueReference="196" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="M_mon" valueReference="197" description="Bending moment of the whole cross-section at the monitor point (sagging +; static solution + dynamic modal part)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="V_mon" valueReference="198" description="Shear force of the whole cross-section at the monitor point (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="a_mon" valueReference="199" description="Vertical acceleration at the monitor point (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="m_mon" valueReference="200" description="Bending moment per unit width -(Dx w_xx + D1 w_yy) at the monitor point (N.m/m, sagging +; modal sum, no static correction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w_sec[1]" valueReference="201" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_sec[2]" valueReference="202" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_sec[3]" valueReference="203" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_sec[4]" valueReference="204" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_sec[5]" valueReference="205" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="M_sec[1]" valueReference="206" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_sec[2]" valueReference="207" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_sec[3]" valueReference="208" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_sec[4]" valueReference="209" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_sec[5]" valueReference="210" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="V_sec[1]" valueReference="211" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="V_sec[2]" valueReference="212" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="V_sec[3]" valueReference="213" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="V_sec[4]" valueReference="214" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="V_sec[5]" valueReference="215" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="a_sec[1]" valueReference="216" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_sec[2]" valueReference="217" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_sec[3]" valueReference="218" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_sec[4]" valueReference="219" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_sec[5]" valueReference="220" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="bridge_beam" instantiationToken="{92994f90-5c84-dc8b-067b-89a19b10327c}" description="Euler-Bernoulli beam of 1 to 3 spans (simply supported ends, continuous over interior supports) by its exact modes under up to forty moving loads (y ignored), exact modal stepping" version="0.1.0" generationTool="bridge-cosim fmi3-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="bridge_beam" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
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
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="L" valueReference="0" description="Span (supports at x = 0 and x = L)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="25"/>
    <Float64 name="EI" valueReference="1" description="Bending rigidity" causality="parameter" variability="fixed" initial="exact" unit="N.m2" min="0" max="1000000000000000000" start="85347000000"/>
    <Float64 name="m" valueReference="2" description="Mass per length" causality="parameter" variability="fixed" initial="exact" unit="kg/m" min="0" max="1000000000" start="2303"/>
    <Float64 name="zeta" valueReference="3" description="Modal damping ratio of every mode, in [0, 1)" causality="parameter" variability="fixed" initial="exact" min="-1000000" max="1000000" start="0"/>
    <Int32 name="modes" valueReference="4" description="Number of modes kept (sin(n pi x / L), n = 1..modes)" causality="parameter" variability="fixed" initial="exact" min="1" max="1000" start="10"/>
    <Float64 name="x_mon" valueReference="5" description="Monitor point along the beam (negative: midspan of the first span, L/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Int32 name="spans" valueReference="6" description="Number of spans, 1 to 3 (continuous over interior supports at L and L + L2)" causality="parameter" variability="fixed" initial="exact" min="1" max="3" start="1"/>
    <Float64 name="L2" valueReference="7" description="Length of the second span (spans &gt;= 2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="25"/>
    <Float64 name="L3" valueReference="8" description="Length of the third span (spans = 3)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="25"/>
    <Float64 name="F[1]" valueReference="9" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[2]" valueReference="10" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[3]" valueReference="11" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[4]" valueReference="12" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[5]" valueReference="13" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[6]" valueReference="14" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[7]" valueReference="15" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[8]" valueReference="16" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[9]" valueReference="17" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[10]" valueReference="18" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[11]" valueReference="19" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[12]" valueReference="20" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[13]" valueReference="21" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[14]" valueReference="22" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[15]" valueReference="23" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[16]" valueReference="24" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[17]" valueReference="25" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[18]" valueReference="26" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[19]" valueReference="27" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[20]" valueReference="28" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[21]" valueReference="29" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[22]" valueReference="30" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[23]" valueReference="31" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[24]" valueReference="32" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[25]" valueReference="33" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[26]" valueReference="34" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[27]" valueReference="35" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[28]" valueReference="36" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[29]" valueReference="37" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[30]" valueReference="38" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[31]" valueReference="39" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[32]" valueReference="40" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[33]" valueReference="41" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[34]" valueReference="42" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[35]" valueReference="43" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[36]" valueReference="44" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[37]" valueReference="45" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[38]" valueReference="46" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[39]" valueReference="47" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="F[40]" valueReference="48" description="Load (down), held over the communication step; 0 when unconnected" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="x[1]" valueReference="49" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[2]" valueReference="50" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[3]" valueReference="51" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[4]" valueReference="52" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[5]" valueReference="53" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[6]" valueReference="54" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[7]" valueReference="55" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[8]" valueReference="56" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[9]" valueReference="57" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[10]" valueReference="58" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[11]" valueReference="59" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[12]" valueReference="60" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[13]" valueReference="61" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[14]" valueReference="62" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[15]" valueReference="63" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[16]" valueReference="64" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[17]" valueReference="65" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[18]" valueReference="66" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[19]" valueReference="67" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[20]" valueReference="68" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[21]" valueReference="69" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[22]" valueReference="70" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[23]" valueReference="71" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[24]" valueReference="72" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[25]" valueReference="73" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[26]" valueReference="74" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[27]" valueReference="75" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[28]" valueReference="76" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[29]" valueReference="77" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[30]" valueReference="78" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[31]" valueReference="79" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[32]" valueReference="80" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[33]" valueReference="81" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[34]" valueReference="82" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[35]" valueReference="83" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[36]" valueReference="84" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[37]" valueReference="85" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[38]" valueReference="86" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[39]" valueReference="87" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="x[40]" valueReference="88" description="Load position along the beam (off the beam outside [0, L + L2 + L3])" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[1]" valueReference="89" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[2]" valueReference="90" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[3]" valueReference="91" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[4]" valueReference="92" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[5]" valueReference="93" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[6]" valueReference="94" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[7]" valueReference="95" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[8]" valueReference="96" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[9]" valueReference="97" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[10]" valueReference="98" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[11]" valueReference="99" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[12]" valueReference="100" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[13]" valueReference="101" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[14]" valueReference="102" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[15]" valueReference="103" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[16]" valueReference="104" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[17]" valueReference="105" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[18]" valueReference="106" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[19]" valueReference="107" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[20]" valueReference="108" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[21]" valueReference="109" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[22]" valueReference="110" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[23]" valueReference="111" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[24]" valueReference="112" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[25]" valueReference="113" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[26]" valueReference="114" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[27]" valueReference="115" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[28]" valueReference="116" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[29]" valueReference="117" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[30]" valueReference="118" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[31]" valueReference="119" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[32]" valueReference="120" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[33]" valueReference="121" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[34]" valueReference="122" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[35]" valueReference="123" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[36]" valueReference="124" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[37]" valueReference="125" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[38]" valueReference="126" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[39]" valueReference="127" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="y[40]" valueReference="128" description="Load position across (not read: kept so the beam swaps with the decks)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="w[1]" valueReference="129" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[2]" valueReference="130" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[3]" valueReference="131" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[4]" valueReference="132" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[5]" valueReference="133" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[6]" valueReference="134" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[7]" valueReference="135" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[8]" valueReference="136" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[9]" valueReference="137" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[10]" valueReference="138" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[11]" valueReference="139" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[12]" valueReference="140" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[13]" valueReference="141" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[14]" valueReference="142" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[15]" valueReference="143" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[16]" valueReference="144" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[17]" valueReference="145" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[18]" valueReference="146" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[19]" valueReference="147" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[20]" valueReference="148" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[21]" valueReference="149" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[22]" valueReference="150" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[23]" valueReference="151" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[24]" valueReference="152" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[25]" valueReference="153" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[26]" valueReference="154" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[27]" valueReference="155" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[28]" valueReference="156" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[29]" valueReference="157" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[30]" valueReference="158" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[31]" valueReference="159" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[32]" valueReference="160" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[33]" valueReference="161" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[34]" valueReference="162" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[35]" valueReference="163" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[36]" valueReference="164" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[37]" valueReference="165" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[38]" valueReference="166" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[39]" valueReference="167" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w[40]" valueReference="168" description="Deflection under the load (down; 0 off the beam)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_mon" valueReference="169" description="Deflection at the monitor point (down)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="f[1]" valueReference="170" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[2]" valueReference="171" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[3]" valueReference="172" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[4]" valueReference="173" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[5]" valueReference="174" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[6]" valueReference="175" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[7]" valueReference="176" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[8]" valueReference="177" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[9]" valueReference="178" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f[10]" valueReference="179" description="Natural frequencies beta^2 sqrt(EI/m) / (2 pi) of the modes kept (one span: beta = n pi / L); 0 beyond them" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="x_sec[1]" valueReference="180" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[2]" valueReference="181" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[3]" valueReference="182" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[4]" valueReference="183" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="x_sec[5]" valueReference="184" description="Section for the load effects, along the span (negative: unused, outputs 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="-1"/>
    <Float64 name="y_sec[1]" valueReference="185" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[2]" valueReference="186" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[3]" valueReference="187" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[4]" valueReference="188" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="y_sec[5]" valueReference="189" description="Point of the section across the deck, for w_sec and a_sec (plate decks)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="M_mon" valueReference="190" description="Bending moment of the whole cross-section at the monitor point (sagging +; static solution + dynamic modal part)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="V_mon" valueReference="191" description="Shear force of the whole cross-section at the monitor point (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="a_mon" valueReference="192" description="Vertical acceleration at the monitor point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="w_sec[1]" valueReference="193" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[2]" valueReference="194" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[3]" valueReference="195" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[4]" valueReference="196" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="w_sec[5]" valueReference="197" description="Deflection at the section point (down; 0 when unused)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="M_sec[1]" valueReference="198" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[2]" valueReference="199" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[3]" valueReference="200" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[4]" valueReference="201" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="M_sec[5]" valueReference="202" description="Bending moment of the whole cross-section at the section (sagging +)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="V_sec[1]" valueReference="203" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[2]" valueReference="204" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[3]" valueReference="205" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[4]" valueReference="206" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="V_sec[5]" valueReference="207" description="Shear force of the whole cross-section at the section (dM/dx, just left of it)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="a_sec[1]" valueReference="208" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[2]" valueReference="209" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[3]" valueReference="210" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[4]" valueReference="211" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="a_sec[5]" valueReference="212" description="Vertical acceleration at the section point (down)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="time" valueReference="213" description="Simulation time (the independent variable)" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="129"/>
    <Output valueReference="130"/>
    <Output valueReference="131"/>
    <Output valueReference="132"/>
    <Output valueReference="133"/>
    <Output valueReference="134"/>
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
    <Output valueReference="190"/>
    <Output valueReference="191"/>
    <Output valueReference="192"/>
    <Output valueReference="193"/>
    <Output valueReference="194"/>
    <Output valueReference="195"/>
    <Output valueReference="196"/>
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
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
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
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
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
  </ModelStructure>
</fmiModelDescription>

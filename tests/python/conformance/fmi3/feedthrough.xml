<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="feedthrough" instantiationToken="{5b2f7d0e-conformance-feedthrough}" generationTool="hand-written C (bridge-cosim conformance tests)">
  <CoSimulation modelIdentifier="feedthrough" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions>
    <EnumerationType name="Option">
      <Item name="one" value="1"/>
      <Item name="two" value="2"/>
      <Item name="three" value="3"/>
    </EnumerationType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000" causality="independent" variability="continuous"/>
    <Float64 name="real_in" valueReference="0" causality="input" variability="continuous" start="0"/>
    <Float64 name="real_out" valueReference="1" causality="output" variability="continuous"/>
    <Int32 name="int_in" valueReference="2" causality="input" variability="discrete" start="0"/>
    <Int32 name="int_out" valueReference="3" causality="output" variability="discrete"/>
    <Boolean name="bool_in" valueReference="4" causality="input" variability="discrete" start="false"/>
    <Boolean name="bool_out" valueReference="5" causality="output" variability="discrete"/>
    <String name="string_in" valueReference="6" causality="input" variability="discrete"><Start value=""/></String>
    <String name="string_out" valueReference="7" causality="output" variability="discrete"/>
    <Enumeration name="enum_in" valueReference="8" declaredType="Option" causality="input" variability="discrete" start="1"/>
    <Enumeration name="enum_out" valueReference="9" declaredType="Option" causality="output" variability="discrete"/>
    <String name="label" valueReference="10" causality="parameter" variability="fixed"><Start value="ft"/></String>
    <Binary name="binary_in" valueReference="11" causality="input" variability="discrete"><Start value=""/></Binary>
    <Binary name="binary_out" valueReference="12" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="0"/>
    <Output valueReference="3" dependencies="2"/>
    <Output valueReference="5" dependencies="4"/>
    <Output valueReference="7" dependencies="6"/>
    <Output valueReference="9" dependencies="8"/>
    <Output valueReference="12" dependencies="11"/>
    <InitialUnknown valueReference="1" dependencies="0"/>
    <InitialUnknown valueReference="3" dependencies="2"/>
    <InitialUnknown valueReference="5" dependencies="4"/>
    <InitialUnknown valueReference="7" dependencies="6 10"/>
    <InitialUnknown valueReference="9" dependencies="8"/>
    <InitialUnknown valueReference="12" dependencies="11"/>
  </ModelStructure>
</fmiModelDescription>

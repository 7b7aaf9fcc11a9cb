<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="source" instantiationToken="{5b2f7d0e-conformance-source}" generationTool="hand-written C (bridge-cosim conformance tests)">
  <CoSimulation modelIdentifier="source" canHandleVariableCommunicationStepSize="true"/>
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
    <Float64 name="real_out" valueReference="1" causality="output" variability="continuous"/>
    <Int32 name="int_out" valueReference="3" causality="output" variability="discrete"/>
    <Boolean name="bool_out" valueReference="5" causality="output" variability="discrete"/>
    <String name="string_out" valueReference="7" causality="output" variability="discrete"/>
    <Enumeration name="enum_out" valueReference="9" declaredType="Option" causality="output" variability="discrete"/>
    <Binary name="binary_out" valueReference="12" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="3" dependencies=""/>
    <InitialUnknown valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="12" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>

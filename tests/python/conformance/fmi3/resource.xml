<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="resource" instantiationToken="{5b2f7d0e-conformance-resource}" generationTool="hand-written C (bridge-cosim conformance tests)">
  <CoSimulation modelIdentifier="resource" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000" causality="independent" variability="continuous"/>
    <Int32 name="y" valueReference="0" causality="output" variability="discrete" description="the code of the first character of the resource file"/>
    <String name="file" valueReference="1" causality="parameter" variability="fixed"><Start value="y.txt"/></String>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="1"/>
  </ModelStructure>
</fmiModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="arrays" instantiationToken="{5b2f7d0e-conformance-arrays}" generationTool="hand-written C (bridge-cosim conformance tests)">
  <CoSimulation modelIdentifier="arrays" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000" causality="independent" variability="continuous"/>
    <Float64 name="K" valueReference="1" causality="parameter" variability="fixed" start="1 2 3 4 5 6"><Dimension start="2"/><Dimension start="3"/></Float64>
    <Float64 name="u" valueReference="2" causality="input" variability="continuous" start="1 0.5 0.25"><Dimension start="3"/></Float64>
    <Float64 name="y" valueReference="3" causality="output" variability="continuous"><Dimension start="2"/></Float64>
    <Float64 name="x" valueReference="4" causality="output" variability="continuous" initial="exact" start="0 0"><Dimension start="2"/></Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="2"/>
    <Output valueReference="4" dependencies=""/>
    <InitialUnknown valueReference="3" dependencies="2"/>
  </ModelStructure>
</fmiModelDescription>

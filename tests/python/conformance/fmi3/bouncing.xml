<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="bouncing" instantiationToken="{5b2f7d0e-conformance-bouncing}" generationTool="hand-written C (bridge-cosim conformance tests)">
  <CoSimulation modelIdentifier="bouncing" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000" causality="independent" variability="continuous"/>
    <Float64 name="h" valueReference="0" causality="output" variability="continuous" initial="exact" start="1" description="height"/>
    <Float64 name="v" valueReference="1" causality="output" variability="continuous" initial="exact" start="0" description="velocity"/>
    <Float64 name="g" valueReference="2" causality="parameter" variability="fixed" start="-9.81"/>
    <Float64 name="e" valueReference="3" causality="parameter" variability="tunable" start="0.7" description="coefficient of restitution"/>
    <Int32 name="bounces" valueReference="4" causality="output" variability="discrete" initial="exact" start="0"/>
    <Float64 name="v_min" valueReference="5" causality="parameter" variability="fixed" start="0.1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="stair" instantiationToken="{5b2f7d0e-conformance-stair}" generationTool="hand-written C (bridge-cosim conformance tests)">
  <CoSimulation modelIdentifier="stair" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000" causality="independent" variability="continuous"/>
    <Int32 name="counter" valueReference="0" causality="output" variability="discrete" initial="exact" start="0"/>
    <Float64 name="period" valueReference="1" causality="parameter" variability="fixed" start="0.25"/>
    <Int32 name="stop_at" valueReference="2" causality="parameter" variability="fixed" start="7" description="the counter value that ends the simulation"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="bouncing" guid="{5b2f7d0e-conformance-bouncing}" generationTool="hand-written C (bridge-cosim conformance tests)" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="bouncing" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="h" valueReference="0" causality="output" variability="continuous" initial="exact" description="height"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="1" causality="output" variability="continuous" initial="exact" description="velocity"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="g" valueReference="2" causality="parameter" variability="fixed"><Real start="-9.81"/></ScalarVariable>
    <ScalarVariable name="e" valueReference="3" causality="parameter" variability="tunable" description="coefficient of restitution"><Real start="0.7"/></ScalarVariable>
    <ScalarVariable name="bounces" valueReference="4" causality="output" variability="discrete" initial="exact"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="v_min" valueReference="5" causality="parameter" variability="fixed"><Real start="0.1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="5" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="resource" guid="{5b2f7d0e-conformance-resource}" generationTool="hand-written C (bridge-cosim conformance tests)" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="resource" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="0" causality="output" variability="discrete" description="the code of the first character of the resource file"><Integer/></ScalarVariable>
    <ScalarVariable name="file" valueReference="1" causality="parameter" variability="fixed"><String start="y.txt"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

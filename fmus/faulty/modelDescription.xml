<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="faulty" guid="{a15ef4cb-fb4c-4869-5737-8593799dd331}" description="Test unit: x' = a x + b u, y = c x + d u, fails in fmi2DoStep from t = fail_at" version="0.1.0" generationTool="bridge-cosim fmi2-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="faulty" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events of the glue (initialization done)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="0" description="State coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000" max="1000000" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="1" description="Input coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="c" valueReference="2" description="Output coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="d" valueReference="3" description="Feedthrough" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="4" description="Initial state" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fail_at" valueReference="5" description="fmi2DoStep fails from this time on (negative: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000" max="1000000" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="6" description="Input" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="7" description="Output c x + d u" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="8" description="State" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8"/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8"/>
      <Unknown index="9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

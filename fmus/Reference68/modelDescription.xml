<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Reference68" guid="{d3c4b360-6db4-4bef-8258-9cf8a84bf07f}"
  description="Desired trajectory (68) of Section 6: qRef_i = amplitude_i sin(omega t + phase)"
  generationTool="AFTC co-simulation (hand-written C)" variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Reference68" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: the call, the variable and the value"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="amplitude[1]" valueReference="100" description="amplitude, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.7853981633974483"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="amplitude[2]" valueReference="101" description="amplitude, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="omega" valueReference="102" description="angular frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.5"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="phase" valueReference="103" description="phase" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="qRef[1]" valueReference="30" description="reference position, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="qRef[2]" valueReference="31" description="reference position, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="dqRef[1]" valueReference="32" description="reference velocity, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="dqRef[2]" valueReference="33" description="reference velocity, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="ddqRef[1]" valueReference="34" description="reference acceleration, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="ddqRef[2]" valueReference="35" description="reference acceleration, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

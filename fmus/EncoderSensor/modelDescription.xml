<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="EncoderSensor" guid="{a68cf7ce-0a90-4b18-806d-347195229103}"
  description="Joint encoders read through the drive: quantized positions, velocities by backward difference"
  generationTool="AFTC co-simulation (hand-written C)" variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="EncoderSensor" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: the call, the variable and the value"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="counts_per_rev[1]" valueReference="100" description="encoder counts per motor revolution, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="10000.0"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="counts_per_rev[2]" valueReference="101" description="encoder counts per motor revolution, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="10000.0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="ratio[1]" valueReference="102" description="drive reduction ratio, motor to joint, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="80.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="ratio[2]" valueReference="103" description="drive reduction ratio, motor to joint, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="cutoff_hz" valueReference="104" description="cut-off of a first-order low-pass on the differenced velocity; 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="dq0[1]" valueReference="105" description="velocity output at the first sample, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="dq0[2]" valueReference="106" description="velocity output at the first sample, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="samplingPeriod" valueReference="107" description="sampling period: outputs from the inputs at each sample, states by forward Euler" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="quantizer_round" valueReference="0" description="false: floor, an incremental counter (quantizer: floor); true: to the nearest count (quantizer: round)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="qIn[1]" valueReference="20" description="true joint position, joint 1" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="qIn[2]" valueReference="21" description="true joint position, joint 2" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="q[1]" valueReference="30" description="measured (quantized) joint position, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="q[2]" valueReference="31" description="measured (quantized) joint position, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="dq[1]" valueReference="32" description="joint velocity by backward difference, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="dq[2]" valueReference="33" description="joint velocity by backward difference, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="qPrev[1]" valueReference="70" description="previous sample's measured position, joint 1" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="qPrev[2]" valueReference="71" description="previous sample's measured position, joint 2" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="dqPrev[1]" valueReference="72" description="previous sample's velocity (the filter state), joint 1" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="dqPrev[2]" valueReference="73" description="previous sample's velocity (the filter state), joint 2" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="12" dependencies="10 11"/>
      <Unknown index="13" dependencies="10 11"/>
      <Unknown index="14" dependencies="10 11"/>
      <Unknown index="15" dependencies="10 11"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

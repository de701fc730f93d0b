<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AFTC.Faults.ActuatorFault" guid="{5e1f3a2c-7d4b-4c1e-9a0f-2b1a1e0c0003}"
  description="Actuator fault tau_out = Gamma(t) tau_in, (58) by default; bias, stuck and total failure"
  generationTool="AFTC co-simulation (hand-written C)" variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ActuatorFault" completedIntegratorStepNotNeeded="true"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </ModelExchange>
  <CoSimulation modelIdentifier="ActuatorFault" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: the call, the variable and the value"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="effectiveness[1]" valueReference="0" description="actuator effectiveness after onset, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="effectiveness[2]" valueReference="1" description="actuator effectiveness after onset, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.65"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="rippleAmplitude[1]" valueReference="2" description="amplitude of the effectiveness ripple, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="rippleAmplitude[2]" valueReference="3" description="amplitude of the effectiveness ripple, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="rippleOmega[1]" valueReference="4" description="angular frequency of the ripple, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="10.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="rippleOmega[2]" valueReference="5" description="angular frequency of the ripple, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="bias[1]" valueReference="6" description="additive torque bias after onset, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="bias[2]" valueReference="7" description="additive torque bias after onset, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="tOnset[1]" valueReference="8" description="fault onset time, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="8.0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="tOnset[2]" valueReference="9" description="fault onset time, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="8.0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="stuck[1]" valueReference="0" description="true: joint 1 sticks at the torque it had at onset" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="stuck[2]" valueReference="1" description="true: joint 2 sticks at the torque it had at onset" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="tauIn[1]" valueReference="20" description="commanded torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="tauIn[2]" valueReference="21" description="commanded torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="tauOut[1]" valueReference="30" description="torque after the fault, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="tauOut[2]" valueReference="31" description="torque after the fault, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="gamma[1]" valueReference="32" description="actuator health in effect, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="gamma[2]" valueReference="33" description="actuator health in effect, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="tauStuck[1]" valueReference="40" description="input torque held at onset, joint 1" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="tauStuck[2]" valueReference="41" description="input torque held at onset, joint 2" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies="13"/>
      <Unknown index="16" dependencies="14"/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

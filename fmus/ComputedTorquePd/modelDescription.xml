<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ComputedTorquePd" guid="{1655f6dc-2320-49be-8a07-9e81d09185df}"
  description="Computed-torque PD on the nominal model, LQR gains of the double integrator in closed form"
  generationTool="AFTC co-simulation (hand-written C)" variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ComputedTorquePd" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: the call, the variable and the value"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="q_e[1]" valueReference="100" description="LQR weight on e, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="10000.0"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="q_e[2]" valueReference="101" description="LQR weight on e, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="10000.0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="q_de[1]" valueReference="102" description="LQR weight on de, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="q_de[2]" valueReference="103" description="LQR weight on de, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="r_u[1]" valueReference="104" description="LQR weight on the commanded acceleration, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="r_u[2]" valueReference="105" description="LQR weight on the commanded acceleration, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="m1" valueReference="106" description="nominal model: mass of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="0.4"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="m2" valueReference="107" description="nominal model: mass of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="1.2"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="l1" valueReference="108" description="nominal model: length of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="l2" valueReference="109" description="nominal model: length of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.8"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="J1" valueReference="110" description="nominal model: inertia of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="J2" valueReference="111" description="nominal model: inertia of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="g" valueReference="112" description="nominal model: gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.8"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="samplingPeriod" valueReference="113" description="sampling period: outputs from the inputs at each sample, states by forward Euler" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="coriolis_as_printed" valueReference="0" description="nominal model: true: Coriolis matrix (53) as printed; false: the passivity-consistent form" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="q[1]" valueReference="20" description="measured joint position, joint 1" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="q[2]" valueReference="21" description="measured joint position, joint 2" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="dq[1]" valueReference="22" description="measured joint velocity, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="dq[2]" valueReference="23" description="measured joint velocity, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="qRef[1]" valueReference="24" description="reference position, joint 1" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="qRef[2]" valueReference="25" description="reference position, joint 2" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="dqRef[1]" valueReference="26" description="reference velocity, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="dqRef[2]" valueReference="27" description="reference velocity, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="ddqRef[1]" valueReference="28" description="reference acceleration, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="ddqRef[2]" valueReference="29" description="reference acceleration, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="tau[1]" valueReference="30" description="control torque, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="tau[2]" valueReference="31" description="control torque, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="e[1]" valueReference="32" description="position error q - qRef, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="e[2]" valueReference="33" description="position error q - qRef, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="de[1]" valueReference="34" description="velocity error dq - dqRef, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="de[2]" valueReference="35" description="velocity error dq - dqRef, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="Kp[1]" valueReference="70" description="LQR gain Kp = sqrt(q_e/r_u), joint 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="Kp[2]" valueReference="71" description="LQR gain Kp = sqrt(q_e/r_u), joint 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="Kd[1]" valueReference="72" description="LQR gain Kd = sqrt(q_de/r_u + 2 Kp), joint 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="Kd[2]" valueReference="73" description="LQR gain Kd = sqrt(q_de/r_u + 2 Kp), joint 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="26" dependencies="16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="27" dependencies="16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="28" dependencies="16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="29" dependencies="16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="30" dependencies="16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="31" dependencies="16 17 18 19 20 21 22 23 24 25"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

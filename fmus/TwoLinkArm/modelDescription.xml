<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AFTC.Robots.TwoLinkArm" guid="{5e1f3a2c-7d4b-4c1e-9a0f-2b1a1e0c0001}"
  description="Two-link arm, equation (1) with (52)-(56) of the AFTC-ISM paper"
  generationTool="AFTC co-simulation (hand-written C)" variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TwoLinkArm" completedIntegratorStepNotNeeded="true"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </ModelExchange>
  <CoSimulation modelIdentifier="TwoLinkArm" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: the call, the variable and the value"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="m1" valueReference="0" description="mass of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="0.5"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="m2" valueReference="1" description="mass of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="1.5"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="l1" valueReference="2" description="length of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="l2" valueReference="3" description="length of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.8"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="J1" valueReference="4" description="inertia of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="J2" valueReference="5" description="inertia of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="g" valueReference="6" description="gravity (0: horizontal SCARA)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.8"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="dAmp[1]" valueReference="7" description="amplitude of the low-frequency disturbance (56), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="2.0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="dAmp[2]" valueReference="8" description="amplitude of the low-frequency disturbance (56), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="1.0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="dOmega[1]" valueReference="9" description="angular frequency of the low-frequency disturbance, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1.0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="dOmega[2]" valueReference="10" description="angular frequency of the low-frequency disturbance, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="dAmpHF" valueReference="11" description="amplitude of the 100 Hz disturbance term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.5"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="dOmegaHF" valueReference="12" description="angular frequency of the 100 Hz term (200 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="628.3185307179587"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="rtol" valueReference="13" description="relative tolerance of the co-simulation integrator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="1e-10"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="atol" valueReference="14" description="absolute tolerance of the co-simulation integrator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1e-12"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="coriolisAsPrinted" valueReference="0" description="true: Coriolis matrix (53) as printed; false: the passivity-consistent form" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="disturbance" valueReference="1" description="true: add the built-in disturbance (56)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="tau[1]" valueReference="20" description="joint torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="tau[2]" valueReference="21" description="joint torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="d[1]" valueReference="22" description="external disturbance torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="d[2]" valueReference="23" description="external disturbance torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="q[1]" valueReference="30" description="joint position 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="q[2]" valueReference="31" description="joint position 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="dq[1]" valueReference="32" description="joint velocity 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" derivative="22" start="0.0"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="dq[2]" valueReference="33" description="joint velocity 2" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" derivative="23" start="0.0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="ddq[1]" valueReference="34" description="joint acceleration 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="24"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="ddq[2]" valueReference="35" description="joint acceleration 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="25"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="Ekin" valueReference="36" description="kinetic energy 0.5 dq' M(q) dq" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="dGen[1]" valueReference="37" description="built-in disturbance (56), joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="dGen[2]" valueReference="38" description="built-in disturbance (56), joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies="22"/>
      <Unknown index="23" dependencies="23"/>
      <Unknown index="24" dependencies="24"/>
      <Unknown index="25" dependencies="25"/>
      <Unknown index="26" dependencies="22 23 24 25 18 19 20 21"/>
      <Unknown index="27" dependencies="22 23 24 25 18 19 20 21"/>
      <Unknown index="28" dependencies="22 23 24 25"/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="24" dependencies="24"/>
      <Unknown index="25" dependencies="25"/>
      <Unknown index="26" dependencies="22 23 24 25 18 19 20 21"/>
      <Unknown index="27" dependencies="22 23 24 25 18 19 20 21"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

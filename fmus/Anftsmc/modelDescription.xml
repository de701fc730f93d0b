<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Anftsmc" guid="{8e2057fd-be99-485b-92b2-59f657016f86}"
  description="ANFTSMC: adaptive nonsingular fast terminal sliding mode control, (63)-(65)"
  generationTool="AFTC co-simulation (hand-written C)" variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Anftsmc" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="1/rad"><BaseUnit rad="-1"/></Unit>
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
    <!-- 1 --><ScalarVariable name="a" valueReference="100" description="exponent a of (63), >= 1 (a > b is the paper's condition: see ab_condition)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" start="1.5"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="b" valueReference="101" description="exponent b of (63)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="2.0" start="1.6666666666666667"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="k1[1]" valueReference="102" description="gain k1 of (63), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="k1[2]" valueReference="103" description="gain k1 of (63), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="k2[1]" valueReference="104" description="gain k2 of (63), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="k2[2]" valueReference="105" description="gain k2 of (63), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="Lambda[1]" valueReference="106" description="linear reaching gain of (64), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="150.0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="Lambda[2]" valueReference="107" description="linear reaching gain of (64), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="150.0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="eta" valueReference="108" description="switching gain of (64)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="lambda0" valueReference="109" description="adaptation gain of c0_hat (65)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="lambda1" valueReference="110" description="adaptation gain of c1_hat (65)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="lambda2" valueReference="111" description="adaptation gain of c2_hat (65)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="c0_hat0" valueReference="112" description="initial c0_hat [not given]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="c1_hat0" valueReference="113" description="initial c1_hat [not given]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="c2_hat0" valueReference="114" description="initial c2_hat [not given]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="0.0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="m1" valueReference="115" description="nominal model: mass of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="0.4"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="m2" valueReference="116" description="nominal model: mass of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="1.2"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="l1" valueReference="117" description="nominal model: length of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="l2" valueReference="118" description="nominal model: length of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.8"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="J1" valueReference="119" description="nominal model: inertia of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="J2" valueReference="120" description="nominal model: inertia of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="g" valueReference="121" description="nominal model: gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.8"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="samplingPeriod" valueReference="122" description="sampling period: outputs from the inputs at each sample, states by forward Euler" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="coriolis_as_printed" valueReference="0" description="nominal model: true: Coriolis matrix (53) as printed; false: the passivity-consistent form" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="q[1]" valueReference="20" description="measured joint position, joint 1" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="q[2]" valueReference="21" description="measured joint position, joint 2" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="dq[1]" valueReference="22" description="measured joint velocity, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="dq[2]" valueReference="23" description="measured joint velocity, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="qRef[1]" valueReference="24" description="reference position, joint 1" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="qRef[2]" valueReference="25" description="reference position, joint 2" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="dqRef[1]" valueReference="26" description="reference velocity, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="dqRef[2]" valueReference="27" description="reference velocity, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="ddqRef[1]" valueReference="28" description="reference acceleration, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="ddqRef[2]" valueReference="29" description="reference acceleration, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="tau[1]" valueReference="30" description="control torque, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="tau[2]" valueReference="31" description="control torque, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="e[1]" valueReference="32" description="position error q - qRef, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="e[2]" valueReference="33" description="position error q - qRef, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="de[1]" valueReference="34" description="velocity error dq - dqRef, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="de[2]" valueReference="35" description="velocity error dq - dqRef, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="S[1]" valueReference="36" description="sliding variable (63), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="S[2]" valueReference="37" description="sliding variable (63), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="ueq[1]" valueReference="38" description="equivalent control of (64), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="ueq[2]" valueReference="39" description="equivalent control of (64), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="uasw[1]" valueReference="40" description="adaptive switching control of (64), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="uasw[2]" valueReference="41" description="adaptive switching control of (64), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="c0_hat" valueReference="42" description="estimate used at this sample (65)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="c1_hat" valueReference="43" description="estimate used at this sample (65)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="c2_hat" valueReference="44" description="estimate used at this sample (65)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/rad"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="ab_condition" valueReference="45" description="1 when a > b of (63) holds, 0 when not" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="c0_hat_state" valueReference="70" description="state of c0_hat: the estimate of the next sample taken" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="c1_hat_state" valueReference="71" description="state of c1_hat: the estimate of the next sample taken" causality="local" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="c2_hat_state" valueReference="72" description="state of c2_hat: the estimate of the next sample taken" causality="local" variability="discrete" initial="calculated">
      <Real unit="1/rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="35" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="36" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="37" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="38" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="39" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="40" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="41" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="42" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="43" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="44" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="45" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="46" dependencies="25 26 27 28 29 30 31 32 33 34"/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

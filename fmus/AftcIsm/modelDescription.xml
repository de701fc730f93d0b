<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AftcIsm" guid="{a07df240-4524-45ba-83cd-67925704b38d}"
  description="AFTC-ISM: adaptive fault-tolerant control with integral sliding mode, (16)-(29) with (45)-(47)"
  generationTool="AFTC co-simulation (hand-written C)" variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AftcIsm" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="1/(kg.m2)"><BaseUnit kg="-1" m="-2"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s2/rad2"><BaseUnit kg="1" m="2" rad="-2"/></Unit>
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
    <!-- 1 --><ScalarVariable name="alpha[1]" valueReference="100" description="gain alpha of (18), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="alpha[2]" valueReference="101" description="gain alpha of (18), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="beta[1]" valueReference="102" description="gain beta of (21), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="7.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="beta[2]" valueReference="103" description="gain beta of (21), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="7.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="kappa" valueReference="104" description="switch point kappa of f (16)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="r" valueReference="105" description="exponent r of f (16)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="gamma1" valueReference="106" description="exponent gamma1 of (22)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="gb1" valueReference="107" description="lower bound (12) on ||M^-1(q)||" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/(kg.m2)" min="0.0" start="0.09"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="gb2" valueReference="108" description="upper bound (12) on ||M^-1(q)||" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/(kg.m2)" min="0.0" start="0.2"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="gamma0" valueReference="109" description="lowest actuator health of (58); c = (1 - gamma0)/gamma0 in (27)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.65"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="vartheta" valueReference="110" description="the positive constant of (25) [not given in the paper]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="vartheta0" valueReference="111" description="adaptation gain of k0_hat (47)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="vartheta1" valueReference="112" description="adaptation gain of k1_hat (47)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.02"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="k0_hat0" valueReference="113" description="initial k0_hat [not given in the paper]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="k1_hat0" valueReference="114" description="initial k1_hat [not given in the paper]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" start="0.0"/>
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
    <!-- 25 --><ScalarVariable name="coupling_delayed" valueReference="1" description="false: (26)-(27) solved exactly (coupling: solve); true: the previous sample's tau2 in (30)/(46) (coupling: delayed)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="q[1]" valueReference="20" description="measured joint position, joint 1" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="q[2]" valueReference="21" description="measured joint position, joint 2" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="dq[1]" valueReference="22" description="measured joint velocity, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="dq[2]" valueReference="23" description="measured joint velocity, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="qRef[1]" valueReference="24" description="reference position, joint 1" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="qRef[2]" valueReference="25" description="reference position, joint 2" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="dqRef[1]" valueReference="26" description="reference velocity, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="dqRef[2]" valueReference="27" description="reference velocity, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="ddqRef[1]" valueReference="28" description="reference acceleration, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="ddqRef[2]" valueReference="29" description="reference acceleration, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="tau[1]" valueReference="30" description="control torque, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="tau[2]" valueReference="31" description="control torque, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="e[1]" valueReference="32" description="position error q - qRef, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="e[2]" valueReference="33" description="position error q - qRef, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="de[1]" valueReference="34" description="velocity error dq - dqRef, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="de[2]" valueReference="35" description="velocity error dq - dqRef, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="S[1]" valueReference="36" description="sliding variable (21), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="S[2]" valueReference="37" description="sliding variable (21), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="mu[1]" valueReference="38" description="mu of (18), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="mu[2]" valueReference="39" description="mu of (18), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="tau0[1]" valueReference="40" description="tau0 of (25), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="tau0[2]" valueReference="41" description="tau0 of (25), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="tau1[1]" valueReference="42" description="tau1 of (26), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="tau1[2]" valueReference="43" description="tau1 of (26), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="tau2[1]" valueReference="44" description="tau2 of (27), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="tau2[2]" valueReference="45" description="tau2 of (27), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="w" valueReference="46" description="magnitude of tau1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="coupling_residual" valueReference="47" description="(w of (30)/(46) from tau2) - w: 0 when (26)-(27) are solved" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="k0_hat" valueReference="48" description="estimate k0_hat used at this sample (47)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="k1_hat" valueReference="49" description="estimate k1_hat used at this sample (47)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m.s2/rad2"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="e_s[1]" valueReference="70" description="integral state e_s of (19), joint 1" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="e_s[2]" valueReference="71" description="integral state e_s of (19), joint 2" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="mu_I[1]" valueReference="72" description="integral state mu_I of (22), joint 1" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="mu_I[2]" valueReference="73" description="integral state mu_I of (22), joint 2" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="tau2_prev[1]" valueReference="74" description="previous sample's tau2 (coupling_delayed), joint 1" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="tau2_prev[2]" valueReference="75" description="previous sample's tau2 (coupling_delayed), joint 2" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="k0_hat_state" valueReference="76" description="state of k0_hat: the estimate of the next sample taken" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="k1_hat_state" valueReference="77" description="state of k1_hat: the estimate of the next sample taken" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m.s2/rad2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="36" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="37" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="38" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="39" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="40" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="41" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="42" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="43" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="44" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="45" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="46" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="47" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="48" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="49" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="50" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="51" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="52" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="53" dependencies="26 27 28 29 30 31 32 33 34 35"/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

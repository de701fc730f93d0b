<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Fibc" guid="{d174de97-a714-4aaf-804c-f80d1b126c31}"
  description="FIBC: finite-time integral backstepping control, (59)-(62)"
  generationTool="AFTC co-simulation (hand-written C)" variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Fibc" canHandleVariableCommunicationStepSize="true"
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
    <!-- 1 --><ScalarVariable name="K1[1]" valueReference="100" description="linear gain K1 of (61), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="K1[2]" valueReference="101" description="linear gain K1 of (61), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="K2[1]" valueReference="102" description="linear gain K2 of phi2, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="K2[2]" valueReference="103" description="linear gain K2 of phi2, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="K3[1]" valueReference="104" description="linear gain K3 of phi2, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="K3[2]" valueReference="105" description="linear gain K3 of phi2, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" start="3.0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="K4[1]" valueReference="106" description="fractional-power gain K4 of (61), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="K4[2]" valueReference="107" description="fractional-power gain K4 of (61), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="K5[1]" valueReference="108" description="fractional-power gain K5 of phi2, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="K5[2]" valueReference="109" description="fractional-power gain K5 of phi2, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="K6[1]" valueReference="110" description="fractional-power gain K6 of phi2, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="K6[2]" valueReference="111" description="fractional-power gain K6 of phi2, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="a" valueReference="112" description="exponent a of Sig^a" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="chi0[1]" valueReference="113" description="initial chi_hat, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="2.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="chi0[2]" valueReference="114" description="initial chi_hat, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="2.0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="varpi0[1]" valueReference="115" description="initial varpi, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="varpi0[2]" valueReference="116" description="initial varpi, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="eps" valueReference="117" description="dead zone of (60)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="varsigma" valueReference="118" description="switch of (62)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="v[1]" valueReference="119" description="adaptation gain of (60), joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="v[2]" valueReference="120" description="adaptation gain of (60), joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="Delta[1]" valueReference="121" description="the constant of (62) [not given; the Python class's default is varsigma], joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="Delta[2]" valueReference="122" description="the constant of (62) [not given; the Python class's default is varsigma], joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="m1" valueReference="123" description="nominal model: mass of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="0.4"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="m2" valueReference="124" description="nominal model: mass of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="1.2"/>
    </ScalarVariable>
    <!-- 26 --><ScalarVariable name="l1" valueReference="125" description="nominal model: length of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- 27 --><ScalarVariable name="l2" valueReference="126" description="nominal model: length of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.8"/>
    </ScalarVariable>
    <!-- 28 --><ScalarVariable name="J1" valueReference="127" description="nominal model: inertia of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- 29 --><ScalarVariable name="J2" valueReference="128" description="nominal model: inertia of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- 30 --><ScalarVariable name="g" valueReference="129" description="nominal model: gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.8"/>
    </ScalarVariable>
    <!-- 31 --><ScalarVariable name="samplingPeriod" valueReference="130" description="sampling period: outputs from the inputs at each sample, states by forward Euler" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.001"/>
    </ScalarVariable>
    <!-- 32 --><ScalarVariable name="coriolis_as_printed" valueReference="0" description="nominal model: true: Coriolis matrix (53) as printed; false: the passivity-consistent form" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 33 --><ScalarVariable name="dphi1_printed" valueReference="1" description="false: (62) as equations.md reads it (dphi1_form: reading); true: as printed (dphi1_form: printed)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 34 --><ScalarVariable name="q[1]" valueReference="20" description="measured joint position, joint 1" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 35 --><ScalarVariable name="q[2]" valueReference="21" description="measured joint position, joint 2" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 36 --><ScalarVariable name="dq[1]" valueReference="22" description="measured joint velocity, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 37 --><ScalarVariable name="dq[2]" valueReference="23" description="measured joint velocity, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 38 --><ScalarVariable name="qRef[1]" valueReference="24" description="reference position, joint 1" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 39 --><ScalarVariable name="qRef[2]" valueReference="25" description="reference position, joint 2" causality="input" variability="discrete">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 40 --><ScalarVariable name="dqRef[1]" valueReference="26" description="reference velocity, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 41 --><ScalarVariable name="dqRef[2]" valueReference="27" description="reference velocity, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 42 --><ScalarVariable name="ddqRef[1]" valueReference="28" description="reference acceleration, joint 1" causality="input" variability="discrete">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 43 --><ScalarVariable name="ddqRef[2]" valueReference="29" description="reference acceleration, joint 2" causality="input" variability="discrete">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- 44 --><ScalarVariable name="tau[1]" valueReference="30" description="control torque, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 45 --><ScalarVariable name="tau[2]" valueReference="31" description="control torque, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 46 --><ScalarVariable name="e[1]" valueReference="32" description="position error q - qRef, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 47 --><ScalarVariable name="e[2]" valueReference="33" description="position error q - qRef, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 48 --><ScalarVariable name="de[1]" valueReference="34" description="velocity error dq - dqRef, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 49 --><ScalarVariable name="de[2]" valueReference="35" description="velocity error dq - dqRef, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 50 --><ScalarVariable name="z[1]" valueReference="36" description="z = de - phi1(e), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 51 --><ScalarVariable name="z[2]" valueReference="37" description="z = de - phi1(e), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 52 --><ScalarVariable name="varpi[1]" valueReference="38" description="integral state varpi used at this sample, joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 53 --><ScalarVariable name="varpi[2]" valueReference="39" description="integral state varpi used at this sample, joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 54 --><ScalarVariable name="chi_hat[1]" valueReference="40" description="adaptive gain chi_hat used at this sample (60), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 55 --><ScalarVariable name="chi_hat[2]" valueReference="41" description="adaptive gain chi_hat used at this sample (60), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 56 --><ScalarVariable name="uN[1]" valueReference="42" description="nominal part of (59), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 57 --><ScalarVariable name="uN[2]" valueReference="43" description="nominal part of (59), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 58 --><ScalarVariable name="uA[1]" valueReference="44" description="adaptive part of (59), joint 1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 59 --><ScalarVariable name="uA[2]" valueReference="45" description="adaptive part of (59), joint 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 60 --><ScalarVariable name="varpi_state[1]" valueReference="70" description="state of varpi: the value of the next sample taken, joint 1" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 61 --><ScalarVariable name="varpi_state[2]" valueReference="71" description="state of varpi: the value of the next sample taken, joint 2" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 62 --><ScalarVariable name="chi_hat_state[1]" valueReference="72" description="state of chi_hat: the value of the next sample taken, joint 1" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 63 --><ScalarVariable name="chi_hat_state[2]" valueReference="73" description="state of chi_hat: the value of the next sample taken, joint 2" causality="local" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="44" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="45" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="46" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="47" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="48" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="49" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="50" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="51" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="57" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="58" dependencies="34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="59" dependencies="34 35 36 37 38 39 40 41 42 43"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

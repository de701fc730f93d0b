<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AFTC.Actuators.HarmonicDrive" guid="{5e1f3a2c-7d4b-4c1e-9a0f-2b1a1e0c0002}"
  description="Harmonic-drive joint actuator: torque limit, gear ratio, torque lag, friction"
  generationTool="AFTC co-simulation (hand-written C)" variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="HarmonicDrive" completedIntegratorStepNotNeeded="true"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </ModelExchange>
  <CoSimulation modelIdentifier="HarmonicDrive" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="fmi2_glue.c"/><File name="model.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: the call, the variable and the value"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="tauMax[1]" valueReference="0" description="joint torque limit, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" start="51.2"/>
    </ScalarVariable>
    <!-- 2 --><ScalarVariable name="tauMax[2]" valueReference="1" description="joint torque limit, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" start="16.0"/>
    </ScalarVariable>
    <!-- 3 --><ScalarVariable name="ratio[1]" valueReference="2" description="gear ratio, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="80.0"/>
    </ScalarVariable>
    <!-- 4 --><ScalarVariable name="ratio[2]" valueReference="3" description="gear ratio, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- 5 --><ScalarVariable name="Tlag[1]" valueReference="4" description="torque lag time constant, joint 1 (0: no lag)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 6 --><ScalarVariable name="Tlag[2]" valueReference="5" description="torque lag time constant, joint 2 (0: no lag)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 7 --><ScalarVariable name="fv[1]" valueReference="6" description="viscous friction, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 8 --><ScalarVariable name="fv[2]" valueReference="7" description="viscous friction, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 9 --><ScalarVariable name="fc[1]" valueReference="8" description="Coulomb friction, joint 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 10 --><ScalarVariable name="fc[2]" valueReference="9" description="Coulomb friction, joint 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 11 --><ScalarVariable name="dqSmooth" valueReference="10" description="speed scale of the smoothed Coulomb friction tanh(dq/dqSmooth)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- 12 --><ScalarVariable name="tauRef[1]" valueReference="20" description="requested joint torque, joint 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 13 --><ScalarVariable name="tauRef[2]" valueReference="21" description="requested joint torque, joint 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 14 --><ScalarVariable name="dq[1]" valueReference="22" description="joint speed, joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 15 --><ScalarVariable name="dq[2]" valueReference="23" description="joint speed, joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 16 --><ScalarVariable name="tau[1]" valueReference="30" description="delivered joint torque, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 17 --><ScalarVariable name="tau[2]" valueReference="31" description="delivered joint torque, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 18 --><ScalarVariable name="tauMotor[1]" valueReference="32" description="motor-side torque, joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 19 --><ScalarVariable name="tauMotor[2]" valueReference="33" description="motor-side torque, joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 20 --><ScalarVariable name="saturated[1]" valueReference="34" description="1 while the request exceeds tauMax[1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 21 --><ScalarVariable name="saturated[2]" valueReference="35" description="1 while the request exceeds tauMax[2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 22 --><ScalarVariable name="tauLag[1]" valueReference="40" description="lagged saturated torque, joint 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 23 --><ScalarVariable name="tauLag[2]" valueReference="41" description="lagged saturated torque, joint 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 24 --><ScalarVariable name="der(tauLag[1])" valueReference="42" description="time derivative of tauLag[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="22"/>
    </ScalarVariable>
    <!-- 25 --><ScalarVariable name="der(tauLag[2])" valueReference="43" description="time derivative of tauLag[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="23"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies="12 14 22"/>
      <Unknown index="17" dependencies="13 15 23"/>
      <Unknown index="18" dependencies="12 22"/>
      <Unknown index="19" dependencies="13 23"/>
      <Unknown index="20" dependencies="12"/>
      <Unknown index="21" dependencies="13"/>
    </Outputs>
    <Derivatives>
      <Unknown index="24" dependencies="12 22"/>
      <Unknown index="25" dependencies="13 23"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

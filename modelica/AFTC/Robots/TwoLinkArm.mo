within AFTC.Robots;
model TwoLinkArm "Rigid two-link arm: M(q) ddq + C(q,dq) dq + G(q) = tau + d + dGen(t), equation (1)"
  import AFTC.Units;

  parameter Units.Mass m1 = 0.5 "Mass of link 1";
  parameter Units.Mass m2 = 1.5 "Mass of link 2";
  parameter Units.Length l1 = 1.0 "Length of link 1";
  parameter Units.Length l2 = 0.8 "Length of link 2";
  parameter Units.Inertia J1 = 5.0 "Inertia of link 1";
  parameter Units.Inertia J2 = 5.0 "Inertia of link 2";
  parameter Units.Acceleration g = 9.8 "Gravity (0: horizontal SCARA of Section 6)";
  parameter Units.Torque dAmp[2] = {2, 1} "Low-frequency amplitudes of the disturbance (56)";
  parameter Units.AngularFrequency dOmega[2] = {1, 2}
    "Low-frequency angular frequencies of the disturbance (56)";
  parameter Units.Torque dAmpHF = 0.5 "Amplitude of the 100 Hz term of the disturbance (56)";
  parameter Units.AngularFrequency dOmegaHF = 200*AFTC.Constants.pi
    "Angular frequency of the 100 Hz term of the disturbance (56)";
  parameter Boolean coriolisAsPrinted = false
    "false: the passivity-consistent Coriolis matrix; true: (53) as printed";
  parameter Boolean disturbance = false "true: the built-in disturbance (56) acts (dGen)";
  parameter Units.Angle q0[2] = zeros(2) "Initial joint positions, q(0) = q0";
  parameter Units.AngularVelocity dq0[2] = zeros(2) "Initial joint velocities, dq(0) = dq0";

  input Units.Torque tau[2](start = zeros(2)) "Joint torque delivered by the actuators";
  input Units.Torque d[2] = zeros(2) "External disturbance torque";

  output Units.Angle q[2](start = q0, each fixed = true) "Joint positions";
  output Units.AngularVelocity dq[2](start = dq0, each fixed = true) "Joint velocities";
  output Units.AngularAcceleration ddq[2] "Joint accelerations";
  output Units.Energy Ekin "Kinetic energy 0.5 dq' M(q) dq";
  output Units.Torque dGen[2] "Built-in disturbance (56), zero when disturbance = false";

  Real M[2, 2](each unit = "kg.m2") "Inertia matrix (52)";
  Real C[2, 2](each unit = "kg.m2/s") "Coriolis and centrifugal matrix (53)";
  Units.Torque G[2] "Gravity torques (54)";

protected
  parameter Units.Inertia W1 = (m1 + m2)*l1^2 + m2*l2^2 + J1 "W1 of (55)";
  parameter Units.Inertia W2 = m2*l1*l2 "W2 of (55)";
  parameter Units.Inertia W3 = m2*l2^2 "W3 of (55)";
  parameter Units.Inertia W4 = W3 + J2 "W4 of (55)";
  parameter Units.Torque W5 = (m1 + m2)*l1*g "W5 of (55)";
  parameter Units.Torque W6 = m2*l2*g "W6 of (55)";
  parameter Units.DimensionlessRatio printed = if coriolisAsPrinted then 1 else 0
    "Weight of (53) as printed in C: 1 or 0";

equation
  assert(m1 > 0 and m2 > 0, "TwoLinkArm: m1, m2 must be > 0");
  assert(l1 > 0 and l2 > 0, "TwoLinkArm: l1, l2 must be > 0");
  assert(J1 >= 0 and J2 >= 0, "TwoLinkArm: J1, J2 must be >= 0");
  // (52)
  M = [W1 + 2*W2*cos(q[2]), W3 + W2*cos(q[2]);
       W3 + W2*cos(q[2]), W4];
  // (53) as printed (weight printed = 1) or the passivity-consistent form, for which
  // der(M) - 2 C is skew-symmetric (printed = 0). A 0/1 weight rather than an if-expression,
  // whose branches differ in structure: an exporter would fix those at translation.
  C = printed*[-W2*sin(q[2])*dq[1], -2*W2*sin(q[2])*dq[1];
               0, W2*sin(q[2])*dq[2]]
    + (1 - printed)*[-W2*sin(q[2])*dq[2], -W2*sin(q[2])*(dq[1] + dq[2]);
                     W2*sin(q[2])*dq[1], 0];
  // (54)
  G = {W5*cos(q[1]) + W6*cos(q[1] + q[2]), W6*cos(q[1] + q[2])};
  // (56)
  dGen = if disturbance then
    {dAmp[1]*sin(dOmega[1]*time) + dAmpHF*sin(dOmegaHF*time),
     dAmp[2]*cos(dOmega[2]*time) + dAmpHF*sin(dOmegaHF*time)}
  else zeros(2);
  // (1)
  der(q) = dq;
  der(dq) = ddq;
  M*ddq + C*dq + G = tau + d + dGen;
  Ekin = 0.5*dq*M*dq;

  annotation (experiment(StopTime = 20, Interval = 0.001, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The rigid two-link arm of the AFTC-ISM paper, equation (1):</p>
<pre>  M(q) ddq + C(q, dq) dq + G(q) = tau + d + dGen(t)</pre>
<p>with the inertia matrix (52), the Coriolis matrix (53) and the gravity vector (54), built
from W1..W6 of (55). The actuator health Gamma(t) of (1) is not part of the arm: it is the model
<code>AFTC.Faults.ActuatorFault</code> placed between the controller and <code>tau</code>.</p>
<p><code>coriolisAsPrinted = false</code> (default) uses the passivity-consistent form
C = [-W2 s2 dq2, -W2 s2 (dq1 + dq2); W2 s2 dq1, 0], for which der(M) - 2C is skew-symmetric and
the power balance der(Ekin) = dq'(tau + d + dGen) - dq'G holds; <code>true</code> uses (53) as
printed, C = [-W2 s2 dq1, -2 W2 s2 dq1; 0, W2 s2 dq2].</p>
<p><code>disturbance = true</code> adds the disturbance (56),
dGen = [dAmp1 sin(dOmega1 t) + dAmpHF sin(dOmegaHF t), dAmp2 cos(dOmega2 t) + dAmpHF sin(dOmegaHF t)],
evaluated at every integrator stage. The input <code>d</code> (default 0) is an external
disturbance torque added to it.</p>
<p>The initial state is given by the parameters <code>q0</code> (rad) and <code>dq0</code>
(rad/s), default 0: <code>q(start = q0, fixed = true)</code>, so
<code>TwoLinkArm arm(q0 = {1, 1})</code> starts the arm at q = [1, 1] rad, and so does a
parameter binding of an exported FMU. A modification of the start value,
<code>TwoLinkArm arm(q(start = {1, 1}))</code>, still works and takes the place of
<code>q0</code>. Angles are shown in deg, speeds in deg/s, accelerations in deg/s2 (the values
stay in SI units). With <code>g = 0</code> the model is the horizontal SCARA of Section 6.
Parameters default to the values of Section 5.</p>
</html>"));
end TwoLinkArm;

within AFTC.Examples;
model ScaraChainBench "Plant of Section 6 in open loop: harmonic drives, actuator fault (58) and the SCARA"
  AFTC.Actuators.HarmonicDrive drive(
    tauRef = {60*sin(time), 20*cos(2*time)},
    dq = arm.dq,
    Tlag = {0.02, 0.02},
    fv = {0.5, 0.2},
    fc = {1.0, 0.5}) "Drives of Section 6, both lagged, with friction";
  AFTC.Faults.ActuatorFault fault(tauIn = drive.tau, tOnset = {4, 4})
    "The fault (58) from 4 s";
  AFTC.Robots.TwoLinkArm arm(tau = fault.tauOut, g = 0) "Horizontal SCARA";

  annotation (
    experiment(StartTime = 0, StopTime = 10, Interval = 0.01, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The three models in the chain of the SCARA experiment, open loop: requested torques
tauRef = [60 sin(t), 20 cos(2t)] N.m (beyond both torque limits) pass the harmonic drives
(lag 0.02 s, viscous and Coulomb friction at the arm's joint speeds), then the actuator fault
(58) with its onset moved to 4 s, and drive the horizontal SCARA (g = 0) from rest at q = 0.</p>
</html>"));
end ScaraChainBench;

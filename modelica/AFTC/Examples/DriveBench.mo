within AFTC.Examples;
model DriveBench "Harmonic drives in saturation, with a torque lag and friction, prescribed requests and speeds"
  AFTC.Actuators.HarmonicDrive drive(
    tauRef = {80*sin(2*time), 20*sin(3*time)},
    dq = {2*sin(time), 0.05*cos(0.5*time)},
    Tlag = {0.05, 0},
    fv = {0.1, 0.05},
    fc = {0.5, 0.2}) "Joint 1 with a lag, joint 2 without";

  annotation (
    experiment(StartTime = 0, StopTime = 10, Interval = 0.01, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The drives of Section 6 (limits 51.2 and 16 N.m, ratios 80 and 50) asked for
tauRef = [80 sin(2t), 20 sin(3t)] N.m, beyond both limits, at the joint speeds
dq = [2 sin(t), 0.05 cos(t/2)] rad/s. Joint 1 has a lag of 0.05 s, joint 2 none; both have
viscous and Coulomb friction (the latter smoothed over dqSmooth = 0.01 rad/s, which the speed of
joint 1 crosses at every zero).</p>
</html>"));
end DriveBench;

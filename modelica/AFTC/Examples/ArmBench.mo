within AFTC.Examples;
model ArmBench "Two-link arm of Section 5 with gravity and the disturbance (56), prescribed torques"
  AFTC.Robots.TwoLinkArm arm(
    tau = {15 + 10*sin(2*time), 5*cos(time)},
    disturbance = true,
    q(start = {1.0, 1.0})) "Arm of Section 5, q(0) = [1, 1] rad";

  annotation (
    experiment(StartTime = 0, StopTime = 10, Interval = 0.01, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The arm of Section 5 (default parameters, g = 9.8 m/s2) from q(0) = [1, 1] rad, dq(0) = 0,
with the disturbance (56) on and the prescribed joint torques
tau = [15 + 10 sin(2t), 5 cos(t)] N.m. Equation (1) with Gamma = I.</p>
</html>"));
end ArmBench;

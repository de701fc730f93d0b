within AFTC.Examples;
model ArmBench "Two-link arm of Section 5 with gravity and the disturbance (56), prescribed torques"
  AFTC.Robots.TwoLinkArm arm(
    tau = {11.4 + 3*sin(2*time), 0.8 + cos(time)},
    disturbance = true,
    q0 = {-1.0, -0.5}) "Arm of Section 5 about a stable pose";

  annotation (
    experiment(StartTime = 0, StopTime = 10, Interval = 0.01, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The arm of Section 5 (default parameters, g = 9.8 m/s2) from q(0) = [-1, -0.5] rad,
dq(0) = 0, with the disturbance (56) on and the prescribed joint torques
tau = [11.4 + 3 sin(2t), 0.8 + cos(t)] N.m: equation (1) with Gamma = I. The constant parts are
about the gravity torques G(q(0)) = [11.42, 0.83] N.m, and q(0) lies where the potential energy
minus the work of constant torques has a minimum, so the arm swings about a stable pose
(q1 within [-1.6, -0.36] rad over 10 s) instead of tumbling: its motion does not amplify
integration errors, and two integrations can be compared to 1e-9 rad.</p>
</html>"));
end ArmBench;

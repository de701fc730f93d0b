within AFTC.Examples;
model ArmPrintedCoriolisBench "Two-link arm with the Coriolis matrix (53) as printed, an external disturbance and an initial speed"
  AFTC.Robots.TwoLinkArm arm(
    tau = {14.4 + 4*sin(time), 7.3 + 2*sin(3*time)},
    d = {0.3*sin(5*time), 0.2*cos(7*time)},
    coriolisAsPrinted = true,
    q0 = {-1.2, 0.3},
    dq0 = {0.4, -0.2}) "Arm of Section 5 with C of (53) as printed";

  annotation (
    experiment(StartTime = 0, StopTime = 10, Interval = 0.01, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The arm of Section 5 with <code>coriolisAsPrinted = true</code> (the Coriolis matrix (53) as
printed), from q(0) = [-1.2, 0.3] rad, dq(0) = [0.4, -0.2] rad/s, driven by
tau = [14.4 + 4 sin(t), 7.3 + 2 sin(3t)] N.m (constant parts about G(q(0)), a stable pose) and
the external disturbance input
d = [0.3 sin(5t), 0.2 cos(7t)] N.m; the built-in disturbance (56) is off.</p>
</html>"));
end ArmPrintedCoriolisBench;

within AFTC.Examples;
model ScaraBench "Horizontal SCARA of Section 6 (g = 0) with prescribed torques and its power balance"
  AFTC.Robots.TwoLinkArm arm(
    tau = {4*sin(time), -2*cos(1.5*time)},
    g = 0) "Horizontal SCARA: no gravity torque in its plane";
  AFTC.Units.Energy work(start = 0, fixed = true) "Work done by the joint torques";

equation
  der(work) = arm.dq*arm.tau;

  annotation (
    experiment(StartTime = 0, StopTime = 20, Interval = 0.01, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The two-link arm with <code>g = 0</code>: the horizontal SCARA of Section 6, from
q(0) = [0, 0], dq(0) = 0, driven by tau = [4 sin(t), -2 cos(1.5 t)] N.m (the SCARA's masses and
lengths are not given by the paper: the Section 5 values are used). The variable
<code>work</code> integrates the power dq' tau delivered by the joint torques: with the
passivity-consistent Coriolis matrix and no gravity or disturbance, the power balance
Ekin(t) - Ekin(0) = work(t) holds.</p>
</html>"));
end ScaraBench;

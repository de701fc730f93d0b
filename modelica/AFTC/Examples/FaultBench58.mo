within AFTC.Examples;
model FaultBench58 "Actuator fault (58) on prescribed torques"
  AFTC.Faults.ActuatorFault fault(tauIn = {10*sin(time) + 3, 5*cos(2*time)})
    "Default parameters: (58), onset at 8 s";

  annotation (
    experiment(StartTime = 0, StopTime = 20, Interval = 0.01, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The actuator fault with its default parameters, which are (58): Gamma = I for t &lt; 8 s,
Gamma = diag(0.7 + 0.01 sin(10 t), 0.65) from 8 s on, applied to the commanded torques
tauIn = [10 sin(t) + 3, 5 cos(2t)] N.m.</p>
</html>"));
end FaultBench58;

within AFTC.Examples;
model FaultKindsBench "Stuck actuator, bias, rippled loss of effectiveness and total failure, at different onsets"
  AFTC.Faults.ActuatorFault stuckAndBias(
    tauIn = {10*sin(time) + 3, 5*cos(2*time)},
    stuck = {true, false},
    effectiveness = {0.7, 0.5},
    rippleAmplitude = {0, 0.1},
    rippleOmega = {0, 3},
    bias = {0, 1.5},
    tOnset = {2.5, 4}) "Joint 1 stuck from 2.5 s; joint 2 at 0.5 + 0.1 sin(3t) with a 1.5 N.m bias from 4 s";
  AFTC.Faults.ActuatorFault totalFailure(
    tauIn = {4*cos(time), -2 + sin(5*time)},
    effectiveness = {0, 0},
    rippleAmplitude = {0, 0},
    rippleOmega = {0, 0},
    tOnset = {0, 6}) "Total failure of joint 1 from the start, of joint 2 from 6 s";
  AFTC.Faults.ActuatorFault stuckFromStart(
    tauIn = {4*cos(time), -2 + sin(5*time)},
    stuck = {true, true},
    tOnset = {0, 7.25}) "Joint 1 stuck from the start, joint 2 stuck from 7.25 s";

  annotation (
    experiment(StartTime = 0, StopTime = 10, Interval = 0.01, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The fault kinds other than (58), on prescribed commanded torques:</p>
<ul>
<li><code>stuckAndBias</code>: joint 1 stuck at 2.5 s (tauOut holds tauIn(2.5 s)); joint 2 from 4 s
at effectiveness 0.5 + 0.1 sin(3t) with an additive bias of 1.5 N.m.</li>
<li><code>totalFailure</code>: effectiveness 0 on joint 1 from the start time and on joint 2
from 6 s.</li>
<li><code>stuckFromStart</code>: joint 1 stuck from the start time (tauOut holds tauIn(0)), joint 2
stuck from 7.25 s.</li>
</ul>
</html>"));
end FaultKindsBench;

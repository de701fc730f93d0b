within AFTC.Faults;
model ActuatorFault "Actuator faults per joint: loss of effectiveness (58), bias, stuck actuator, total failure"
  import AFTC.Units;

  parameter Units.DimensionlessRatio effectiveness[2] = {0.7, 0.65}
    "Effectiveness after the onset (0: total failure)";
  parameter Units.DimensionlessRatio rippleAmplitude[2] = {0.01, 0}
    "Amplitude of the sinusoidal ripple of the effectiveness";
  parameter Units.AngularFrequency rippleOmega[2] = {10, 0}
    "Angular frequency of the ripple";
  parameter Units.Torque bias[2] = {0, 0} "Additive torque bias after the onset";
  parameter Units.Time tOnset[2] = {8, 8} "Onset times of the faults";
  parameter Boolean stuck[2] = {false, false}
    "true: from the onset the actuator holds the torque it had at the onset";
  parameter Boolean captureAtOnset = true
    "false: no capture of the stuck torque (stuck must then be false), for an exporter without events"
    annotation (Evaluate = true);

  input Units.Torque tauIn[2](start = zeros(2)) "Commanded joint torques";
  output Units.Torque tauOut[2] "Joint torques delivered";
  output Units.DimensionlessRatio gamma[2] "Actuator health in effect, the diagonal of Gamma(t)";

  Units.Torque tauStuck[2] "Commanded torques captured at the onsets";

protected
  discrete Units.Torque tauStuck1(start = 0, fixed = true) "Torque captured at the onset of joint 1";
  discrete Units.Torque tauStuck2(start = 0, fixed = true) "Torque captured at the onset of joint 2";

equation
  // One scalar when-equation per joint: the capture at each joint's own onset (and at the
  // start, so that an onset at the start time is captured too). The capture is an event:
  // captureAtOnset = false (fixed at translation) leaves it out for an event-free export.
  if captureAtOnset then
    when {initial(), time >= tOnset[1]} then
      tauStuck1 = tauIn[1];
    end when;
    when {initial(), time >= tOnset[2]} then
      tauStuck2 = tauIn[2];
    end when;
  else
    tauStuck1 = 0;
    tauStuck2 = 0;
  end if;
  tauStuck = {tauStuck1, tauStuck2};
  for i in 1:2 loop
    assert(effectiveness[i] - abs(rippleAmplitude[i]) >= 0 and
      effectiveness[i] + abs(rippleAmplitude[i]) <= 1,
      "ActuatorFault: effectiveness +- |rippleAmplitude| must lie within [0, 1]");
    assert(captureAtOnset or not stuck[i],
      "ActuatorFault: stuck needs captureAtOnset = true (the capture at the onset is an event)");
  end for;
  // (1), (58): tauOut = Gamma(t) tauIn (+ bias), one scalar equation per joint. noEvent: the
  // switch at the onset changes no state, so no event is needed to place it.
  gamma[1] = if noEvent(time < tOnset[1]) then 1 elseif stuck[1] then 0
    else effectiveness[1] + rippleAmplitude[1]*sin(rippleOmega[1]*time);
  gamma[2] = if noEvent(time < tOnset[2]) then 1 elseif stuck[2] then 0
    else effectiveness[2] + rippleAmplitude[2]*sin(rippleOmega[2]*time);
  tauOut[1] = if noEvent(time < tOnset[1]) then tauIn[1] elseif stuck[1] then tauStuck1
    else gamma[1]*tauIn[1] + bias[1];
  tauOut[2] = if noEvent(time < tOnset[2]) then tauIn[2] elseif stuck[2] then tauStuck2
    else gamma[2]*tauIn[2] + bias[2];

  annotation (experiment(StopTime = 20, Interval = 0.001, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The actuator health Gamma(t) of equation (1), per joint i. Before <code>tOnset[i]</code>:
gamma = 1 and tauOut = tauIn. From <code>tOnset[i]</code> on:</p>
<pre>  gamma  = effectiveness + rippleAmplitude sin(rippleOmega t)
  tauOut = gamma tauIn + bias</pre>
<p>With <code>stuck[i] = true</code> the actuator is stuck from the onset: tauOut holds the value
tauIn had at the onset (captured by a when-equation at the onset, and at the start so that an onset at the start
time is captured too, in <code>tauStuck</code>) and gamma = 0.
A total failure is <code>effectiveness = 0</code> (with no ripple and no bias, tauOut = 0).</p>
<p>The defaults are (58): Gamma = I for t &lt; 8 s and Gamma = diag(0.7 + 0.01 sin(10 t), 0.65)
for t &gt;= 8 s. Valid parameters satisfy 0 &lt;= effectiveness - |rippleAmplitude| and
effectiveness + |rippleAmplitude| &lt;= 1 (gamma0 &lt;= gamma &lt;= 1 in the paper).</p>
</html>"));
end ActuatorFault;

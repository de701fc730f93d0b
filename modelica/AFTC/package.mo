within;
package AFTC "Plant, harmonic-drive and actuator-fault models for adaptive fault-tolerant control (AFTC-ISM)"
  annotation (
    version = "0.1.0",
    Documentation(info = "<html>
<p>Models of the AFTC-ISM paper (adaptive fault-tolerant tracking control of robot manipulators
with an integral sliding mode): the rigid two-link arm of equation (1) with (52)-(55), the
harmonic drives of the SCARA experiment of Section 6, and the actuator faults of (58).</p>
<ul>
<li><code>AFTC.Robots.TwoLinkArm</code>: M(q) ddq + C(q,dq) dq + G(q) = tau + d + dGen(t), (1).</li>
<li><code>AFTC.Actuators.HarmonicDrive</code>: torque limit, first-order lag, gear ratio, friction.</li>
<li><code>AFTC.Faults.ActuatorFault</code>: loss of effectiveness (58), bias, stuck actuator, total failure.</li>
<li><code>AFTC.Examples</code>: open-loop test benches with prescribed torques.</li>
</ul>
<p>The package stands alone: it declares its own SI unit types (<code>AFTC.Units</code>) and
constants (<code>AFTC.Constants</code>) and uses no Modelica Standard Library class. Names, units
and defaults are those of <code>docs/models.md</code>, shared with the FMUs.</p>
</html>"));
end AFTC;

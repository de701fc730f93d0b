within AFTC;
package Examples "Open-loop test benches"
  annotation (Documentation(info = "<html>
<p>Open-loop test benches: each drives a model of the package with prescribed torques (inputs
bound by modification to functions of time) and serves as a test case, against an independent
integration of the same equations and against the FMUs of the same models.</p>
<ul>
<li><code>ArmBench</code>: the arm of Section 5 with gravity and the disturbance (56).</li>
<li><code>ArmPrintedCoriolisBench</code>: the same arm with the Coriolis matrix (53) as printed, an
external disturbance input and an initial speed.</li>
<li><code>ScaraBench</code>: the horizontal SCARA of Section 6 (g = 0), with its power balance.</li>
<li><code>DriveBench</code>: the harmonic drives in saturation, with lag and friction.</li>
<li><code>FaultBench58</code>: the actuator fault (58).</li>
<li><code>FaultKindsBench</code>: stuck actuator, bias, rippled loss of effectiveness, total failure,
different onsets.</li>
<li><code>ScaraChainBench</code>: drives, fault (58) and SCARA in series, open loop.</li>
</ul>
</html>"));
end Examples;

within AFTC;
package Actuators "Actuator models"
  annotation (Documentation(info = "<html>
<p>Actuator models. <code>HarmonicDrive</code> is the servo and harmonic-drive pair of each
joint of the SCARA of Section 6: torque limit, optional first-order lag, gear ratio and joint
friction.</p>
</html>"));
end Actuators;

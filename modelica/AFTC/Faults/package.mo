within AFTC;
package Faults "Actuator fault models"
  annotation (Documentation(info = "<html>
<p>Actuator fault models. <code>ActuatorFault</code> applies the actuator health Gamma(t) of
equation (1) between the controller and the arm: with its defaults it is (58).</p>
</html>"));
end Faults;

within AFTC;
package Robots "Manipulator models"
  annotation (Documentation(info = "<html>
<p>Rigid-body manipulator models. <code>TwoLinkArm</code> is the two-link arm of equation (1)
with M, C, G of (52)-(55); with <code>g = 0</code> it is the horizontal SCARA of Section 6.</p>
</html>"));
end Robots;

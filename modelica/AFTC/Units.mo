within AFTC;
package Units "SI unit types of the package"
  type Angle = Real (final quantity = "Angle", final unit = "rad", displayUnit = "deg")
    "Joint angle"
    annotation (Documentation(info = "<html><p>Plane angle, rad.</p></html>"));
  type AngularVelocity = Real (final quantity = "AngularVelocity", final unit = "rad/s",
      displayUnit = "deg/s")
    "Joint speed"
    annotation (Documentation(info = "<html><p>Angular velocity, rad/s, shown in deg/s.</p></html>"));
  type AngularFrequency = Real (final quantity = "AngularFrequency", final unit = "rad/s")
    "Angular frequency of a sinusoid"
    annotation (Documentation(info = "<html><p>Angular frequency of a sinusoid, rad/s (the
rate of its phase, not a joint speed: shown in rad/s).</p></html>"));
  type AngularAcceleration = Real (final quantity = "AngularAcceleration", final unit = "rad/s2",
      displayUnit = "deg/s2")
    "Joint acceleration"
    annotation (Documentation(info = "<html><p>Angular acceleration, rad/s2, shown in deg/s2.</p></html>"));
  type Torque = Real (final quantity = "Torque", final unit = "N.m")
    "Torque"
    annotation (Documentation(info = "<html><p>Torque, N.m.</p></html>"));
  type Mass = Real (final quantity = "Mass", final unit = "kg", min = 0)
    "Mass"
    annotation (Documentation(info = "<html><p>Mass, kg.</p></html>"));
  type Length = Real (final quantity = "Length", final unit = "m")
    "Length"
    annotation (Documentation(info = "<html><p>Length, m.</p></html>"));
  type Inertia = Real (final quantity = "MomentOfInertia", final unit = "kg.m2", min = 0)
    "Moment of inertia"
    annotation (Documentation(info = "<html><p>Moment of inertia, kg.m2.</p></html>"));
  type Acceleration = Real (final quantity = "Acceleration", final unit = "m/s2")
    "Linear acceleration"
    annotation (Documentation(info = "<html><p>Acceleration, m/s2 (gravity).</p></html>"));
  type Time = Real (final quantity = "Time", final unit = "s")
    "Time"
    annotation (Documentation(info = "<html><p>Time, s.</p></html>"));
  type Energy = Real (final quantity = "Energy", final unit = "J")
    "Energy"
    annotation (Documentation(info = "<html><p>Energy, J.</p></html>"));
  type RotationalDampingConstant = Real (final quantity = "RotationalDampingConstant",
      final unit = "N.m.s/rad")
    "Viscous friction coefficient"
    annotation (Documentation(info = "<html><p>Rotational damping constant, N.m.s/rad.</p></html>"));
  type DimensionlessRatio = Real (final quantity = "DimensionlessRatio", final unit = "1")
    "Dimensionless ratio"
    annotation (Documentation(info = "<html><p>Dimensionless ratio (gear ratio, actuator
effectiveness, saturation flag), unit 1.</p></html>"));

  annotation (Documentation(info = "<html>
<p>The SI unit types used by every variable of <code>AFTC</code>, with the unit strings of
<code>docs/models.md</code> and of the FMUs' <code>modelDescription.xml</code>. They stand in for
<code>Modelica.Units.SI</code>, which is not available.</p>
</html>"));
end Units;

within AFTC;
package Constants "Mathematical constants"
  final constant Real pi = 3.14159265358979323846 "Ratio of a circle's circumference to its diameter";

  annotation (Documentation(info = "<html>
<p>Mathematical constants, declared here because the package does not depend on the Modelica
Standard Library (<code>AFTC.Constants.pi</code> replaces <code>Modelica.Constants.pi</code>).</p>
</html>"));
end Constants;

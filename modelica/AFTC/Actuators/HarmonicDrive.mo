within AFTC.Actuators;
model HarmonicDrive "Two joint drives: torque limit, first-order lag, gear ratio, friction"
  import AFTC.Units;

  parameter Units.Torque tauMax[2] = {51.2, 16} "Joint torque limits (rated motor torque times ratio)";
  parameter Units.DimensionlessRatio ratio[2] = {80, 50} "Gear ratios of the harmonic drives";
  parameter Units.Time Tlag[2] = {0, 0} "Time constants of the torque lag (0: no lag)";
  parameter Units.RotationalDampingConstant fv[2] = {0, 0} "Viscous friction coefficients";
  parameter Units.Torque fc[2] = {0, 0} "Coulomb friction torques";
  parameter Units.AngularVelocity dqSmooth = 0.01 "Smoothing speed of the Coulomb friction";

  input Units.Torque tauRef[2](start = zeros(2)) "Requested joint torques";
  input Units.AngularVelocity dq[2] = zeros(2) "Joint speeds, for the friction";

  output Units.Torque tau[2] "Delivered joint torques";
  output Units.Torque tauMotor[2] "Motor-side torques";
  output Units.DimensionlessRatio saturated[2] "1 while the request exceeds tauMax, else 0";

  Units.Torque tauSat[2] "Requested torques clamped to the limits";
  Units.Torque tauLag[2] "Lagged torques (tauSat where Tlag = 0)";

protected
  parameter Units.AngularVelocity dqSmoothDivisor = if dqSmooth > 0 then dqSmooth else 1
    "dqSmooth, or 1 where the assert refuses it";
  Units.Torque xLag[2] "State of the lag; equals tauLag where Tlag > 0, constant where Tlag = 0";

initial equation
  xLag = tauSat;

equation
  assert(min(tauMax) > 0, "HarmonicDrive: tauMax must be > 0");
  assert(min(ratio) > 0, "HarmonicDrive: ratio must be > 0");
  assert(min(Tlag) >= 0, "HarmonicDrive: Tlag must be >= 0 (0: no lag)");
  assert(min(fv) >= 0 and min(fc) >= 0, "HarmonicDrive: fv and fc must be >= 0");
  assert(dqSmooth > 0, "HarmonicDrive: dqSmooth must be > 0");
  for i in 1:2 loop
    tauSat[i] = min(max(tauRef[i], -tauMax[i]), tauMax[i]);
    der(xLag[i]) = if Tlag[i] > 0 then (tauSat[i] - xLag[i])/Tlag[i] else 0;
    tauLag[i] = if Tlag[i] > 0 then xLag[i] else tauSat[i];
    tauMotor[i] = tauLag[i]/ratio[i];
    // dqSmoothDivisor lets the assert on dqSmooth report a bad value before a division by
    // zero does; a parameter, not an if-expression here, so that dqSmooth stays tunable
    tau[i] = tauLag[i] - fv[i]*dq[i] - fc[i]*tanh(dq[i]/dqSmoothDivisor);
    // noEvent: a flag, read at each sample, that switches no equation
    saturated[i] = if noEvent(abs(tauRef[i]) > tauMax[i]) then 1 else 0;
  end for;

  annotation (experiment(StopTime = 20, Interval = 0.001, Tolerance = 1e-10),
    Documentation(info = "<html>
<p>The drives of the two joints. Per joint i:</p>
<pre>  tauSat   = clamp(tauRef, -tauMax, tauMax)
  Tlag der(tauLag) = tauSat - tauLag,  tauLag(0) = tauSat(0)   (Tlag &gt; 0)
  tauLag   = tauSat                                            (Tlag = 0)
  tauMotor = tauLag / ratio
  tau      = tauLag - fv dq - fc tanh(dq / dqSmooth)
  saturated = 1 while |tauRef| &gt; tauMax, else 0</pre>
<p>The defaults are the SCARA of Section 6: harmonic drives of ratios 1:80 and 1:50 and joint
torque limits 51.2 and 16 N.m (rated motor torques 0.64 and 0.32 N.m times the ratio). The lag and
the friction are not given by the paper: they default to zero. Whether a joint has a lag is
decided by the parameter <code>Tlag</code>. The lag's state is the protected <code>xLag</code>,
a state for every joint: <code>tauLag = xLag</code> where <code>Tlag &gt; 0</code>,
<code>tauLag = tauSat</code> where <code>Tlag = 0</code> (then <code>xLag</code> keeps its initial
value). This single structure serves both cases, so that a tool need not switch a variable
between state and algebraic on a parameter value.</p>
</html>"));
end HarmonicDrive;

# Section 6 of the AFTC-ISM paper as a simulated experiment: AFTC-ISM with the Table 3 gains.
# No robot is at hand, so the SCARA is simulated. Its masses, lengths and friction are not given
# in the paper; the values below are this project's documented assumptions:
#   - horizontal SCARA: g = 0;
#   - links m1 = 6 kg, m2 = 4 kg, l1 = 0.4 m, l2 = 0.3 m; joint-side inertias J1 = J2 = 5 kg.m2,
#     chosen so that the paper's own bound (12) with Table 3's gb1 = 0.09, gb2 = 0.2 holds
#     (the smallest eigenvalue of M(q) stays in [5.1, 5.4] kg.m2, inside [1/gb2, 1/gb1]);
#   - harmonic drives 1:80 and 1:50, joint torque limits 51.2 and 16 N.m (Section 6), viscous
#     friction 1.0 / 0.5 N.m.s/rad and Coulomb friction 2.0 / 0.8 N.m (about 4-5 % of the limits);
#   - encoders: 2500 lines x 4 = 10000 counts per motor revolution, read through the drive
#     (joint resolution 7.9e-6 / 1.3e-5 rad), velocity by differencing (EncoderSensor).
# Sampling 2 ms, q(0) = [0, 0], reference (68), fault (58) from t = 8 s, no external disturbance.
# The nominal model of the model-based controllers has 0.8 times the link masses, as in Section 5.
name: section6_aftc_ism
description: Section 6 study (simulated SCARA), AFTC-ISM
time: {start: 0.0, stop: 20.0, step: 0.002}
components:
  arm:
    fmu: ../../fmus/dist/TwoLinkArm.fmu
    parameters: {m1: 6.0, m2: 4.0, l1: 0.4, l2: 0.3, J1: 5.0, J2: 5.0, g: 0.0, disturbance: false}
    start: {q: [0.0, 0.0], dq: [0.0, 0.0]}
  fault:
    fmu: ../../fmus/dist/ActuatorFault.fmu      # defaults are (58)
  drive:
    fmu: ../../fmus/dist/HarmonicDrive.fmu
    parameters: {tauMax: [51.2, 16.0], ratio: [80.0, 50.0], fv: [1.0, 0.5], fc: [2.0, 0.8], dqSmooth: 0.01}
  sensor:
    python: cosim.aftc.sensors:EncoderSensor
    period: 0.002
    parameters: {counts_per_rev: 10000.0, ratio: [80.0, 50.0], quantizer: floor, cutoff_hz: 0.0}
  reference:
    source: reference68      # (68) as read in docs/equations.md, R18. The other reading,
    # -(pi/2) sin(0.5 t + pi/4) for joint 1 and its mirror for joint 2, is
    # parameters: {amplitude: [-1.5707963267948966, 1.5707963267948966], phase: 0.7853981633974483}
  monitor:                 # the drive as read at each base step (R25, R26); no period: the step
    python: cosim.aftc.sensors:DriveMonitor
  controller:
    python: cosim.aftc.controllers:AftcIsm
    period: 0.002
    parameters:
      vartheta0: 0.7
      vartheta1: 0.7
      gb1: 0.09
      gb2: 0.2
      kappa: 0.01
      r: 0.5
      alpha: [30.0, 10.0]
      beta: [70.0, 40.0]
      gamma0: 0.65
      gamma1: 0.5
      vartheta: 1.0          # (25): not given in the paper
      coupling: solve        # (26)-(27) solved; "delayed" is the alternative
      nominal: {m1: 4.8, m2: 3.2, l1: 0.4, l2: 0.3, J1: 5.0, J2: 5.0, g: 0.0}   # nominal model: 0.8 x the link masses, g = 0
connections:
  - reference.qRef -> controller.qRef
  - reference.dqRef -> controller.dqRef
  - reference.ddqRef -> controller.ddqRef
  - arm.q -> sensor.q
  - sensor.q -> controller.q
  - sensor.dq -> controller.dq
  - controller.tau -> fault.tauIn
  - fault.tauOut -> drive.tauRef
  - arm.dq -> drive.dq
  - drive.tau -> arm.tau
  - drive.tau -> monitor.driveTau
  - drive.saturated -> monitor.driveSaturated
  - monitor.tauApplied -> controller.tauApplied
  - monitor.saturated -> controller.saturated
metrics:
  window: [3.0, 20.0]
  e: controller.e
  edot: controller.de
  S: controller.S
  tau: controller.tau

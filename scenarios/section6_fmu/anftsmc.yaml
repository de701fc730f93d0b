# The study of section6/anftsmc.yaml with every component an FMU: the reference, the controller and the encoder are
# the C FMUs of fmus/ (fmus/README.md), with the parameters of the Python scenario under the
# FMU's names (options as Booleans: coupling: solve is coupling_delayed: false). Same plant, fault
# and metrics; tests/test_fmu_controllers.py compares the two. The original's notes:
# Section 6 of the AFTC-ISM paper as a simulated experiment: ANFTSMC with the Table 3 gains.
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
name: section6_fmu_anftsmc
description: Section 6 study (simulated SCARA), ANFTSMC, all components FMUs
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
    fmu: ../../fmus/dist/EncoderSensor.fmu
    period: 0.002
    parameters: {counts_per_rev: 10000.0, ratio: [80.0, 50.0], quantizer_round: false, cutoff_hz: 0.0, samplingPeriod: 0.002}
  reference:
    fmu: ../../fmus/dist/Reference68.fmu   # (68), docs/equations.md's reading. The other reading (docs/equations.md
    # gives -(pi/2) sin(0.5 t + pi/4) for joint 1; joint 2 by symmetry) is
    # parameters: {amplitude: [-1.5707963267948966, 1.5707963267948966], phase: 0.7853981633974483}
  controller:
    fmu: ../../fmus/dist/Anftsmc.fmu
    period: 0.002
    parameters:
      samplingPeriod: 0.002   # = period
      a: 1.1                 # as printed: violates a > b of (63); the run records it
      b: 1.6666666666666667
      eta: 50.0
      k1: [10.0, 30.0]
      k2: [2.0, 1.0]
      Lambda: [150.0, 100.0]
      lambda0: 0.7
      lambda1: 0.7
      lambda2: 0.7
      m1: 4.8                # nominal model: 0.8 x the link masses, g = 0
      m2: 3.2
      l1: 0.4
      l2: 0.3
      J1: 5.0
      J2: 5.0
      g: 0.0
connections:
  - reference.qRef -> controller.qRef
  - reference.dqRef -> controller.dqRef
  - reference.ddqRef -> controller.ddqRef
  - arm.q -> sensor.qIn
  - sensor.q -> controller.q
  - sensor.dq -> controller.dq
  - controller.tau -> fault.tauIn
  - fault.tauOut -> drive.tauRef
  - arm.dq -> drive.dq
  - drive.tau -> arm.tau
metrics:
  window: [3.0, 20.0]
  e: controller.e
  edot: controller.de
  S: controller.S
  tau: controller.tau

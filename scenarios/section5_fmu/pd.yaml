# The study of section5/pd.yaml with every component an FMU: the reference and the controller are
# the C FMUs of fmus/ (fmus/README.md), with the parameters of the Python scenario under the
# FMU's names (options as Booleans: coupling: solve is coupling_delayed: false). Same plant, fault
# and metrics; tests/test_fmu_controllers.py compares the two. The original's notes:
# Section 5 of the AFTC-ISM paper: computed-torque PD (baseline, not in the paper) with the gains designed by python-control.
# Plant: the Section 5 arm (m1 = 0.5, m2 = 1.5 kg) with the disturbance (56) inside the FMU's
# integrator; fault (58) from t = 8 s; reference (57); 1 ms sampling; 20 s (the paper gives no
# final time). The controller's nominal model is its own (m1 = 0.4, m2 = 1.2 kg, the default).
name: section5_fmu_pd
description: Section 5 study, computed-torque PD (baseline, not in the paper) on the nominal model, LQR gains, all components FMUs
time: {start: 0.0, stop: 20.0, step: 0.001}
components:
  arm:
    fmu: ../../fmus/dist/TwoLinkArm.fmu
    parameters: {m1: 0.5, m2: 1.5, l1: 1.0, l2: 0.8, J1: 5.0, J2: 5.0, g: 9.8, disturbance: true}
    start: {q: [1.0, 1.0], dq: [0.0, 0.0]}
  fault:
    fmu: ../../fmus/dist/ActuatorFault.fmu      # defaults are (58)
  reference:
    fmu: ../../fmus/dist/Reference57.fmu
  controller:
    fmu: ../../fmus/dist/ComputedTorquePd.fmu
    period: 0.001
    parameters:
      samplingPeriod: 0.001   # = period
      q_e: 10000.0           # LQR weights of the error dynamics: Kp = 100, Kd = 14.1
      q_de: 0.0
      r_u: 1.0
connections:
  - reference.qRef -> controller.qRef
  - reference.dqRef -> controller.dqRef
  - reference.ddqRef -> controller.ddqRef
  - arm.q -> controller.q
  - arm.dq -> controller.dq
  - controller.tau -> fault.tauIn
  - fault.tauOut -> arm.tau
metrics:
  window: [3.0, 20.0]
  e: controller.e
  edot: controller.de
  tau: controller.tau

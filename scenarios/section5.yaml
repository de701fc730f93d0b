# The paper's Section 5 simulation: two-link arm with the disturbance (56), actuator fault (58)
# from t = 8 s, reference (57), 1 ms sampling, 20 s. Closed by the computed-torque PD baseline
# until the paper's controllers take its place (change `python:` and `parameters:`).
name: section5
description: >
  Section 5 of the AFTC-ISM paper: arm (52)-(56), fault (58), reference (57), PD baseline.
time: {start: 0.0, stop: 20.0, step: 0.001}
algorithm: gauss-seidel
components:
  reference:
    source: reference57                      # q_ref (57) with dq_ref and ddq_ref
  controller:
    python: "cosim.controllers.pd:ComputedTorquePd"
    period: 0.001                            # 1 ms sampling, torque held in between
  fault:
    fmu: ../fmus/dist/ActuatorFault.fmu      # defaults are (58): onset 8 s
  drive:
    fmu: ../fmus/dist/HarmonicDrive.fmu
    parameters:
      tauMax: [1.0e+6, 1.0e+6]                 # Section 5 has no torque limit: pass-through
  arm:
    fmu: ../fmus/dist/TwoLinkArm.fmu
    parameters: {disturbance: true}          # (56) evaluated inside the arm's integrator
    start: {q: [1.0, 1.0], dq: [0.0, 0.0]}
connections:
  - reference.qRef -> controller.qRef
  - reference.dqRef -> controller.dqRef
  - reference.ddqRef -> controller.ddqRef
  - arm.q -> controller.q
  - arm.dq -> controller.dq
  - controller.tau -> fault.tauIn
  - fault.tauOut -> drive.tauRef
  - arm.dq -> drive.dq
  - drive.tau -> arm.tau
record:
  interval: 0.001
  variables: [arm.q, arm.dq, reference.qRef, controller.tau, fault.gamma, drive.tau]
metrics:
  window: [3.0, 20.0]                        # (66)-(67): samples with t > 3 s
  e: controller.e
  edot: controller.de
  tau: controller.tau

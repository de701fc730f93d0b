# Section 5 of the AFTC-ISM paper: RFTC-ISM with the Table 1 gains.
# Plant: the Section 5 arm (m1 = 0.5, m2 = 1.5 kg) with the disturbance (56) inside the FMU's
# integrator; fault (58) from t = 8 s; reference (57); 1 ms sampling; 20 s (the paper gives no
# final time). The controller's nominal model is its own (m1 = 0.4, m2 = 1.2 kg, the default).
name: section5_rftc_ism
description: Section 5 study, RFTC-ISM (16)-(30), known k0 and k1
time: {start: 0.0, stop: 20.0, step: 0.001}
components:
  arm:
    fmu: ../../fmus/dist/TwoLinkArm.fmu
    parameters: {m1: 0.5, m2: 1.5, l1: 1.0, l2: 0.8, J1: 5.0, J2: 5.0, g: 9.8, disturbance: true}
    start: {q: [1.0, 1.0], dq: [0.0, 0.0]}
  fault:
    fmu: ../../fmus/dist/ActuatorFault.fmu      # defaults are (58)
  reference:
    source: reference57
  monitor:                 # the drive as read at each base step (R25, R26); no period: the step
    python: cosim.aftc.sensors:DriveMonitor
    parameters: {limited: false}   # no drive: no limits
  controller:
    python: cosim.aftc.controllers:RftcIsm
    period: 0.001
    parameters:
      k0: 10.0               # (30): not given in the paper
      k1: 1.0                # (30): not given in the paper
      gb1: 0.09
      gb2: 0.2
      kappa: 0.1
      r: 0.5
      alpha: 3.0
      beta: 7.0
      gamma0: 0.65
      gamma1: 0.5
      vartheta: 1.0          # (25): not given in the paper
      coupling: solve        # (26)-(27) solved; "delayed" is the alternative
connections:
  - reference.qRef -> controller.qRef
  - reference.dqRef -> controller.dqRef
  - reference.ddqRef -> controller.ddqRef
  - arm.q -> controller.q
  - arm.dq -> controller.dq
  - controller.tau -> fault.tauIn
  - fault.tauOut -> arm.tau
  - fault.tauOut -> monitor.driveTau
  - monitor.tauApplied -> controller.tauApplied
  - monitor.saturated -> controller.saturated
metrics:
  window: [3.0, 20.0]
  e: controller.e
  edot: controller.de
  S: controller.S
  tau: controller.tau

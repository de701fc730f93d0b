# The paper's Section 5 simulation: two-link arm with the disturbance (56), actuator fault (58)
# from t = 8 s, reference (57), 1 ms sampling, 20 s. Closed by the computed-torque PD baseline
# until the paper's controllers take its place (change `python:` and `parameters:`).
# The HarmonicDrive is a pass-through here (Section 5 states no torque limit or friction).
name: section5                         # used for the default output folder results/section5
description: >                         # free text
  Section 5 of the AFTC-ISM paper: arm (52)-(56), fault (58), reference (57), PD baseline.
time: {start: 0.0, stop: 20.0, step: 0.001}   # s; stop - start must be a multiple of step
algorithm: gauss-seidel                # or jacobi (each feedthrough link then adds a step of delay)
components:                            # instance name -> exactly one of source / python / fmu
  reference:
    source: reference57                # built-in source: reference57, reference68, step, ramp, sines
  controller:
    python: "cosim.aftc.controllers.pd:ComputedTorquePd"   # package.module:Class, or file.py:Class
                                       # (a path relative to this file); a StepFunction subclass
    period: 0.001                      # s, a multiple of time.step (default: time.step)
    parameters: {}                     # keyword arguments of the class's __init__ (names checked)
  fault:
    fmu: ActuatorFault                 # an FMU by name (`cosim fmu` lists them) or the path
                                       # of an FMU file, relative to this file; defaults are (58)
  drive:
    fmu: HarmonicDrive
    parameters:                        # FMU parameters by variable name; a list sets an array:
      tauMax: [1.0e+6, 1.0e+6]         # tauMax[1], tauMax[2]. Write exponents with a sign:
                                       # YAML 1.1 reads 1.0e6 as a string
  arm:
    fmu: TwoLinkArm
    parameters: {disturbance: true}    # Boolean parameters as YAML booleans
    start: {q: [1.0, 1.0], dq: [0.0, 0.0]}   # start values of the states
connections:                           # "source.output -> destination.input"
  - reference.qRef -> controller.qRef  # whole arrays: qRef[1] -> qRef[1], qRef[2] -> qRef[2]
  - reference.dqRef -> controller.dqRef
  - reference.ddqRef -> controller.ddqRef
  - arm.q -> controller.q
  - arm.dq -> controller.dq
  - controller.tau -> fault.tauIn
  - fault.tauOut -> drive.tauRef
  - arm.dq -> drive.dq                 # an output may feed several inputs
  - drive.tau -> arm.tau               # scalars work too: drive.tau[1] -> arm.tau[1]
record:
  interval: 0.001                      # s, a multiple of time.step (default: every step)
  variables: [arm.q, arm.dq, reference.qRef, controller.tau, fault.gamma, drive.tau]
                                       # default: every output of every component
metrics:                               # performance indexes (66)-(67)
  window: [3.0, 20.0]                  # samples with 3 < t <= 20 s (default [3, stop])
  e: controller.e                      # -> Ep;  each: one array or a list of scalars
  edot: controller.de                  # -> Ev
  tau: controller.tau                  # -> Etau  (S: ... -> Es)

# An open-loop chain of the project's three FMUs, every component an FMU (so that
# `cosim export-ssp` can write it as an SSP archive and other SSP tools can run it):
# a constant commanded torque -> fault (58) from 8 s -> harmonic drive (lag, viscous friction)
# -> Section 5 arm with the disturbance (56), its speed fed back to the drive's friction.
# The arm starts 0.57 rad from hanging straight down (q = (-pi/2, 0)) and swings about the pose
# the commanded torque holds, damped by the drive's viscous friction: a swing, not a tumble,
# so that rounding is not amplified.
#
# Every connected input starts at the value its source gives at t = 0 (drive.tauRef =
# fault.tauOut(0) = the command): masters that propagate the initial outputs through the
# connections before the first step (libcosim) and masters that start from the inputs' start
# values (cosim with algorithm: jacobi) then take the same first step.
name: chain_fmu
description: constant torque -> fault (58) -> harmonic drive -> arm (52)-(56), open loop, all FMUs
time: {start: 0.0, stop: 10.0, step: 0.001}
components:
  fault:
    fmu: ../fmus/dist/ActuatorFault.fmu        # defaults are (58): Gamma from t = 8 s
    start: {tauIn: [2.0, 1.0]}   # the commanded torque, N.m
  drive:
    fmu: ../fmus/dist/HarmonicDrive.fmu
    parameters: {Tlag: [0.02, 0.05], fv: [0.4, 0.2]}
    start: {tauRef: [2.0, 1.0]}  # = fault.tauOut at t = 0
  arm:
    fmu: ../fmus/dist/TwoLinkArm.fmu
    parameters: {disturbance: true}
    start: {q: [-1.0, 0.5], dq: [0.0, 0.0]}
connections:
  - fault.tauOut -> drive.tauRef
  - drive.tau -> arm.tau
  - arm.dq -> drive.dq

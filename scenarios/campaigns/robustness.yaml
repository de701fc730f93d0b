# Robustness of the Section 5 study: AFTC-ISM, ANFTSMC, FIBC and the computed-torque baseline
# against plant mass errors and the time and severity of the actuator fault (58).
#
#   cosim sweep scenarios/campaigns/robustness.yaml --out results/robustness
#   cosim report results/robustness
#
# Every controller sees the same 200 sampled plants and faults (sample j is drawn from the seed
# and j alone), so pass rates and worst cases compare controllers on identical conditions.
name: robustness
description: >
  Section 5 (reference (57), disturbance (56), fault of the form (58)) with plant masses
  m1, m2 within +-20 % of 0.5 and 1.5 kg (the controllers keep their nominal model 0.4, 1.2 kg),
  fault onset uniform in [4, 12] s on both joints, and effectiveness uniform in [0.5, 0.9]
  per joint (joint 1 keeps the 0.01 sin(10 t) ripple of (58)).
seed: 20260514
runs: 200
pass_rate_goal: 0.95
variants:
  - {name: aftc_ism, base: ../section5/aftc_ism.yaml}
  - {name: anftsmc, base: ../section5/anftsmc.yaml}
  - {name: fibc, base: ../section5/fibc.yaml}
  - {name: pd, base: ../section5/pd.yaml}
monte_carlo:
  components.arm.parameters.m1: {relative: 0.2}
  components.arm.parameters.m2: {relative: 0.2}
  components.fault.parameters.tOnset: {distribution: uniform, low: 4.0, high: 12.0}
  components.fault.parameters.effectiveness[1]: {distribution: uniform, low: 0.5, high: 0.9}
  components.fault.parameters.effectiveness[2]: {distribution: uniform, low: 0.5, high: 0.9}
requirements:
  # Steady-state tracking, from the paper's own claim for AFTC-ISM (about 5e-3 and 10e-3 rad),
  # over the whole horizon after the initial transient, fault included.
  - name: e1_steady
    kind: bound
    signal: "controller.e[1]"
    max: 5.0e-3
    t_from: 3.0
    description: "|e1| <= 5e-3 rad for t >= 3 s"
  - name: e2_steady
    kind: bound
    signal: "controller.e[2]"
    max: 1.0e-2
    t_from: 3.0
    description: "|e2| <= 1e-2 rad for t >= 3 s"
  # Tracking quality (66): Table 2's best figure for a fault-tolerant law is 1.7e-3; 5e-3 is
  # the level of FIBC in Table 2.
  - name: Ep
    kind: metric
    metric: Ep
    max: 5.0e-3
    description: "Ep of (66) over t > 3 s <= 5e-3 rad"
  # Fault recovery: both errors back within the steady-state bound of joint 1 (5e-3 rad) at
  # most 1 s after the fault onset.
  - name: fault_recovery
    kind: settling
    signals: ["controller.e[1]", "controller.e[2]"]
    event: components.fault.parameters.tOnset
    event_default: 8.0       # the fault FMU's default onset, (58)
    band: 5.0e-3
    max_time: 1.0
    description: "|e_i| <= 5e-3 rad from 1 s after the fault onset"
  # Control effort: after the initial transient the commanded torque stays within the larger
  # Section 6 drive rating (51.2 N m) on both joints, and Etau of (67) within 35 N m (Table 2's
  # largest figure is 32.06 N m).
  - name: torque_after_transient
    kind: signal_bound
    signals: ["controller.tau[1]", "controller.tau[2]"]
    max: [51.2, 51.2]
    t_from: 3.0
    description: "|tau_i| <= 51.2 N m for t >= 3 s"
  - name: Etau
    kind: metric
    metric: Etau
    max: 35.0
    description: "Etau of (67) over t > 3 s <= 35 N m"

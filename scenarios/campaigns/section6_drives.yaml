# The Section 6 study (simulated SCARA with harmonic drives, see scenarios/section6/) against
# the drives: how often each controller asks for more torque than the drive can give, and how
# long the drives stay saturated, over uncertain link masses, friction and fault.
#
#   cosim sweep scenarios/campaigns/section6_drives.yaml --out results/section6_drives
#   cosim report results/section6_drives
name: section6_drives
description: >
  Section 6 (reference (68), fault of the form (58), drives limited to 51.2 and 16 N m) with link
  masses within +-20 % of 6 and 4 kg, viscous and Coulomb friction within +-20 % of the
  scenario's values, fault onset uniform in [4, 12] s and effectiveness uniform in [0.5, 0.9]
  per joint.
seed: 6
runs: 50
pass_rate_goal: 0.95
variants:
  - {name: aftc_ism, base: ../section6/aftc_ism.yaml}
  - {name: anftsmc, base: ../section6/anftsmc.yaml}
  - {name: fibc, base: ../section6/fibc.yaml}
  - {name: pd, base: ../section6/pd.yaml}
monte_carlo:
  components.arm.parameters.m1: {relative: 0.2}
  components.arm.parameters.m2: {relative: 0.2}
  components.drive.parameters.fv[1]: {relative: 0.2, nominal: 1.0}
  components.drive.parameters.fv[2]: {relative: 0.2, nominal: 0.5}
  components.drive.parameters.fc[1]: {relative: 0.2, nominal: 2.0}
  components.drive.parameters.fc[2]: {relative: 0.2, nominal: 0.8}
  components.fault.parameters.tOnset: {distribution: uniform, low: 4.0, high: 12.0}
  components.fault.parameters.effectiveness[1]: {distribution: uniform, low: 0.5, high: 0.9}
  components.fault.parameters.effectiveness[2]: {distribution: uniform, low: 0.5, high: 0.9}
requirements:
  # The drives: saturated at most 2 % of the time once the start-up transient (1 s) is over,
  # and no request beyond the drive's rating after 3 s.
  - name: saturated
    kind: saturation
    signals: ["drive.saturated[1]", "drive.saturated[2]"]
    max_fraction: 0.02
    t_from: 1.0
    description: "a drive saturated at most 2 % of the time for t >= 1 s"
  - name: torque_request
    kind: signal_bound
    signals: ["fault.tauOut[1]", "fault.tauOut[2]"]   # the requests reaching the drives
    max: [51.2, 16.0]
    t_from: 3.0
    description: "requested |tau_i| <= tauMax_i (51.2, 16 N m) for t >= 3 s"
  # Tracking: Table 4's worst Ep is 0.489 (units not stated); this campaign asks for 0.05 rad.
  - name: Ep
    kind: metric
    metric: Ep
    max: 0.05
    description: "Ep of (66) over t > 3 s <= 0.05 rad"
  - name: e_bounded
    kind: bound
    signals: ["controller.e[1]", "controller.e[2]"]
    max: 0.1
    t_from: 3.0
    description: "|e_i| <= 0.1 rad for t >= 3 s"

# Where Section 6 works: AFTC-ISM and RFTC-ISM with Table 3's gains on the simulated SCARA
# (scenarios/section6/), over
#   - the sampling period T of the controller and the encoder: the master's step time.step,
#     with the controller's and the sensor's period left to default to it;
#   - the joint-side inertia J1 = J2 across the band that (12) allows with Table 3's gb1 = 0.09,
#     gb2 = 0.2: the smallest eigenvalue of M(q) between 5 and 11 kg.m2 for every q, i.e.
#     J from 4.89 to 10.64 kg.m2 with these links (cosim.aftc.section6_map.inertia_band, which
#     tests/test_paper_map.py checks these values against). The controllers' nominal model keeps
#     the plant's inertia, as in scenarios/section6/;
#   - the drive's torque limits on (51.2 / 16 N.m, Section 6) or off;
#   - q(0) = [0, 0], i.e. e(0) = [pi/4, -pi/4] as specified, or the arm started on the
#     reference (68), e(0) = 0.
# A run tracks when it completes, Ep of (66) over 3 s < t <= 20 s is below 1e-2 rad and
# |e_i| stays below 0.5 rad after 3 s (the requirements below). The runs last 21 s so that the
# stop time is a whole number of every period; the index window stays [3, 20] s (the
# scenarios' metrics section).
#
#   cosim sweep scenarios/campaigns/section6_map.yaml --out results/section6_map
#   make paper runs it and writes reports/paper/section6_map.png and .csv.
name: section6_map
description: >
  AFTC-ISM and RFTC-ISM (Table 3 gains) on the simulated SCARA over sampling period x joint-side
  inertia x torque limits x initial error.
retries: 0
variants:
  - name: aftc_ism_J4.9
    base: ../section6/aftc_ism.yaml
    set: {components.arm.parameters.J1: 4.9, components.arm.parameters.J2: 4.9,
          components.controller.parameters.nominal.J1: 4.9, components.controller.parameters.nominal.J2: 4.9}
  - name: aftc_ism_J6.8
    base: ../section6/aftc_ism.yaml
    set: {components.arm.parameters.J1: 6.8, components.arm.parameters.J2: 6.8,
          components.controller.parameters.nominal.J1: 6.8, components.controller.parameters.nominal.J2: 6.8}
  - name: aftc_ism_J8.7
    base: ../section6/aftc_ism.yaml
    set: {components.arm.parameters.J1: 8.7, components.arm.parameters.J2: 8.7,
          components.controller.parameters.nominal.J1: 8.7, components.controller.parameters.nominal.J2: 8.7}
  - name: aftc_ism_J10.6
    base: ../section6/aftc_ism.yaml
    set: {components.arm.parameters.J1: 10.6, components.arm.parameters.J2: 10.6,
          components.controller.parameters.nominal.J1: 10.6, components.controller.parameters.nominal.J2: 10.6}
  - name: rftc_ism_J4.9
    base: ../section6/rftc_ism.yaml
    set: {components.arm.parameters.J1: 4.9, components.arm.parameters.J2: 4.9,
          components.controller.parameters.nominal.J1: 4.9, components.controller.parameters.nominal.J2: 4.9}
  - name: rftc_ism_J6.8
    base: ../section6/rftc_ism.yaml
    set: {components.arm.parameters.J1: 6.8, components.arm.parameters.J2: 6.8,
          components.controller.parameters.nominal.J1: 6.8, components.controller.parameters.nominal.J2: 6.8}
  - name: rftc_ism_J8.7
    base: ../section6/rftc_ism.yaml
    set: {components.arm.parameters.J1: 8.7, components.arm.parameters.J2: 8.7,
          components.controller.parameters.nominal.J1: 8.7, components.controller.parameters.nominal.J2: 8.7}
  - name: rftc_ism_J10.6
    base: ../section6/rftc_ism.yaml
    set: {components.arm.parameters.J1: 10.6, components.arm.parameters.J2: 10.6,
          components.controller.parameters.nominal.J1: 10.6, components.controller.parameters.nominal.J2: 10.6}
grid:
  time.step: [0.0005, 0.001, 0.0015, 0.002]
  components.drive.parameters.tauMax: [[51.2, 16.0], [1.0e+6, 1.0e+6]]
  components.arm.start.q: [[0.0, 0.0], [-0.7853981633974483, 0.7853981633974483]]
  # one value each: the same for every run
  time.stop: [21.0]
  components.controller.period: [null]
  components.sensor.period: [null]
requirements:
  - name: Ep
    kind: metric
    metric: Ep
    max: 1.0e-2
    description: "Ep of (66) over 3 s < t <= 20 s below 1e-2 rad"
  - name: tracks
    kind: bound
    signals: ["controller.e[1]", "controller.e[2]"]
    max: 0.5
    t_from: 3.0
    description: "|e_i| <= 0.5 rad for t > 3 s: no divergence"

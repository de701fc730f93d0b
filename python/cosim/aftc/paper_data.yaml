# The AFTC-ISM paper's published values and this project's readings of it, written once.
# docs/equations.md holds each reading's text under "### <id>. <title>" (tests/test_paper_data.py
# checks the titles); the report (python -m cosim.aftc.paper) reads the values and the titles
# from here (cosim.aftc.paper_data).

published:
  table2:            # Section 5, simulation
    AFTC-ISM: {Ep: 1.7e-3, Ev: 5.7e-3, Es: 9.16e-4, Etau: 19.78}
    ANFTSMC: {Ep: 1.37e-2, Ev: 2.12e-2, Es: 1.39e-2, Etau: 32.06}
    FIBC: {Ep: 5.7e-3, Ev: 10.5e-3, Es: null, Etau: 20.38}
  table4:            # Section 6, experiment; units not stated
    AFTC-ISM: {Ep: 0.1599, Etau: 1.0151}
    ANFTSMC: {Ep: 0.489, Etau: 2.4653}
    FIBC: {Ep: 0.382, Etau: 3.1915}

rankings:            # best first, as Tables 2 and 4 publish them
  table2:
    Ep: [AFTC-ISM, FIBC, ANFTSMC]
    Ev: [AFTC-ISM, FIBC, ANFTSMC]
    Es: [AFTC-ISM, ANFTSMC]
    Etau: [AFTC-ISM, FIBC, ANFTSMC]
  table4:
    Ep: [AFTC-ISM, FIBC, ANFTSMC]
    Etau: [AFTC-ISM, ANFTSMC, FIBC]

readings:            # id, title (as the heading in docs/equations.md), the parameters that set it
  - {id: R1, title: "The Coriolis matrix (53)", parameters: "arm.coriolisAsPrinted, controller.nominal.coriolis_as_printed"}
  - {id: R2, title: "The exponent of ||dq|| in (15), (30), (46), (47)"}
  - {id: R3, title: "M0 in the ISM laws, and the nominal model in all laws"}
  - {id: R4, title: "vartheta of (25)", parameters: "controller.vartheta"}
  - {id: R5, title: "The coupled tau1 and tau2 of (26), (27), (30) and (45), (46)", parameters: "controller.coupling"}
  - {id: R6, title: "How controller states are integrated, and their initial values"}
  - {id: R7, title: "Initial estimates of AFTC-ISM, and k0, k1 of RFTC-ISM"}
  - {id: R8, title: "Onset and sampling of the fault (58)"}
  - {id: R9, title: "Where the disturbance (56) is evaluated"}
  - {id: R10, title: "Final time"}
  - {id: R11, title: "phi2 of FIBC (61)"}
  - {id: R12, title: "phi1' of FIBC (62), and Delta"}
  - {id: R13, title: "FIBC's initial estimate in Table 3"}
  - {id: R14, title: "ANFTSMC's a > b"}
  - {id: R15, title: "ueq of ANFTSMC (64)"}
  - {id: R16, title: "ANFTSMC's initial estimates"}
  - {id: R17, title: "Window and signals of the indexes (66)-(67)"}
  - {id: R18, title: "The Section 6 reference (68)"}
  - {id: R19, title: "The Section 6 plant"}
  - {id: R20, title: "Encoders in Section 6"}
  - {id: R21, title: "Diagonal gains"}
  - {id: R22, title: "sign(0), b(0) and sig at 0"}
  - {id: R23, title: "Units of the adaptive estimates"}
  - {id: R24, title: "The PD baseline (not in the paper)"}
  - {id: R25, title: "mu_I driven by the applied torque while saturated", parameters: "controller.antiwindup"}
  - {id: R26, title: "e_s and the adaptation frozen while saturated", parameters: "controller.freeze_saturated"}
  - {id: R27, title: "A boundary layer on b(S)", parameters: "controller.phi"}
  - {id: R28, title: "The reference blended in from where the arm starts", parameters: "reference.blend_from, reference.blend_time"}

# The readings and assumptions the report states, by group; `readings` names their text in
# docs/equations.md.
assumptions:
- group: Plant and study set-up
  items:
  - readings:
    - R1
    text: 'Coriolis matrix: the passivity-consistent form (docs/equations.md, R1); (53) as printed is
      the FMU option `coriolisAsPrinted` (and the controllers'' `coriolis_as_printed`); the Section 5
      sweep measures it.'
  - readings:
    - R10
    text: 'Section 5 runs 20 s (the paper gives no final time): 12 s of faulty operation after 8 s.'
  - readings:
    - R9
    - R8
    text: The disturbance (56) is evaluated inside the arm FMU's integrator (its 100 Hz term is not sampled
      by the 1 kHz controller); the fault (58) is the ActuatorFault FMU, its health held over each communication
      step.
  - readings:
    - R17
    text: Indexes (66)-(67) over the samples with 3 s < t <= 20 s, computed on the controller's own e,
      de, S and requested tau. S is each law's own sliding variable ((21) for the ISM laws, (63) for ANFTSMC),
      so Es is not the same quantity across rows.
  - readings: []
    text: 'Rounding-level spread: every law and every sweep variant runs once as specified and once with
      q(0) + 1e-12 rad; a law whose indexes move by more than 1 % runs again as an ensemble (q(0) moved
      by a few spacings of doubles, seeded, `ensemble_members_*.csv`) and its indexes are the median with
      the min-max range. A difference is called an effect only when it exceeds the larger range of the
      two sides (`ensembles.csv`). The smooth laws agree with an independent Python/solve_ivp loop to
      1e-5 (tests/test_compare.py).'
  - readings:
    - R6
    text: Controller states (e_s, mu_I, estimates, varpi, chi_hat) are integrated by forward Euler at
      the sampling period, as a digital controller does; outputs at t_k use the states at t_k.
- group: Control laws
  items:
  - readings:
    - R4
    - R5
    - R7
    text: 'AFTC-ISM / RFTC-ISM: vartheta of (25) is not given: 1.0; the coupled tau1/tau2 of (26)-(27)
      are solved exactly (scalar fixed point, `coupling: solve`; `delayed` is the option, the sweep measures
      it); k0_hat(0) = k1_hat(0) = 0 (not given); RFTC-ISM''s known bound k0 = 10 N.m, k1 = 1 (not given;
      Table 2 has no RFTC-ISM row).'
  - readings:
    - R14
    - R16
    text: 'ANFTSMC: the printed a = 1.5 (Table 1) and a = 1.1 (Table 3) violate a > b = 5/3 of (63); they
      are run as printed and the violation is recorded in `runs.json` (`controller_info` warnings) and
      as the output `ab_condition` = 0. c_i_hat(0) = 0 (not given).'
  - readings:
    - R11
    - R12
    text: 'FIBC: phi2 read as -K2 z - K5 Sig^a(z) - K3 varpi - K6 Sig^a(varpi) (the printed one is scrambled);
      (62) switches on |x1i| and carries the factor a; Delta = varsigma = 0.05 (not given).'
  - readings:
    - R3
    text: The nominal model (m1 = 0.4, m2 = 1.2 kg in Section 5) is each controller's own parameter set;
      no controller reads the plant.
  - readings:
    - R24
    text: 'PD (not in the paper): computed torque on the nominal model, Kp = 100, Kd = 14.1 from `control.lqr`
      on the double-integrator error dynamics (Q = diag(1e4, 0), R = 1).'
- group: 'Section 6 (a simulated experiment: no robot is at hand)'
  items:
  - readings:
    - R19
    text: Horizontal SCARA, g = 0; m1 = 6 kg, m2 = 4 kg, l1 = 0.4 m, l2 = 0.3 m; joint-side inertias J1
      = J2 = 5 kg.m2 so that the paper's own bound (12) with Table 3's gb1 = 0.09, gb2 = 0.2 holds (smallest
      eigenvalue of M(q) in [5.1, 5.4] kg.m2). A catalogue SCARA of this size has a far smaller inertia;
      the paper's bounds, not a data sheet, fix this choice.
  - readings:
    - R19
    text: Harmonic drives 1:80 and 1:50, torque limits 51.2 / 16 N.m, viscous friction 1.0 / 0.5 N.m.s/rad,
      Coulomb friction 2.0 / 0.8 N.m (HarmonicDrive FMU, no lag). The fault (58) acts on the request before
      the drive (ActuatorFault -> HarmonicDrive -> arm).
  - readings:
    - R20
    text: 'Encoders: 10000 counts per motor revolution (2500 lines x 4) through the drive; velocity by
      backward difference at 2 ms (EncoderSensor, no filter).'
  - readings:
    - R18
    text: Reference (68) read as q_ref = [-(pi/4) sin(0.5 t + pi/2), (pi/4) sin(0.5 t + pi/2)]; q(0) =
      [0, 0], so e(0) = [pi/4, -pi/4]. No external disturbance. 2 ms sampling, 20 s.
  - readings:
    - R3
    text: The nominal model of the model-based controllers (FIBC, ANFTSMC, PD, and eta of the ISM laws)
      has 0.8 times the link masses, as in Section 5. RFTC-ISM uses the AFTC-ISM row of Table 3.
  - readings:
    - R17
    text: Table 4 states no units; ours are rad and N.m of the requested joint torque.
  - readings:
    - R25
    - R26
    - R27
    - R28
    text: The saturation readings (mu_I by the applied torque, e_s and the adaptation frozen while saturated,
      a boundary layer on b(S)) and the blended start are off in the scenarios, as printed; the starts study
      turns each on (`section6_starts.*`).

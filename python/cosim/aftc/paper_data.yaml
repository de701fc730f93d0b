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

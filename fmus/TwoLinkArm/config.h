/* TwoLinkArm: identifier, GUID and sizes. Value references are those of modelDescription.xml. */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER TwoLinkArm
#define MODEL_GUID "{5e1f3a2c-7d4b-4c1e-9a0f-2b1a1e0c0001}"

#define N_REALS 39
#define N_BOOLEANS 2
#define N_STATES 4
#define N_EVENT_INDICATORS 0
#define N_AUX 0

enum {
    VR_m1 = 0, VR_m2, VR_l1, VR_l2, VR_J1, VR_J2, VR_g,
    VR_dAmp1, VR_dAmp2, VR_dOmega1, VR_dOmega2, VR_dAmpHF, VR_dOmegaHF,
    VR_rtol, VR_atol,
    VR_tau1 = 20, VR_tau2, VR_d1, VR_d2,
    VR_q1 = 30, VR_q2, VR_dq1, VR_dq2, VR_ddq1, VR_ddq2, VR_Ekin, VR_dGen1, VR_dGen2
};

enum { VB_coriolisAsPrinted = 0, VB_disturbance = 1 };

#endif

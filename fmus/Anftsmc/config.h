/* Anftsmc: identifier, GUID, sizes and value references (those of modelDescription.xml). */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER Anftsmc
#define MODEL_GUID "{8e2057fd-be99-485b-92b2-59f657016f86}"

#define N_REALS 123
#define N_BOOLEANS 1
#define N_STATES 0
#define N_EVENT_INDICATORS 0
#define N_AUX 1

enum {
    VR_q1 = 20, VR_q2 = 21, VR_dq1 = 22, VR_dq2 = 23, VR_qRef1 = 24, VR_qRef2 = 25, VR_dqRef1 = 26, VR_dqRef2 = 27, VR_ddqRef1 = 28, VR_ddqRef2 = 29,
    VR_tau1 = 30, VR_tau2 = 31, VR_e1 = 32, VR_e2 = 33, VR_de1 = 34, VR_de2 = 35, VR_S1 = 36, VR_S2 = 37, VR_ueq1 = 38, VR_ueq2 = 39, VR_uasw1 = 40, VR_uasw2 = 41, VR_c0_hat = 42, VR_c1_hat = 43, VR_c2_hat = 44, VR_ab_condition = 45,
    VR_c0_hat_state = 70, VR_c1_hat_state = 71, VR_c2_hat_state = 72,
    VR_a = 100, VR_b = 101, VR_k11 = 102, VR_k12 = 103, VR_k21 = 104, VR_k22 = 105, VR_Lambda1 = 106, VR_Lambda2 = 107, VR_eta = 108, VR_lambda0 = 109, VR_lambda1 = 110, VR_lambda2 = 111, VR_c0_hat0 = 112, VR_c1_hat0 = 113, VR_c2_hat0 = 114, VR_m1 = 115, VR_m2 = 116, VR_l1 = 117, VR_l2 = 118, VR_J1 = 119, VR_J2 = 120, VR_g = 121, VR_samplingPeriod = 122,
};

enum { VB_coriolis_as_printed = 0 };

#endif

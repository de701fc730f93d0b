/* AftcIsm: identifier, GUID, sizes and value references (those of modelDescription.xml). */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER AftcIsm
#define MODEL_GUID "{a07df240-4524-45ba-83cd-67925704b38d}"

#define N_REALS 123
#define N_BOOLEANS 2
#define N_STATES 0
#define N_EVENT_INDICATORS 0
#define N_AUX 1

enum {
    VR_q1 = 20, VR_q2 = 21, VR_dq1 = 22, VR_dq2 = 23, VR_qRef1 = 24, VR_qRef2 = 25, VR_dqRef1 = 26, VR_dqRef2 = 27, VR_ddqRef1 = 28, VR_ddqRef2 = 29,
    VR_tau1 = 30, VR_tau2 = 31, VR_e1 = 32, VR_e2 = 33, VR_de1 = 34, VR_de2 = 35, VR_S1 = 36, VR_S2 = 37, VR_mu1 = 38, VR_mu2 = 39, VR_tau01 = 40, VR_tau02 = 41, VR_tau11 = 42, VR_tau12 = 43, VR_tau21 = 44, VR_tau22 = 45, VR_w = 46, VR_coupling_residual = 47, VR_k0_hat = 48, VR_k1_hat = 49,
    VR_e_s1 = 70, VR_e_s2 = 71, VR_mu_I1 = 72, VR_mu_I2 = 73, VR_tau2_prev1 = 74, VR_tau2_prev2 = 75, VR_k0_hat_state = 76, VR_k1_hat_state = 77,
    VR_alpha1 = 100, VR_alpha2 = 101, VR_beta1 = 102, VR_beta2 = 103, VR_kappa = 104, VR_r = 105, VR_gamma1 = 106, VR_gb1 = 107, VR_gb2 = 108, VR_gamma0 = 109, VR_vartheta = 110, VR_vartheta0 = 111, VR_vartheta1 = 112, VR_k0_hat0 = 113, VR_k1_hat0 = 114, VR_m1 = 115, VR_m2 = 116, VR_l1 = 117, VR_l2 = 118, VR_J1 = 119, VR_J2 = 120, VR_g = 121, VR_samplingPeriod = 122,
};

enum { VB_coriolis_as_printed = 0, VB_coupling_delayed = 1 };

#endif

/* Fibc: identifier, GUID, sizes and value references (those of modelDescription.xml). */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER Fibc
#define MODEL_GUID "{d174de97-a714-4aaf-804c-f80d1b126c31}"

#define N_REALS 131
#define N_BOOLEANS 2
#define N_STATES 0
#define N_EVENT_INDICATORS 0
#define N_AUX 1

enum {
    VR_q1 = 20, VR_q2 = 21, VR_dq1 = 22, VR_dq2 = 23, VR_qRef1 = 24, VR_qRef2 = 25, VR_dqRef1 = 26, VR_dqRef2 = 27, VR_ddqRef1 = 28, VR_ddqRef2 = 29,
    VR_tau1 = 30, VR_tau2 = 31, VR_e1 = 32, VR_e2 = 33, VR_de1 = 34, VR_de2 = 35, VR_z1 = 36, VR_z2 = 37, VR_varpi1 = 38, VR_varpi2 = 39, VR_chi_hat1 = 40, VR_chi_hat2 = 41, VR_uN1 = 42, VR_uN2 = 43, VR_uA1 = 44, VR_uA2 = 45,
    VR_varpi_state1 = 70, VR_varpi_state2 = 71, VR_chi_hat_state1 = 72, VR_chi_hat_state2 = 73,
    VR_K11 = 100, VR_K12 = 101, VR_K21 = 102, VR_K22 = 103, VR_K31 = 104, VR_K32 = 105, VR_K41 = 106, VR_K42 = 107, VR_K51 = 108, VR_K52 = 109, VR_K61 = 110, VR_K62 = 111, VR_a = 112, VR_chi01 = 113, VR_chi02 = 114, VR_varpi01 = 115, VR_varpi02 = 116, VR_eps = 117, VR_varsigma = 118, VR_v1 = 119, VR_v2 = 120, VR_Delta1 = 121, VR_Delta2 = 122, VR_m1 = 123, VR_m2 = 124, VR_l1 = 125, VR_l2 = 126, VR_J1 = 127, VR_J2 = 128, VR_g = 129, VR_samplingPeriod = 130,
};

enum { VB_coriolis_as_printed = 0, VB_dphi1_printed = 1 };

#endif

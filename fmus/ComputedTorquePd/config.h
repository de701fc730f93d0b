/* ComputedTorquePd: identifier, GUID, sizes and value references (those of modelDescription.xml). */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER ComputedTorquePd
#define MODEL_GUID "{1655f6dc-2320-49be-8a07-9e81d09185df}"

#define N_REALS 114
#define N_BOOLEANS 1
#define N_STATES 0
#define N_EVENT_INDICATORS 0
#define N_AUX 1

enum {
    VR_q1 = 20, VR_q2 = 21, VR_dq1 = 22, VR_dq2 = 23, VR_qRef1 = 24, VR_qRef2 = 25, VR_dqRef1 = 26, VR_dqRef2 = 27, VR_ddqRef1 = 28, VR_ddqRef2 = 29,
    VR_tau1 = 30, VR_tau2 = 31, VR_e1 = 32, VR_e2 = 33, VR_de1 = 34, VR_de2 = 35,
    VR_Kp1 = 70, VR_Kp2 = 71, VR_Kd1 = 72, VR_Kd2 = 73,
    VR_q_e1 = 100, VR_q_e2 = 101, VR_q_de1 = 102, VR_q_de2 = 103, VR_r_u1 = 104, VR_r_u2 = 105, VR_m1 = 106, VR_m2 = 107, VR_l1 = 108, VR_l2 = 109, VR_J1 = 110, VR_J2 = 111, VR_g = 112, VR_samplingPeriod = 113,
};

enum { VB_coriolis_as_printed = 0 };

#endif

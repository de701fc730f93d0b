/* Reference68: identifier, GUID, sizes and value references (those of modelDescription.xml). */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER Reference68
#define MODEL_GUID "{d3c4b360-6db4-4bef-8258-9cf8a84bf07f}"

#define N_REALS 104
#define N_BOOLEANS 0
#define N_STATES 0
#define N_EVENT_INDICATORS 0
#define N_AUX 0

enum {
    VR_qRef1 = 30, VR_qRef2 = 31, VR_dqRef1 = 32, VR_dqRef2 = 33, VR_ddqRef1 = 34, VR_ddqRef2 = 35,
    VR_amplitude1 = 100, VR_amplitude2 = 101, VR_omega = 102, VR_phase = 103,
};

#endif

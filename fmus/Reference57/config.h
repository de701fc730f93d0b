/* Reference57: identifier, GUID, sizes and value references (those of modelDescription.xml). */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER Reference57
#define MODEL_GUID "{8d4cb8a2-11fa-4a08-a1eb-afa53b8e8b7d}"

#define N_REALS 36
#define N_BOOLEANS 0
#define N_STATES 0
#define N_EVENT_INDICATORS 0
#define N_AUX 0

enum {
    VR_qRef1 = 30, VR_qRef2 = 31, VR_dqRef1 = 32, VR_dqRef2 = 33, VR_ddqRef1 = 34, VR_ddqRef2 = 35,
};

#endif

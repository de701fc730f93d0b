/* ActuatorFault: identifier, GUID and sizes. Value references are those of modelDescription.xml. */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER ActuatorFault
#define MODEL_GUID "{5e1f3a2c-7d4b-4c1e-9a0f-2b1a1e0c0003}"

#define N_REALS 42
#define N_BOOLEANS 2
#define N_STATES 0
#define N_EVENT_INDICATORS 0
#define N_AUX 2  /* aux[i]: joint i's fault state (model.c) */

enum {
    VR_effectiveness1 = 0, VR_effectiveness2, VR_rippleAmplitude1, VR_rippleAmplitude2,
    VR_rippleOmega1, VR_rippleOmega2, VR_bias1, VR_bias2, VR_tOnset1, VR_tOnset2,
    VR_tauIn1 = 20, VR_tauIn2,
    VR_tauOut1 = 30, VR_tauOut2, VR_gamma1, VR_gamma2,
    VR_tauStuck1 = 40, VR_tauStuck2
};

enum { VB_stuck1 = 0, VB_stuck2 = 1 };

#endif

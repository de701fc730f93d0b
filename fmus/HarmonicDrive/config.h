/* HarmonicDrive: identifier, GUID and sizes. Value references are those of modelDescription.xml. */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER HarmonicDrive
#define MODEL_GUID "{5e1f3a2c-7d4b-4c1e-9a0f-2b1a1e0c0002}"

#define N_REALS 44
#define N_BOOLEANS 0
#define N_STATES 2
#define N_EVENT_INDICATORS 0
#define N_AUX 0

enum {
    VR_tauMax1 = 0, VR_tauMax2, VR_ratio1, VR_ratio2, VR_Tlag1, VR_Tlag2,
    VR_fv1, VR_fv2, VR_fc1, VR_fc2, VR_dqSmooth,
    VR_tauRef1 = 20, VR_tauRef2, VR_dq1, VR_dq2,
    VR_tau1 = 30, VR_tau2, VR_tauMotor1, VR_tauMotor2, VR_saturated1, VR_saturated2,
    VR_tauLag1 = 40, VR_tauLag2, VR_derTauLag1, VR_derTauLag2
};

#endif

/* EncoderSensor: identifier, GUID, sizes and value references (those of modelDescription.xml). */
#ifndef AFTC_CONFIG_H
#define AFTC_CONFIG_H

#define MODEL_IDENTIFIER EncoderSensor
#define MODEL_GUID "{a68cf7ce-0a90-4b18-806d-347195229103}"

#define N_REALS 108
#define N_BOOLEANS 1
#define N_STATES 0
#define N_EVENT_INDICATORS 0
#define N_AUX 1

enum {
    VR_qIn1 = 20, VR_qIn2 = 21,
    VR_q1 = 30, VR_q2 = 31, VR_dq1 = 32, VR_dq2 = 33,
    VR_qPrev1 = 70, VR_qPrev2 = 71, VR_dqPrev1 = 72, VR_dqPrev2 = 73,
    VR_counts_per_rev1 = 100, VR_counts_per_rev2 = 101, VR_ratio1 = 102, VR_ratio2 = 103, VR_cutoff_hz = 104, VR_dq01 = 105, VR_dq02 = 106, VR_samplingPeriod = 107,
};

enum { VB_quantizer_round = 0 };

#endif

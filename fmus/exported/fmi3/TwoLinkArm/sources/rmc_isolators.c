
#include "model.h"
/* Target isolators and causal runs of the projection blocks. */
typedef int RmcIsolatorsUnit;


static int rmc_iso_p0(ModelInstance* m, double* o) {
    double r[15]; (void)r; (void)m; (void)o;
    r[0] = m->y[16];
    r[1] = 0.5;
    for (size_t k=0; k<2; ++k) r[2+k] = m->y[2+k];
    for (size_t k=0; k<2; ++k) r[4+k] = (r[1+k*0] * r[2+k*1]);
    for (size_t k=0; k<4; ++k) r[6+k] = m->y[4+k];
    for (size_t i=0; i<1; ++i) for (size_t j=0; j<2; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[4+i*2+k]*r[6+k*2+j];
        r[10+i*2+j]=sum;
    }
    for (size_t k=0; k<2; ++k) r[12+k] = m->y[2+k];
    for (size_t i=0; i<1; ++i) for (size_t j=0; j<1; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[10+i*2+k]*r[12+k*1+j];
        r[14+i*1+j]=sum;
    }
    o[0] = r[14];
    return 0;
}

static int rmc_iso_p1(ModelInstance* m, double* o) {
    double r[33]; (void)r; (void)m; (void)o;
    for (size_t k=0; k<4; ++k) r[0+k] = m->y[4+k];
    r[4] = m->p[19];
    r[5] = 2.0;
    r[6] = m->p[20];
    r[7] = (r[5] * r[6]);
    r[8] = m->y[1];
    r[9] = cos(r[8]);
    r[10] = (r[7] * r[9]);
    r[11] = (r[4] + r[10]);
    r[12] = m->p[21];
    r[13] = m->p[20];
    r[14] = m->y[1];
    r[15] = cos(r[14]);
    r[16] = (r[13] * r[15]);
    r[17] = (r[12] + r[16]);
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[18+((e/1)*2+0+e%1)*1+l] = r[11+e*1+l];
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[18+((e/1)*2+1+e%1)*1+l] = r[17+e*1+l];
    r[20] = m->p[21];
    r[21] = m->p[20];
    r[22] = m->y[1];
    r[23] = cos(r[22]);
    r[24] = (r[21] * r[23]);
    r[25] = (r[20] + r[24]);
    r[26] = m->p[22];
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[27+((e/1)*2+0+e%1)*1+l] = r[25+e*1+l];
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[27+((e/1)*2+1+e%1)*1+l] = r[26+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[29+((e/2)*4+0+e%2)*1+l] = r[18+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[29+((e/2)*4+2+e%2)*1+l] = r[27+e*1+l];
    o[0] = r[29];
    o[1] = r[30];
    o[2] = r[31];
    o[3] = r[32];
    return 0;
}

static int rmc_iso_p2(ModelInstance* m, double* o) {
    double r[72]; (void)r; (void)m; (void)o;
    for (size_t k=0; k<4; ++k) r[0+k] = m->y[8+k];
    r[4] = m->p[25];
    r[5] = m->p[20];
    r[6] = m->y[1];
    r[7] = sin(r[6]);
    r[8] = (r[5] * r[7]);
    r[9] = m->y[2];
    r[10] = (r[8] * r[9]);
    r[11] = (-r[10]);
    r[12] = (r[4] * r[11]);
    r[13] = 2.0;
    r[14] = m->p[20];
    r[15] = (r[13] * r[14]);
    r[16] = m->y[1];
    r[17] = sin(r[16]);
    r[18] = (r[15] * r[17]);
    r[19] = m->y[2];
    r[20] = (r[18] * r[19]);
    r[21] = (-r[20]);
    r[22] = (r[4] * r[21]);
    r[23] = 0.0;
    r[24] = m->p[20];
    r[25] = m->y[1];
    r[26] = sin(r[25]);
    r[27] = (r[24] * r[26]);
    r[28] = m->y[3];
    r[29] = (r[27] * r[28]);
    r[30] = (r[4] * r[29]);
    r[31] = r[12];
    r[32] = r[22];
    r[33] = r[23];
    r[34] = r[30];
    r[35] = 1.0;
    r[36] = m->p[25];
    r[37] = (r[35] - r[36]);
    r[38] = m->p[20];
    r[39] = m->y[1];
    r[40] = sin(r[39]);
    r[41] = (r[38] * r[40]);
    r[42] = m->y[3];
    r[43] = (r[41] * r[42]);
    r[44] = (-r[43]);
    r[45] = (r[37] * r[44]);
    r[46] = m->p[20];
    r[47] = m->y[1];
    r[48] = sin(r[47]);
    r[49] = (r[46] * r[48]);
    r[50] = m->y[2];
    r[51] = m->y[3];
    r[52] = (r[50] + r[51]);
    r[53] = (r[49] * r[52]);
    r[54] = (-r[53]);
    r[55] = (r[37] * r[54]);
    r[56] = m->p[20];
    r[57] = m->y[1];
    r[58] = sin(r[57]);
    r[59] = (r[56] * r[58]);
    r[60] = m->y[2];
    r[61] = (r[59] * r[60]);
    r[62] = (r[37] * r[61]);
    r[63] = 0.0;
    r[64] = r[45];
    r[65] = r[55];
    r[66] = r[62];
    r[67] = r[63];
    for (size_t k=0; k<4; ++k) r[68+k] = (r[31+k*1] + r[64+k*1]);
    o[0] = r[68];
    o[1] = r[69];
    o[2] = r[70];
    o[3] = r[71];
    return 0;
}

static int rmc_iso_p3(ModelInstance* m, double* o) {
    double r[20]; (void)r; (void)m; (void)o;
    for (size_t k=0; k<2; ++k) r[0+k] = m->y[12+k];
    r[2] = m->p[23];
    r[3] = m->y[0];
    r[4] = cos(r[3]);
    r[5] = (r[2] * r[4]);
    r[6] = m->p[24];
    r[7] = m->y[0];
    r[8] = m->y[1];
    r[9] = (r[7] + r[8]);
    r[10] = cos(r[9]);
    r[11] = (r[6] * r[10]);
    r[12] = (r[5] + r[11]);
    r[13] = m->p[24];
    r[14] = m->y[0];
    r[15] = m->y[1];
    r[16] = (r[14] + r[15]);
    r[17] = cos(r[16]);
    r[18] = (r[13] * r[17]);
    r[19] = r[12];
    o[0] = r[19];
    return 0;
}

static int rmc_iso_p4(ModelInstance* m, double* o) {
    double r[21]; (void)r; (void)m; (void)o;
    for (size_t k=0; k<2; ++k) r[0+k] = m->y[12+k];
    r[2] = m->p[23];
    r[3] = m->y[0];
    r[4] = cos(r[3]);
    r[5] = (r[2] * r[4]);
    r[6] = m->p[24];
    r[7] = m->y[0];
    r[8] = m->y[1];
    r[9] = (r[7] + r[8]);
    r[10] = cos(r[9]);
    r[11] = (r[6] * r[10]);
    r[12] = (r[5] + r[11]);
    r[13] = m->p[24];
    r[14] = m->y[0];
    r[15] = m->y[1];
    r[16] = (r[14] + r[15]);
    r[17] = cos(r[16]);
    r[18] = (r[13] * r[17]);
    r[19] = r[12];
    r[20] = r[18];
    o[0] = r[20];
    return 0;
}

static int rmc_iso_p5(ModelInstance* m, double* o) {
    double r[34]; (void)r; (void)m; (void)o;
    for (size_t k=0; k<2; ++k) r[0+k] = m->y[17+k];
    r[2] = m->p[14];
    r[3] = 0.0;
    r[4] = m->p[7];
    r[5] = m->p[9];
    r[6] = m->time;
    r[7] = (r[5] * r[6]);
    r[8] = sin(r[7]);
    r[9] = (r[4] * r[8]);
    r[10] = m->p[11];
    r[11] = m->p[12];
    r[12] = m->time;
    r[13] = (r[11] * r[12]);
    r[14] = sin(r[13]);
    r[15] = (r[10] * r[14]);
    r[16] = (r[9] + r[15]);
    r[17] = r[2] != 0.0 ? r[16] : r[3];
    r[18] = 0.0;
    r[19] = m->p[8];
    r[20] = m->p[10];
    r[21] = m->time;
    r[22] = (r[20] * r[21]);
    r[23] = cos(r[22]);
    r[24] = (r[19] * r[23]);
    r[25] = m->p[11];
    r[26] = m->p[12];
    r[27] = m->time;
    r[28] = (r[26] * r[27]);
    r[29] = sin(r[28]);
    r[30] = (r[25] * r[29]);
    r[31] = (r[24] + r[30]);
    r[32] = r[2] != 0.0 ? r[31] : r[18];
    r[33] = r[17];
    o[0] = r[33];
    return 0;
}

static int rmc_iso_p6(ModelInstance* m, double* o) {
    double r[35]; (void)r; (void)m; (void)o;
    for (size_t k=0; k<2; ++k) r[0+k] = m->y[17+k];
    r[2] = m->p[14];
    r[3] = 0.0;
    r[4] = m->p[7];
    r[5] = m->p[9];
    r[6] = m->time;
    r[7] = (r[5] * r[6]);
    r[8] = sin(r[7]);
    r[9] = (r[4] * r[8]);
    r[10] = m->p[11];
    r[11] = m->p[12];
    r[12] = m->time;
    r[13] = (r[11] * r[12]);
    r[14] = sin(r[13]);
    r[15] = (r[10] * r[14]);
    r[16] = (r[9] + r[15]);
    r[17] = r[2] != 0.0 ? r[16] : r[3];
    r[18] = 0.0;
    r[19] = m->p[8];
    r[20] = m->p[10];
    r[21] = m->time;
    r[22] = (r[20] * r[21]);
    r[23] = cos(r[22]);
    r[24] = (r[19] * r[23]);
    r[25] = m->p[11];
    r[26] = m->p[12];
    r[27] = m->time;
    r[28] = (r[26] * r[27]);
    r[29] = sin(r[28]);
    r[30] = (r[25] * r[29]);
    r[31] = (r[24] + r[30]);
    r[32] = r[2] != 0.0 ? r[31] : r[18];
    r[33] = r[17];
    r[34] = r[32];
    o[0] = r[34];
    return 0;
}
RMC_API const RmcProgram rmc_iso_fn[7] = { rmc_iso_p0,rmc_iso_p1,rmc_iso_p2,rmc_iso_p3,rmc_iso_p4,rmc_iso_p5,rmc_iso_p6, };
RMC_API const size_t rmc_iso_group[13] = { 1,1,1,1,2,2,2,2,3,4,5,6,0, };
RMC_API const size_t rmc_iso_slot[13] = { 0,1,2,3,0,1,2,3,0,0,0,0,0, };

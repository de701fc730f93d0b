
#include "model.h"
/* Residual-row programs of the projection blocks. */
typedef int RmcRowsUnit;


static int rmc_row_p0(ModelInstance* m, double* o) {
    double r[34]; (void)r; (void)m; (void)o;
    for (size_t k=0; k<4; ++k) r[0+k] = m->y[4+k];
    for (size_t k=0; k<2; ++k) r[4+k] = m->y[14+k];
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<1; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[0+i*2+k]*r[4+k*1+j];
        r[6+i*1+j]=sum;
    }
    for (size_t k=0; k<4; ++k) r[8+k] = m->y[8+k];
    for (size_t k=0; k<2; ++k) r[12+k] = m->y[2+k];
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<1; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[8+i*2+k]*r[12+k*1+j];
        r[14+i*1+j]=sum;
    }
    for (size_t k=0; k<2; ++k) r[16+k] = (r[6+k*1] + r[14+k*1]);
    for (size_t k=0; k<2; ++k) r[18+k] = m->y[12+k];
    for (size_t k=0; k<2; ++k) r[20+k] = (r[16+k*1] + r[18+k*1]);
    for (size_t k=0; k<2; ++k) r[22+k] = m->p[26+k];
    for (size_t k=0; k<2; ++k) r[24+k] = m->p[28+k];
    for (size_t k=0; k<2; ++k) r[26+k] = (r[22+k*1] + r[24+k*1]);
    for (size_t k=0; k<2; ++k) r[28+k] = m->y[17+k];
    for (size_t k=0; k<2; ++k) r[30+k] = (r[26+k*1] + r[28+k*1]);
    for (size_t k=0; k<2; ++k) r[32+k] = (r[20+k*1] - r[30+k*1]);
    o[0] = r[32];    o[1] = r[33];
    return 0;
}

static int rmc_row_p1(ModelInstance* m, double* o) {
    double r[37]; (void)r; (void)m; (void)o;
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
    for (size_t k=0; k<4; ++k) r[33+k] = (r[0+k*1] - r[29+k*1]);
    o[0] = r[33];    o[1] = r[34];    o[2] = r[35];    o[3] = r[36];
    return 0;
}

static int rmc_row_p2(ModelInstance* m, double* o) {
    double r[76]; (void)r; (void)m; (void)o;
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
    for (size_t k=0; k<4; ++k) r[72+k] = (r[0+k*1] - r[68+k*1]);
    o[0] = r[72];    o[1] = r[73];    o[2] = r[74];    o[3] = r[75];
    return 0;
}

static int rmc_row_p3(ModelInstance* m, double* o) {
    double r[23]; (void)r; (void)m; (void)o;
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
    for (size_t k=0; k<2; ++k) r[21+k] = (r[0+k*1] - r[19+k*1]);
    o[0] = r[21];    o[1] = r[22];
    return 0;
}

static int rmc_row_p4(ModelInstance* m, double* o) {
    double r[37]; (void)r; (void)m; (void)o;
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
    for (size_t k=0; k<2; ++k) r[35+k] = (r[0+k*1] - r[33+k*1]);
    o[0] = r[35];    o[1] = r[36];
    return 0;
}

static int rmc_row_p5(ModelInstance* m, double* o) {
    double r[16]; (void)r; (void)m; (void)o;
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
    r[15] = (r[0] - r[14]);
    o[0] = r[15];
    return 0;
}
RMC_API const RmcProgram rmc_row_fn[6] = { rmc_row_p0,rmc_row_p1,rmc_row_p2,rmc_row_p3,rmc_row_p4,rmc_row_p5, };

static int rmc_inv_p0(ModelInstance* m, double* o) {
    double r[32]; (void)r; (void)m; (void)o;
    for (size_t k=0; k<4; ++k) r[0+k] = m->y[4+k];
    for (size_t k=0; k<4; ++k) r[8+k] = m->y[8+k];
    for (size_t k=0; k<2; ++k) r[12+k] = m->y[2+k];
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<1; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[8+i*2+k]*r[12+k*1+j];
        r[14+i*1+j]=sum;
    }
    for (size_t k=0; k<2; ++k) r[18+k] = m->y[12+k];
    for (size_t k=0; k<2; ++k) r[22+k] = m->p[26+k];
    for (size_t k=0; k<2; ++k) r[24+k] = m->p[28+k];
    for (size_t k=0; k<2; ++k) r[26+k] = (r[22+k*1] + r[24+k*1]);
    for (size_t k=0; k<2; ++k) r[28+k] = m->y[17+k];
    for (size_t k=0; k<2; ++k) r[30+k] = (r[26+k*1] + r[28+k*1]);
    o[0] = r[0];
    o[1] = r[1];
    o[2] = r[2];
    o[3] = r[3];
    o[4] = r[14];
    o[5] = r[15];
    o[6] = r[18];
    o[7] = r[19];
    o[8] = r[30];
    o[9] = r[31];
    return 0;
}

static int rmc_dep_p0(ModelInstance* m, const double* seed, double* o) {
    double r[34]; (void)r; (void)m; (void)o; (void)seed;
    r[0] = seed[0];
    r[1] = seed[1];
    r[2] = seed[2];
    r[3] = seed[3];
    r[14] = seed[4];
    r[15] = seed[5];
    r[18] = seed[6];
    r[19] = seed[7];
    r[30] = seed[8];
    r[31] = seed[9];
    for (size_t k=0; k<2; ++k) r[4+k] = m->y[14+k];
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<1; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[0+i*2+k]*r[4+k*1+j];
        r[6+i*1+j]=sum;
    }
    for (size_t k=0; k<2; ++k) r[16+k] = (r[6+k*1] + r[14+k*1]);
    for (size_t k=0; k<2; ++k) r[20+k] = (r[16+k*1] + r[18+k*1]);
    for (size_t k=0; k<2; ++k) r[32+k] = (r[20+k*1] - r[30+k*1]);
    o[0] = r[32];    o[1] = r[33];
    return 0;
}
RMC_API const RmcProgram rmc_inv_fn[1] = { rmc_inv_p0, };
RMC_API const RmcJvpProgram rmc_dep_fn[1] = { rmc_dep_p0, };


#include "model.h"
/* Exact-assignment programs of the refresh plans. */
typedef int RmcAssignUnit;

static int rmc_asg_p0(ModelInstance* m) {
    double r[159]; (void)r;
    r[4] = m->p[19];
    r[5] = 2.0;
    r[6] = m->p[20];
    r[7] = (r[5] * r[6]);
    r[8] = m->y[1];
    r[9] = cos(r[8]);
    r[10] = (r[7] * r[9]);
    r[11] = (r[4] + r[10]);
    r[12] = m->p[21];
    r[16] = (r[6] * r[9]);
    r[17] = (r[12] + r[16]);
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[18+((e/1)*2+0+e%1)*1+l] = r[11+e*1+l];
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[18+((e/1)*2+1+e%1)*1+l] = r[17+e*1+l];
    r[26] = m->p[22];
    r[25] = r[17];
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[27+((e/1)*2+0+e%1)*1+l] = r[25+e*1+l];
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[27+((e/1)*2+1+e%1)*1+l] = r[26+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[29+((e/2)*4+0+e%2)*1+l] = r[18+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[29+((e/2)*4+2+e%2)*1+l] = r[27+e*1+l];
    m->y[4] = r[29];    if (!isfinite(m->y[4])) return 1;
    m->y[5] = r[30];    if (!isfinite(m->y[5])) return 1;
    m->y[6] = r[31];    if (!isfinite(m->y[6])) return 1;
    m->y[7] = r[32];    if (!isfinite(m->y[7])) return 1;
    r[37] = m->p[25];
    r[40] = sin(r[8]);
    r[41] = (r[6] * r[40]);
    r[42] = m->y[2];
    r[43] = (r[41] * r[42]);
    r[44] = (-r[43]);
    r[45] = (r[37] * r[44]);
    r[51] = (r[7] * r[40]);
    r[53] = (r[51] * r[42]);
    r[54] = (-r[53]);
    r[55] = (r[37] * r[54]);
    r[56] = 0.0;
    r[61] = m->y[3];
    r[62] = (r[41] * r[61]);
    r[63] = (r[37] * r[62]);
    r[68] = 1.0;
    r[70] = (r[68] - r[37]);
    r[77] = (-r[62]);
    r[78] = (r[70] * r[77]);
    r[85] = (r[42] + r[61]);
    r[86] = (r[41] * r[85]);
    r[87] = (-r[86]);
    r[88] = (r[70] * r[87]);
    r[95] = (r[70] * r[43]);
    r[64] = r[45];
    r[65] = r[55];
    r[66] = r[56];
    r[67] = r[63];
    r[97] = r[78];
    r[98] = r[88];
    r[99] = r[95];
    r[100] = r[56];
    for (size_t k=0; k<4; ++k) r[101+k] = (r[64+k*1] + r[97+k*1]);
    m->y[8] = r[101];    if (!isfinite(m->y[8])) return 1;
    m->y[9] = r[102];    if (!isfinite(m->y[9])) return 1;
    m->y[10] = r[103];    if (!isfinite(m->y[10])) return 1;
    m->y[11] = r[104];    if (!isfinite(m->y[11])) return 1;
    r[107] = m->p[23];
    r[108] = m->y[0];
    r[109] = cos(r[108]);
    r[110] = (r[107] * r[109]);
    r[111] = m->p[24];
    r[114] = (r[108] + r[8]);
    r[115] = cos(r[114]);
    r[116] = (r[111] * r[115]);
    r[117] = (r[110] + r[116]);
    m->y[12] = r[117];    if (!isfinite(m->y[12])) return 1;
    m->y[13] = r[116];    if (!isfinite(m->y[13])) return 1;
    r[128] = m->p[14];
    r[130] = m->p[7];
    r[131] = m->p[9];
    r[132] = m->time;
    r[133] = (r[131] * r[132]);
    r[134] = sin(r[133]);
    r[135] = (r[130] * r[134]);
    r[136] = m->p[11];
    r[137] = m->p[12];
    r[139] = (r[137] * r[132]);
    r[140] = sin(r[139]);
    r[141] = (r[136] * r[140]);
    r[142] = (r[135] + r[141]);
    r[143] = r[128] != 0.0 ? r[142] : r[56];
    r[145] = m->p[8];
    r[146] = m->p[10];
    r[148] = (r[146] * r[132]);
    r[149] = cos(r[148]);
    r[150] = (r[145] * r[149]);
    r[157] = (r[150] + r[141]);
    r[158] = r[128] != 0.0 ? r[157] : r[56];
    m->y[17] = r[143];    if (!isfinite(m->y[17])) return 1;
    m->y[18] = r[158];    if (!isfinite(m->y[18])) return 1;
    return 0;
}
static int rmc_asg_p1(ModelInstance* m) {
    double r[176]; (void)r;
    r[4] = m->p[19];
    r[5] = 2.0;
    r[6] = m->p[20];
    r[7] = (r[5] * r[6]);
    r[8] = m->y[1];
    r[9] = cos(r[8]);
    r[10] = (r[7] * r[9]);
    r[11] = (r[4] + r[10]);
    r[12] = m->p[21];
    r[16] = (r[6] * r[9]);
    r[17] = (r[12] + r[16]);
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[18+((e/1)*2+0+e%1)*1+l] = r[11+e*1+l];
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[18+((e/1)*2+1+e%1)*1+l] = r[17+e*1+l];
    r[26] = m->p[22];
    r[25] = r[17];
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[27+((e/1)*2+0+e%1)*1+l] = r[25+e*1+l];
    for (size_t e=0; e<1; ++e) for (size_t l=0; l<1; ++l)
        r[27+((e/1)*2+1+e%1)*1+l] = r[26+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[29+((e/2)*4+0+e%2)*1+l] = r[18+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[29+((e/2)*4+2+e%2)*1+l] = r[27+e*1+l];
    m->y[4] = r[29];    if (!isfinite(m->y[4])) return 1;
    m->y[5] = r[30];    if (!isfinite(m->y[5])) return 1;
    m->y[6] = r[31];    if (!isfinite(m->y[6])) return 1;
    m->y[7] = r[32];    if (!isfinite(m->y[7])) return 1;
    r[37] = m->p[25];
    r[40] = sin(r[8]);
    r[41] = (r[6] * r[40]);
    r[42] = m->y[2];
    r[43] = (r[41] * r[42]);
    r[44] = (-r[43]);
    r[45] = (r[37] * r[44]);
    r[51] = (r[7] * r[40]);
    r[53] = (r[51] * r[42]);
    r[54] = (-r[53]);
    r[55] = (r[37] * r[54]);
    r[56] = 0.0;
    r[61] = m->y[3];
    r[62] = (r[41] * r[61]);
    r[63] = (r[37] * r[62]);
    r[68] = 1.0;
    r[70] = (r[68] - r[37]);
    r[77] = (-r[62]);
    r[78] = (r[70] * r[77]);
    r[85] = (r[42] + r[61]);
    r[86] = (r[41] * r[85]);
    r[87] = (-r[86]);
    r[88] = (r[70] * r[87]);
    r[95] = (r[70] * r[43]);
    r[64] = r[45];
    r[65] = r[55];
    r[66] = r[56];
    r[67] = r[63];
    r[97] = r[78];
    r[98] = r[88];
    r[99] = r[95];
    r[100] = r[56];
    for (size_t k=0; k<4; ++k) r[101+k] = (r[64+k*1] + r[97+k*1]);
    m->y[8] = r[101];    if (!isfinite(m->y[8])) return 1;
    m->y[9] = r[102];    if (!isfinite(m->y[9])) return 1;
    m->y[10] = r[103];    if (!isfinite(m->y[10])) return 1;
    m->y[11] = r[104];    if (!isfinite(m->y[11])) return 1;
    r[107] = m->p[23];
    r[108] = m->y[0];
    r[109] = cos(r[108]);
    r[110] = (r[107] * r[109]);
    r[111] = m->p[24];
    r[114] = (r[108] + r[8]);
    r[115] = cos(r[114]);
    r[116] = (r[111] * r[115]);
    r[117] = (r[110] + r[116]);
    m->y[12] = r[117];    if (!isfinite(m->y[12])) return 1;
    m->y[13] = r[116];    if (!isfinite(m->y[13])) return 1;
    r[128] = m->p[14];
    r[130] = m->p[7];
    r[131] = m->p[9];
    r[132] = m->time;
    r[133] = (r[131] * r[132]);
    r[134] = sin(r[133]);
    r[135] = (r[130] * r[134]);
    r[136] = m->p[11];
    r[137] = m->p[12];
    r[139] = (r[137] * r[132]);
    r[140] = sin(r[139]);
    r[141] = (r[136] * r[140]);
    r[142] = (r[135] + r[141]);
    r[143] = r[128] != 0.0 ? r[142] : r[56];
    r[145] = m->p[8];
    r[146] = m->p[10];
    r[148] = (r[146] * r[132]);
    r[149] = cos(r[148]);
    r[150] = (r[145] * r[149]);
    r[157] = (r[150] + r[141]);
    r[158] = r[128] != 0.0 ? r[157] : r[56];
    m->y[17] = r[143];    if (!isfinite(m->y[17])) return 1;
    m->y[18] = r[158];    if (!isfinite(m->y[18])) return 1;
    r[162] = 0.5;
    for (size_t k=0; k<2; ++k) r[163+k] = m->y[2+k];
    for (size_t k=0; k<2; ++k) r[165+k] = (r[162+k*0] * r[163+k*1]);
    r[167] = r[29];
    r[168] = r[30];
    r[169] = r[31];
    r[170] = r[32];
    for (size_t i=0; i<1; ++i) for (size_t j=0; j<2; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[165+i*2+k]*r[167+k*2+j];
        r[171+i*2+j]=sum;
    }
    r[173] = r[163];
    r[174] = r[164];
    for (size_t i=0; i<1; ++i) for (size_t j=0; j<1; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[171+i*2+k]*r[173+k*1+j];
        r[175+i*1+j]=sum;
    }
    m->y[16] = r[175];    if (!isfinite(m->y[16])) return 1;
    return 0;
}
typedef int (*RmcAssign)(ModelInstance* m);
static const RmcAssign rmc_asg_fn[2] = { rmc_asg_p0,rmc_asg_p1, };
static const size_t rmc_asg_seq[2] = {
    0,1,
};
/* One issued schedule, in order; the first non-zero program result stops it. */
RMC_API int rmc_assign(ModelInstance* m, size_t first, size_t count) {
    for (size_t k = first; k < first + count; ++k) { int result = rmc_asg_fn[rmc_asg_seq[k]](m); if (result != 0) return result; }
    return 0;
}

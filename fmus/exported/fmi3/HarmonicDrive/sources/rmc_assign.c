
#include "model.h"
/* Exact-assignment programs of the refresh plans. */
typedef int RmcAssignUnit;

static int rmc_asg_p0(ModelInstance* m) {
    double r[14]; (void)r;
    r[1] = m->p[12];
    r[2] = m->p[0];
    r[3] = (-r[2]);
    r[4] = fmax(r[1], r[3]);
    r[6] = fmin(r[4], r[2]);
    m->y[2] = r[6];    if (!isfinite(m->y[2])) return 1;
    r[8] = m->p[13];
    r[9] = m->p[1];
    r[10] = (-r[9]);
    r[11] = fmax(r[8], r[10]);
    r[13] = fmin(r[11], r[9]);
    m->y[3] = r[13];    if (!isfinite(m->y[3])) return 1;
    return 0;
}
static int rmc_asg_p1(ModelInstance* m) {
    double r[78]; (void)r;
    r[1] = m->p[12];
    r[2] = m->p[0];
    r[3] = (-r[2]);
    r[4] = fmax(r[1], r[3]);
    r[6] = fmin(r[4], r[2]);
    m->y[2] = r[6];    if (!isfinite(m->y[2])) return 1;
    r[8] = m->p[13];
    r[9] = m->p[1];
    r[10] = (-r[9]);
    r[11] = fmax(r[8], r[10]);
    r[13] = fmin(r[11], r[9]);
    m->y[3] = r[13];    if (!isfinite(m->y[3])) return 1;
    r[16] = fabs(r[1]);
    r[18] = (r[16] > r[2] ? 1.0 : 0.0);
    r[19] = 0.0;
    r[20] = 1.0;
    r[21] = r[18] != 0.0 ? r[20] : r[19];
    m->y[10] = r[21];    if (!isfinite(m->y[10])) return 1;
    r[24] = fabs(r[8]);
    r[26] = (r[24] > r[9] ? 1.0 : 0.0);
    r[29] = r[26] != 0.0 ? r[20] : r[19];
    m->y[11] = r[29];    if (!isfinite(m->y[11])) return 1;
    r[31] = m->p[4];
    r[33] = (r[31] > r[19] ? 1.0 : 0.0);
    r[35] = m->y[0];
    r[36] = r[33] != 0.0 ? r[35] : r[6];
    m->y[4] = r[36];    if (!isfinite(m->y[4])) return 1;
    r[38] = m->p[5];
    r[40] = (r[38] > r[19] ? 1.0 : 0.0);
    r[42] = m->y[1];
    r[43] = r[40] != 0.0 ? r[42] : r[13];
    m->y[5] = r[43];    if (!isfinite(m->y[5])) return 1;
    r[46] = m->p[2];
    r[47] = (r[36] / r[46]);
    m->y[8] = r[47];    if (!isfinite(m->y[8])) return 1;
    r[50] = m->p[6];
    r[51] = m->p[14];
    r[52] = (r[50] * r[51]);
    r[53] = (r[36] - r[52]);
    r[54] = m->p[8];
    r[56] = m->p[11];
    r[57] = (r[51] / r[56]);
    r[58] = tanh(r[57]);
    r[59] = (r[54] * r[58]);
    r[60] = (r[53] - r[59]);
    m->y[6] = r[60];    if (!isfinite(m->y[6])) return 1;
    r[63] = m->p[3];
    r[64] = (r[43] / r[63]);
    m->y[9] = r[64];    if (!isfinite(m->y[9])) return 1;
    r[67] = m->p[7];
    r[68] = m->p[15];
    r[69] = (r[67] * r[68]);
    r[70] = (r[43] - r[69]);
    r[71] = m->p[9];
    r[74] = (r[68] / r[56]);
    r[75] = tanh(r[74]);
    r[76] = (r[71] * r[75]);
    r[77] = (r[70] - r[76]);
    m->y[7] = r[77];    if (!isfinite(m->y[7])) return 1;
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

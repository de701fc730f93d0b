
#include "model.h"
/* Exact-assignment programs of the refresh plans. */
typedef int RmcAssignUnit;

static int rmc_asg_p0(ModelInstance* m) {
    double r[66]; (void)r;
    r[1] = m->time;
    r[2] = m->p[8];
    r[3] = (r[1] < r[2] ? 1.0 : 0.0);
    r[4] = m->p[10];
    r[5] = m->p[0];
    r[6] = m->p[2];
    r[7] = m->p[4];
    r[9] = (r[7] * r[1]);
    r[10] = sin(r[9]);
    r[11] = (r[6] * r[10]);
    r[12] = (r[5] + r[11]);
    r[13] = 0.0;
    r[14] = r[4] != 0.0 ? r[13] : r[12];
    r[15] = 1.0;
    r[16] = r[3] != 0.0 ? r[15] : r[14];
    m->y[4] = r[16];    if (!isfinite(m->y[4])) return 1;
    r[19] = m->p[9];
    r[20] = (r[1] < r[19] ? 1.0 : 0.0);
    r[21] = m->p[11];
    r[22] = m->p[1];
    r[23] = m->p[3];
    r[24] = m->p[5];
    r[26] = (r[24] * r[1]);
    r[27] = sin(r[26]);
    r[28] = (r[23] * r[27]);
    r[29] = (r[22] + r[28]);
    r[31] = r[21] != 0.0 ? r[13] : r[29];
    r[33] = r[20] != 0.0 ? r[15] : r[31];
    m->y[5] = r[33];    if (!isfinite(m->y[5])) return 1;
    r[36] = m->p[15];
    r[37] = m->p[16];
    m->y[0] = r[36];    if (!isfinite(m->y[0])) return 1;
    m->y[1] = r[37];    if (!isfinite(m->y[1])) return 1;
    r[44] = m->p[13];
    r[45] = (r[16] * r[44]);
    r[46] = m->p[6];
    r[47] = (r[45] + r[46]);
    r[49] = r[4] != 0.0 ? r[36] : r[47];
    r[51] = r[3] != 0.0 ? r[44] : r[49];
    m->y[2] = r[51];    if (!isfinite(m->y[2])) return 1;
    r[58] = m->p[14];
    r[59] = (r[33] * r[58]);
    r[60] = m->p[7];
    r[61] = (r[59] + r[60]);
    r[63] = r[21] != 0.0 ? r[37] : r[61];
    r[65] = r[20] != 0.0 ? r[58] : r[63];
    m->y[3] = r[65];    if (!isfinite(m->y[3])) return 1;
    return 0;
}
typedef int (*RmcAssign)(ModelInstance* m);
static const RmcAssign rmc_asg_fn[1] = { rmc_asg_p0, };
static const size_t rmc_asg_seq[1] = {
    0,
};
/* One issued schedule, in order; the first non-zero program result stops it. */
RMC_API int rmc_assign(ModelInstance* m, size_t first, size_t count) {
    for (size_t k = first; k < first + count; ++k) { int result = rmc_asg_fn[rmc_asg_seq[k]](m); if (result != 0) return result; }
    return 0;
}


#include "model.h"
/* Target isolators and causal runs of the projection blocks. */
typedef int RmcIsolatorsUnit;


static int rmc_iso_p0(ModelInstance* m, double* o) {
    double r[7]; (void)r; (void)m; (void)o;
    r[0] = m->y[2];
    r[1] = m->p[12];
    r[2] = m->p[0];
    r[3] = (-r[2]);
    r[4] = fmax(r[1], r[3]);
    r[5] = m->p[0];
    r[6] = fmin(r[4], r[5]);
    o[0] = r[6];
    return 0;
}

static int rmc_iso_p1(ModelInstance* m, double* o) {
    double r[7]; (void)r; (void)m; (void)o;
    r[0] = m->y[3];
    r[1] = m->p[13];
    r[2] = m->p[1];
    r[3] = (-r[2]);
    r[4] = fmax(r[1], r[3]);
    r[5] = m->p[1];
    r[6] = fmin(r[4], r[5]);
    o[0] = r[6];
    return 0;
}

static int rmc_iso_p2(ModelInstance* m, double* o) {
    double r[7]; (void)r; (void)m; (void)o;
    r[0] = m->y[4];
    r[1] = m->p[4];
    r[2] = 0.0;
    r[3] = (r[1] > r[2] ? 1.0 : 0.0);
    r[4] = m->y[2];
    r[5] = m->y[0];
    r[6] = r[3] != 0.0 ? r[5] : r[4];
    o[0] = r[6];
    return 0;
}

static int rmc_iso_p3(ModelInstance* m, double* o) {
    double r[7]; (void)r; (void)m; (void)o;
    r[0] = m->y[5];
    r[1] = m->p[5];
    r[2] = 0.0;
    r[3] = (r[1] > r[2] ? 1.0 : 0.0);
    r[4] = m->y[3];
    r[5] = m->y[1];
    r[6] = r[3] != 0.0 ? r[5] : r[4];
    o[0] = r[6];
    return 0;
}

static int rmc_iso_p4(ModelInstance* m, double* o) {
    double r[4]; (void)r; (void)m; (void)o;
    r[0] = m->y[8];
    r[1] = m->y[4];
    r[2] = m->p[2];
    r[3] = (r[1] / r[2]);
    o[0] = r[3];
    return 0;
}

static int rmc_iso_p5(ModelInstance* m, double* o) {
    double r[4]; (void)r; (void)m; (void)o;
    r[0] = m->y[9];
    r[1] = m->y[5];
    r[2] = m->p[3];
    r[3] = (r[1] / r[2]);
    o[0] = r[3];
    return 0;
}

static int rmc_iso_p6(ModelInstance* m, double* o) {
    double r[13]; (void)r; (void)m; (void)o;
    r[0] = m->y[6];
    r[1] = m->y[4];
    r[2] = m->p[6];
    r[3] = m->p[14];
    r[4] = (r[2] * r[3]);
    r[5] = (r[1] - r[4]);
    r[6] = m->p[8];
    r[7] = m->p[14];
    r[8] = m->p[11];
    r[9] = (r[7] / r[8]);
    r[10] = tanh(r[9]);
    r[11] = (r[6] * r[10]);
    r[12] = (r[5] - r[11]);
    o[0] = r[12];
    return 0;
}

static int rmc_iso_p7(ModelInstance* m, double* o) {
    double r[13]; (void)r; (void)m; (void)o;
    r[0] = m->y[7];
    r[1] = m->y[5];
    r[2] = m->p[7];
    r[3] = m->p[15];
    r[4] = (r[2] * r[3]);
    r[5] = (r[1] - r[4]);
    r[6] = m->p[9];
    r[7] = m->p[15];
    r[8] = m->p[11];
    r[9] = (r[7] / r[8]);
    r[10] = tanh(r[9]);
    r[11] = (r[6] * r[10]);
    r[12] = (r[5] - r[11]);
    o[0] = r[12];
    return 0;
}

static int rmc_iso_p8(ModelInstance* m, double* o) {
    double r[8]; (void)r; (void)m; (void)o;
    r[0] = m->y[10];
    r[1] = m->p[12];
    r[2] = fabs(r[1]);
    r[3] = m->p[0];
    r[4] = (r[2] > r[3] ? 1.0 : 0.0);
    r[5] = 0.0;
    r[6] = 1.0;
    r[7] = r[4] != 0.0 ? r[6] : r[5];
    o[0] = r[7];
    return 0;
}

static int rmc_iso_p9(ModelInstance* m, double* o) {
    double r[8]; (void)r; (void)m; (void)o;
    r[0] = m->y[11];
    r[1] = m->p[13];
    r[2] = fabs(r[1]);
    r[3] = m->p[1];
    r[4] = (r[2] > r[3] ? 1.0 : 0.0);
    r[5] = 0.0;
    r[6] = 1.0;
    r[7] = r[4] != 0.0 ? r[6] : r[5];
    o[0] = r[7];
    return 0;
}
RMC_API const RmcProgram rmc_iso_fn[10] = { rmc_iso_p0,rmc_iso_p1,rmc_iso_p2,rmc_iso_p3,rmc_iso_p4,rmc_iso_p5,rmc_iso_p6,rmc_iso_p7,rmc_iso_p8,rmc_iso_p9, };
RMC_API const size_t rmc_iso_group[10] = { 0,1,8,9,2,3,4,5,6,7, };
RMC_API const size_t rmc_iso_slot[10] = { 0,0,0,0,0,0,0,0,0,0, };


#include "model.h"
/* Forward-Jacobian programs of the projection blocks. */
typedef int RmcJacobianUnit;


static int rmc_jvp_p0(ModelInstance* m, const double* seed, double* o) {
    double r[12]; (void)r; (void)m; (void)o; (void)seed;
    for (size_t k=0; k<2; ++k) { r[0+2*k] = m->y[0+k]; r[0+2*k+1] = seed[0+k]; }
    for (size_t k=0; k<2; ++k) { r[4+2*k] = m->y[2+k]; r[4+2*k+1] = seed[2+k]; }
    for (size_t k=0; k<2; ++k) {
        double a = r[0+k*2], da = r[0+k*2+1];
        double b = r[4+k*2], db = r[4+k*2+1];
        r[8+2*k] = a - b; r[8+2*k+1] = da - db;
    }
    o[0] = r[9];
    o[1] = r[11];
    return 0;
}
RMC_API const RmcJvpProgram rmc_jvp_fn[1] = { rmc_jvp_p0, };

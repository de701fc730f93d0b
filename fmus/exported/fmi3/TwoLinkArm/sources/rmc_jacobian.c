
#include "model.h"
/* Forward-Jacobian programs of the projection blocks. */
typedef int RmcJacobianUnit;


static int rmc_jvp_p0(ModelInstance* m, const double* seed, double* o) {
    double r[71]; (void)r; (void)m; (void)o; (void)seed;
    for (size_t k=0; k<4; ++k) r[0+k] = m->y[4+k];
    r[4] = 0.0;
    for (size_t k=0; k<2; ++k) { r[5+2*k] = m->y[14+k]; r[5+2*k+1] = seed[14+k]; }
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<2; ++j) for (size_t k=0; k<1; ++k)
        r[9+(i*2+j)*1+k]=r[5+(j*2+i)*1+k];
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<1; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[0+i*2+k]*r[9+k*1+j];
        r[13+i*1+j]=sum;
    }
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<1; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[0+i*2+k]*r[11+k*1+j];
        r[15+i*1+j]=sum;
    }
    for (size_t k=0; k<4; ++k) r[17+k] = m->y[8+k];
    for (size_t k=0; k<2; ++k) r[21+k] = m->y[2+k];
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<1; ++j) {
        double sum=0.0;
        for (size_t k=0; k<2; ++k) sum+=r[17+i*2+k]*r[21+k*1+j];
        r[23+i*1+j]=sum;
    }
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[25+((e/1)*2+0+e%1)*1+l] = r[13+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[25+((e/1)*2+1+e%1)*1+l] = r[15+e*1+l];
    for (size_t k=0; k<2; ++k) for (size_t l=0; l<1; ++l) r[29+k*1+l] = r[4+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[31+((e/1)*2+0+e%1)*1+l] = r[23+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[31+((e/1)*2+1+e%1)*1+l] = r[29+e*1+l];
    for (size_t k=0; k<2; ++k) {
        double a = r[25+k*2], da = r[25+k*2+1];
        double b = r[31+k*2], db = r[31+k*2+1];
        r[35+2*k] = a + b; r[35+2*k+1] = da + db;
    }
    for (size_t k=0; k<2; ++k) r[39+k] = m->y[12+k];
    for (size_t k=0; k<2; ++k) for (size_t l=0; l<1; ++l) r[41+k*1+l] = r[4+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[43+((e/1)*2+0+e%1)*1+l] = r[39+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[43+((e/1)*2+1+e%1)*1+l] = r[41+e*1+l];
    for (size_t k=0; k<2; ++k) {
        double a = r[35+k*2], da = r[35+k*2+1];
        double b = r[43+k*2], db = r[43+k*2+1];
        r[47+2*k] = a + b; r[47+2*k+1] = da + db;
    }
    for (size_t k=0; k<2; ++k) r[51+k] = m->p[26+k];
    for (size_t k=0; k<2; ++k) r[53+k] = m->p[28+k];
    for (size_t k=0; k<2; ++k) r[55+k] = (r[51+k*1] + r[53+k*1]);
    for (size_t k=0; k<2; ++k) r[57+k] = m->y[17+k];
    for (size_t k=0; k<2; ++k) r[59+k] = (r[55+k*1] + r[57+k*1]);
    for (size_t k=0; k<2; ++k) for (size_t l=0; l<1; ++l) r[61+k*1+l] = r[4+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[63+((e/1)*2+0+e%1)*1+l] = r[59+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[63+((e/1)*2+1+e%1)*1+l] = r[61+e*1+l];
    for (size_t k=0; k<2; ++k) {
        double a = r[47+k*2], da = r[47+k*2+1];
        double b = r[63+k*2], db = r[63+k*2+1];
        r[67+2*k] = a - b; r[67+2*k+1] = da - db;
    }
    o[0] = r[68];    o[1] = r[70];
    return 0;
}
RMC_API const RmcJvpProgram rmc_jvp_fn[1] = { rmc_jvp_p0, };

static int rmc_lane_p0(ModelInstance* m, const double* seed, double* o) {
    double r[333]; (void)r; (void)m; (void)o; (void)seed;
    for (size_t k=0; k<4; ++k) {
        r[207+4*k] = m->y[4+k];
        for (size_t l=1; l<4; ++l) r[207+4*k+l] = seed[(4+k)*3+(l-1)];
    }
    for (size_t k=0; k<2; ++k) {
        r[223+4*k] = m->y[14+k];
        for (size_t l=1; l<4; ++l) r[223+4*k+l] = seed[(14+k)*3+(l-1)];
    }
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<1; ++j) {
        double c[4] = {0.0};
        for (size_t k=0; k<2; ++k) {
            size_t x=207+(i*2+k)*4, y=223+(k*1+j)*4;
            c[0] += r[x]*r[y];
            for (size_t l=1; l<4; ++l) c[l] += r[x+l]*r[y] + r[x]*r[y+l];
        }
        for (size_t l=0; l<4; ++l) r[231+(i*1+j)*4+l]=c[l];
    }
    for (size_t k=0; k<4; ++k) {
        r[239+4*k] = m->y[8+k];
        for (size_t l=1; l<4; ++l) r[239+4*k+l] = seed[(8+k)*3+(l-1)];
    }
    for (size_t k=0; k<2; ++k) {
        r[255+4*k] = m->y[2+k];
        for (size_t l=1; l<4; ++l) r[255+4*k+l] = seed[(2+k)*3+(l-1)];
    }
    for (size_t i=0; i<2; ++i) for (size_t j=0; j<1; ++j) {
        double c[4] = {0.0};
        for (size_t k=0; k<2; ++k) {
            size_t x=239+(i*2+k)*4, y=255+(k*1+j)*4;
            c[0] += r[x]*r[y];
            for (size_t l=1; l<4; ++l) c[l] += r[x+l]*r[y] + r[x]*r[y+l];
        }
        for (size_t l=0; l<4; ++l) r[263+(i*1+j)*4+l]=c[l];
    }
    for (size_t k=0; k<2; ++k) {
        size_t x = 231+k*4, y = 263+k*4, z = 271+k*4;
        double a = r[x], b = r[y], c[4];
        c[0] = a + b; for (size_t l=1; l<4; ++l) c[l] = r[x+l] + r[y+l];
        for (size_t l=0; l<4; ++l) r[z+l] = c[l];
    }
    for (size_t k=0; k<2; ++k) {
        r[279+4*k] = m->y[12+k];
        for (size_t l=1; l<4; ++l) r[279+4*k+l] = seed[(12+k)*3+(l-1)];
    }
    for (size_t k=0; k<2; ++k) {
        size_t x = 271+k*4, y = 279+k*4, z = 287+k*4;
        double a = r[x], b = r[y], c[4];
        c[0] = a + b; for (size_t l=1; l<4; ++l) c[l] = r[x+l] + r[y+l];
        for (size_t l=0; l<4; ++l) r[z+l] = c[l];
    }
    for (size_t k=0; k<2; ++k) r[44+k] = m->p[26+k];
    r[46] = 0.0;
    for (size_t k=0; k<2; ++k) r[47+k] = m->p[28+k];
    for (size_t k=0; k<2; ++k) r[49+k] = (r[44+k*1] + r[47+k*1]);
    for (size_t k=0; k<2; ++k) {
        r[295+4*k] = m->y[17+k];
        for (size_t l=1; l<4; ++l) r[295+4*k+l] = seed[(17+k)*3+(l-1)];
    }
    for (size_t k=0; k<2; ++k) for (size_t l=0; l<1; ++l) r[55+k*1+l] = r[46+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[303+((e/1)*4+0+e%1)*1+l] = r[49+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[303+((e/1)*4+1+e%1)*1+l] = r[55+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[303+((e/1)*4+2+e%1)*1+l] = r[55+e*1+l];
    for (size_t e=0; e<2; ++e) for (size_t l=0; l<1; ++l)
        r[303+((e/1)*4+3+e%1)*1+l] = r[55+e*1+l];
    for (size_t k=0; k<2; ++k) {
        size_t x = 303+k*4, y = 295+k*4, z = 311+k*4;
        double a = r[x], b = r[y], c[4];
        c[0] = a + b; for (size_t l=1; l<4; ++l) c[l] = r[x+l] + r[y+l];
        for (size_t l=0; l<4; ++l) r[z+l] = c[l];
    }
    for (size_t k=0; k<2; ++k) {
        size_t x = 287+k*4, y = 311+k*4, z = 319+k*4;
        double a = r[x], b = r[y], c[4];
        c[0] = a - b; for (size_t l=1; l<4; ++l) c[l] = r[x+l] - r[y+l];
        for (size_t l=0; l<4; ++l) r[z+l] = c[l];
    }
    r[327] = r[320];
    r[329] = r[321];
    r[331] = r[322];
    r[328] = r[324];
    r[330] = r[325];
    r[332] = r[326];
    o[0] = r[327];    o[1] = r[328];    o[2] = r[329];    o[3] = r[330];    o[4] = r[331];    o[5] = r[332];
    return 0;
}
RMC_API const RmcJvpProgram rmc_lane_fn[1] = { rmc_lane_p0, };

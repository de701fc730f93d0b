/* One FMI 3.0 FMU as one translation unit: the same model table, equations, integrator and
 * shared checks as fmu2.c, with the FMI 3.0 glue. Compile this file alone:
 *
 *     cc -std=c99 -shared -fPIC -fvisibility=hidden -I. -o TwoLinkArm.so fmu3.c -lm */
#include "variables.c"
#include "model.c"
#include "dop853.c"
#include "instance.c"
#include "fmi3_glue.c"

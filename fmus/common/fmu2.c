/* One FMI 2.0 FMU as one translation unit: the model's generated variable table, its equations,
 * the Co-Simulation integrator, the checks shared with FMI 3.0 and the FMI 2.0 glue. Everything but the 44 FMI functions is
 * static (model.h), so that nothing else is exported and the FMUs built with
 * FMI2_FUNCTION_PREFIX link into one program. Compile this file alone:
 *
 *     cc -std=c99 -shared -fPIC -fvisibility=hidden -I. -o TwoLinkArm.so fmu2.c -lm */
#include "variables.c"
#include "model.c"
#include "dop853.c"
#include "instance.c"
#include "fmi2_glue.c"

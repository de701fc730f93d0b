/* The master's inner loop for FMU calls: a run of consecutive fmi2GetReal / fmi2SetReal /
 * fmi2DoStep calls of a compiled schedule, executed in one call from Python.
 *
 * A Python master pays about a microsecond of call overhead per FMI call; a Section 5 step has
 * ten of them. The schedule (python/cosim/engine/loop.py) fuses each run of FMU operations between two
 * Python components into one kernel_run call. All signal values live in one array of doubles,
 * indexed by slot; the kernel only moves values between that array and the FMUs. */
#include <math.h>
#include <stddef.h>
#include <string.h>

/* The three FMI 2.0 functions the kernel calls, declared as the standard's fmi2FunctionTypes.h
 * does (fmi2Status is an enum, fmi2ValueReference an unsigned int, fmi2Real a double), so that
 * the kernel builds without the FMI headers. */
typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
#define fmi2True 1
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef fmi2Status fmi2GetRealTYPE(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
typedef fmi2Status fmi2SetRealTYPE(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
typedef fmi2Status fmi2DoStepTYPE(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

enum { OP_GET = 0, OP_SET = 1, OP_STEP = 2, OP_SNAPSHOT = 3 };
enum { KERNEL_OK = 0, KERNEL_STATUS = 1, KERNEL_NON_FINITE = 2 };

typedef struct {
    int kind;
    fmi2Component component;
    fmi2GetRealTYPE *getReal;        /* OP_GET */
    fmi2SetRealTYPE *setReal;        /* OP_SET */
    fmi2DoStepTYPE *doStep;          /* OP_STEP */
    const fmi2ValueReference *vr;
    size_t n;
    long offset;       /* OP_GET: first slot written; OP_SET: first slot read, or -1 to gather;
                          OP_SNAPSHOT: number of slots copied */
    const long *gather;  /* OP_SET with offset -1: the slot of each input */
    double *buffer;      /* OP_SET with offset -1: n doubles */
    int fromSnapshot;    /* OP_SET: read the start-of-step values (Jacobi) */
    size_t check;        /* OP_GET: the first `check` values written must be finite */
    double h;            /* OP_STEP: communication step size */
} Op;

static fmi2Status set_inputs(const Op *op, const double *values, const double *snapshot)
{
    const double *source = op->fromSnapshot ? snapshot : values;
    if (op->offset >= 0) return op->setReal(op->component, op->vr, op->n, source + op->offset);
    for (size_t j = 0; j < op->n; j++) op->buffer[j] = source[op->gather[j]];
    return op->setReal(op->component, op->vr, op->n, op->buffer);
}

/* Executes ops[0..count-1] at time t. Returns KERNEL_OK, or KERNEL_STATUS with the FMU's
 * status in *status, or KERNEL_NON_FINITE; *failed is then the index of the failing op. */
int kernel_run(const Op *ops, int count, double t, double *values, double *snapshot,
               int *failed, int *status)
{
    for (int i = 0; i < count; i++) {
        const Op *op = &ops[i];
        fmi2Status s = fmi2OK;
        switch (op->kind) {
        case OP_GET:
            s = op->getReal(op->component, op->vr, op->n, values + op->offset);
            if (s <= fmi2Warning) {
                for (size_t j = 0; j < op->check; j++) {
                    if (!isfinite(values[op->offset + j])) {
                        *failed = i;
                        return KERNEL_NON_FINITE;
                    }
                }
            }
            break;
        case OP_SET:
            s = set_inputs(op, values, snapshot);
            break;
        case OP_STEP:
            s = op->doStep(op->component, t, op->h, fmi2True);
            break;
        case OP_SNAPSHOT:
            memcpy(snapshot, values, (size_t)op->offset * sizeof *values);
            break;
        default:
            break;
        }
        if (s > fmi2Warning) {
            *failed = i;
            *status = (int)s;
            return KERNEL_STATUS;
        }
    }
    return KERNEL_OK;
}

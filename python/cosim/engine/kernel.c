/* The master's inner loop for FMU calls: a run of consecutive fmi2GetReal / fmi2SetReal /
 * fmi2DoStep calls of a compiled schedule executed in one call from Python (kernel_run), and
 * whole steps, many at a time, when only FMUs are due (kernel_steps).
 *
 * A Python master pays about a microsecond of call overhead per FMI call; a loop of three FMUs
 * makes ten of them a step. The schedule (python/cosim/engine/loop.py) fuses each run of FMU operations between two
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

/* Their FMI 3.0 counterparts, as fmi3FunctionTypes.h declares them (fmi3Status has the same
 * values as fmi2Status up to fmi3Fatal, fmi3ValueReference is a uint32_t, fmi3Boolean a bool). */
typedef void *fmi3Instance;
typedef unsigned int fmi3ValueReference;
typedef _Bool fmi3Boolean;
typedef int fmi3Status;
typedef fmi3Status fmi3GetFloat64TYPE(fmi3Instance, const fmi3ValueReference[], size_t, double[], size_t);
typedef fmi3Status fmi3SetFloat64TYPE(fmi3Instance, const fmi3ValueReference[], size_t, const double[], size_t);
typedef fmi3Status fmi3DoStepTYPE(fmi3Instance, double, double, fmi3Boolean, fmi3Boolean *,
                                  fmi3Boolean *, fmi3Boolean *, double *);

/* The FMI version of a call is the op's: the GET, SET and STEP kinds have FMI 3.0 twins. */
enum { OP_GET = 0, OP_SET = 1, OP_STEP = 2, OP_SNAPSHOT = 3, OP_GET3 = 4, OP_SET3 = 5, OP_STEP3 = 6 };
enum { KERNEL_OK = 0, KERNEL_STATUS = 1, KERNEL_NON_FINITE = 2, KERNEL_TERMINATE = 3 };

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
    fmi3GetFloat64TYPE *getFloat64;  /* OP_GET3 */
    fmi3SetFloat64TYPE *setFloat64;  /* OP_SET3 */
    fmi3DoStepTYPE *doStep3;         /* OP_STEP3 */
} Op;

/* The input values of an OP_SET / OP_SET3: in place when their slots are consecutive. */
static const double *inputs_of(const Op *op, const double *values, const double *snapshot)
{
    const double *source = op->fromSnapshot ? snapshot : values;
    if (op->offset >= 0) return source + op->offset;
    for (size_t j = 0; j < op->n; j++) op->buffer[j] = source[op->gather[j]];
    return op->buffer;
}

static int any_non_finite(const Op *op, const double *values)
{
    for (size_t j = 0; j < op->check; j++) {
        if (!isfinite(values[op->offset + (long)j])) return 1;
    }
    return 0;
}

/* fmi3DoStep without event mode and early return: a request to terminate is a failure. */
static int do_step3(const Op *op, double t, int *terminate)
{
    fmi3Boolean event = 0, stop = 0, early = 0;
    double reached = t;
    int s = op->doStep3(op->component, t, op->h, 1, &event, &stop, &early, &reached);
    *terminate = s <= fmi2Warning && stop;
    return s;
}

/* Executes ops[0..count-1] at time t. Returns KERNEL_OK, or KERNEL_STATUS with the FMU's
 * status in *status, or KERNEL_NON_FINITE, or KERNEL_TERMINATE (fmi3DoStep asked to end the
 * simulation); *failed is then the index of the failing op. */
static int run_ops(const Op *ops, int count, double t, double *values, double *snapshot,
                   int *failed, int *status)
{
    for (int i = 0; i < count; i++) {
        const Op *op = &ops[i];
        int s = fmi2OK, terminate = 0;
        switch (op->kind) {
        case OP_GET:
            s = op->getReal(op->component, op->vr, op->n, values + op->offset);
            break;
        case OP_GET3:
            s = op->getFloat64(op->component, op->vr, op->n, values + op->offset, op->n);
            break;
        case OP_SET:
            s = op->setReal(op->component, op->vr, op->n, inputs_of(op, values, snapshot));
            break;
        case OP_SET3:
            s = op->setFloat64(op->component, op->vr, op->n, inputs_of(op, values, snapshot), op->n);
            break;
        case OP_STEP:
            s = op->doStep(op->component, t, op->h, fmi2True);
            break;
        case OP_STEP3:
            s = do_step3(op, t, &terminate);
            break;
        case OP_SNAPSHOT:
            memcpy(snapshot, values, (size_t)op->offset * sizeof *values);
            break;
        default:
            break;
        }
        if ((op->kind == OP_GET || op->kind == OP_GET3) && s <= fmi2Warning
            && any_non_finite(op, values)) {
            *failed = i;
            return KERNEL_NON_FINITE;
        }
        if (terminate) {
            *failed = i;
            return KERNEL_TERMINATE;
        }
        if (s > fmi2Warning) {
            *failed = i;
            *status = (int)s;
            return KERNEL_STATUS;
        }
    }
    return KERNEL_OK;
}

/* One run of ops from Python (a stretch of a step between two Python components). */
int kernel_run(const Op *ops, int count, double t, double *values, double *snapshot,
               int *failed, int *status)
{
    return run_ops(ops, count, t, values, snapshot, failed, status);
}

/* Whole steps: when no Python component is due at step k, the step is the ops of
 * evaluate[k % cycle], the sample, then the ops of advance[k % cycle] (the fmi2DoStep calls and
 * the reads that open step k + 1), exactly as python/cosim/engine/loop.py runs them one by one. */

typedef struct {
    const Op *ops;
    int count;         /* evaluate: -1 when a Python component is due (the step is Python's) */
} Table;

typedef struct {
    long cycle;                /* least common multiple of the periods, in base steps */
    const Table *evaluate;     /* per residue of k modulo cycle: steps 1-2 */
    const Table *advance;      /* per residue: step 4, then the next step's leading reads */
    Table first;               /* the leading reads of step 0 */
    double t0, h;              /* t_k = t0 + k h */
    long n, every;             /* last step; record when k % every == 0 or k == n */
    double *values, *snapshot; /* the slots, and the Jacobi start-of-step copy */
    double *data;              /* the samples: `width` columns of `rows` values */
    long width;
    const long *record;        /* the slot of each of the `width` recorded values */
    long rows;                 /* the samples a column holds */
    double *block;             /* RECORD_BLOCK rows of `width` values (kernel_record) */
} Plan;

typedef struct {
    long k;        /* in: first step; out: the next step to run, or the failing step */
    long row;      /* in/out: samples written */
    int phase;     /* out, on failure: 0 first, 1 evaluate, 2 advance */
    int failed;    /* out, on failure: the op's index in its table */
    int status;    /* out, on KERNEL_STATUS: the FMU's status */
} Progress;

static int run_table(const Table *table, double t, const Plan *plan, Progress *at, int phase)
{
    if (table->count <= 0) return KERNEL_OK;
    int code = run_ops(table->ops, table->count, t, plan->values, plan->snapshot,
                       &at->failed, &at->status);
    if (code != KERNEL_OK) at->phase = phase;
    return code;
}

/* The samples go to `data` column by column (`width` columns of `rows` values: each column is
 * contiguous, as a column store such as Parquet takes it). A sample is first gathered into
 * a row of `block` (RECORD_BLOCK rows of `width` values, which stay in the cache); a full
 * block is then copied into the columns, RECORD_BLOCK values a column at a time. */
enum { RECORD_BLOCK = 256 };

/* Rows first .. first + count - 1 of the block into the columns. */
static void flush_block(const double *block, long width, double *data, long rows, long first, long count)
{
    for (long j = 0; j < width; j++) {
        double *column = data + (size_t)j * (size_t)rows + first;
        for (long i = 0; i < count; i++) column[i] = block[(size_t)i * (size_t)width + (size_t)j];
    }
}

/* One sample: the recorded slots of `values`, in the recording's order, as row `row`. */
void kernel_record(const double *values, const long *slots, long width, double *data, int row, long rows,
                   double *block)
{
    double *into = block + (size_t)(row % RECORD_BLOCK) * (size_t)width;
    for (long j = 0; j < width; j++) into[j] = values[slots[j]];
    if (row % RECORD_BLOCK == RECORD_BLOCK - 1)
        flush_block(block, width, data, rows, row - (RECORD_BLOCK - 1), RECORD_BLOCK);
}

/* After the last sample (`count` rows written): the rows still in the block into the columns. */
void kernel_record_end(const double *block, long width, double *data, long rows, long count)
{
    long left = count % RECORD_BLOCK;
    flush_block(block, width, data, rows, count - left, left);
}

long kernel_record_block(void)
{
    return RECORD_BLOCK;
}

static void record(const Plan *plan, Progress *at)
{
    kernel_record(plan->values, plan->record, plan->width, plan->data, (int)at->row, plan->rows,
                  plan->block);
    at->row++;
}

/* Runs steps at->k .. end - 1, stopping early before a step at which a Python component is due
 * or at a failure (returned as by kernel_run; at->k is then the failing step). */
int kernel_steps(const Plan *plan, long end, Progress *at)
{
    for (long k = at->k; k < end; k++) {
        long r = k % plan->cycle;
        at->k = k;
        if (plan->evaluate[r].count < 0) return KERNEL_OK;
        double t = plan->t0 + (double)k * plan->h;
        int code = k == 0 ? run_table(&plan->first, t, plan, at, 0) : KERNEL_OK;
        if (code == KERNEL_OK) code = run_table(&plan->evaluate[r], t, plan, at, 1);
        if (code != KERNEL_OK) return code;
        if (k % plan->every == 0 || k == plan->n) record(plan, at);
        if (k == plan->n) break;
        code = run_table(&plan->advance[r], t, plan, at, 2);
        if (code != KERNEL_OK) return code;
    }
    at->k = end;
    return KERNEL_OK;
}

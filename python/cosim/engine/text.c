/* Doubles as text, exactly as printf's "%.17g" writes them (Python's '%.17g' % x: "nan", "inf"
 * and "-inf" for the non-finite), for the time series of a run (python/cosim/engine/output.py).
 *
 * %.17g prints the 17 significant digits of x correctly rounded, which reads back as the same
 * double. The C library does it in big-integer arithmetic, about 0.5 us a number; here the
 * digits are the integer D = round(x 10^p), 10^16 <= D < 10^17, with 10^p held to 128 bits: the
 * product's error is below 2^-70 of a unit of D, so D is exact unless x 10^p lies within 2^-52 of
 * a half-integer, where snprintf decides (about one number in 2^50). Compilers without a 128-bit
 * integer type (MSVC) use snprintf for every number. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* Longest "%.17g" text: "-1.2345678901234567e-308". */
#define TEXT_MAX 24

static size_t non_finite(double x, char *out)
{
    const char *text = isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
    memcpy(out, text, strlen(text));
    return strlen(text);
}

static size_t by_snprintf(double x, char *out)
{
    char text[32];
    const int n = snprintf(text, sizeof text, "%.17g", x);
    memcpy(out, text, (size_t)n);
    return (size_t)n;
}

#if defined(__SIZEOF_INT128__)

__extension__ typedef unsigned __int128 u128;  /* GCC and Clang */

/* 10^p = POW10[p - P_MIN] 2^EXP10[p - P_MIN], the significand in [2^127, 2^128) to nearest. */
enum { P_MIN = -300, P_MAX = 350 };
static u128 POW10[P_MAX - P_MIN + 1];
static int EXP10[P_MAX - P_MIN + 1];
static char PAIRS[200];  /* "00" "01" ... "99" */
static int ready;

/* bitlen of a nonzero u128 */
static int bit_length(u128 x)
{
    const uint64_t hi = (uint64_t)(x >> 64);
    return hi ? 128 - __builtin_clzll(hi) : 64 - __builtin_clzll((uint64_t)x);
}

/* (hi 2^64 + lo) / 2^shift rounded to nearest, 0 < shift < 64, hi < 2^(128 + shift - 64). */
static u128 round_shift(u128 hi, uint64_t lo, int shift)
{
    const u128 whole = (hi << (64 - shift)) | (lo >> shift);
    const uint64_t rest = lo << (64 - shift);
    return whole + (rest >> 63);
}

/* Builds the table once: each entry from its neighbour by one exact multiplication or division
 * by 10 and one rounding (at most 350 roundings of 2^-128: below 2^-119 in all). */
static void build_table(void)
{
    u128 s = (u128)1 << 127;
    int e = -127;
    for (int i = 0; i < 100; i++) { PAIRS[2 * i] = (char)('0' + i / 10); PAIRS[2 * i + 1] = (char)('0' + i % 10); }
    POW10[-P_MIN] = s;
    EXP10[-P_MIN] = e;
    for (int p = 1; p <= P_MAX; p++) {   /* s 10 = hi 2^64 + lo, up to 132 bits */
        const u128 low = (s & UINT64_MAX) * 10, high = (s >> 64) * 10 + (low >> 64);
        const int shift = bit_length(high) - 64;
        s = round_shift(high, (uint64_t)low, shift);
        e += shift;
        if (s == 0) { s = (u128)1 << 127; e += 1; }  /* rounded up to 2^128 (not reached) */
        POW10[p - P_MIN] = s;
        EXP10[p - P_MIN] = e;
    }
    s = (u128)1 << 127;
    e = -127;
    for (int p = -1; p >= P_MIN; p--) {  /* s 2^64 / 10 = q 2^64 + r' : about 188 bits */
        const u128 q = s / 10;
        const u128 rem = ((s % 10) << 64) / 10;  /* the next 64 bits of the quotient */
        const int shift = bit_length(q) - 64;
        s = round_shift(q, (uint64_t)rem, shift);
        e += shift - 64;
        if (s == 0) { s = (u128)1 << 127; e += 1; }
        POW10[p - P_MIN] = s;
        EXP10[p - P_MIN] = e;
    }
    ready = 1;
}

/* D = round(m 2^e 10^p) when it is certain; returns 0 (undecided) near a half-integer. */
static int scaled(uint64_t m, int e, int p, uint64_t *digits)
{
    const u128 P = POW10[p - P_MIN];
    const u128 a = (u128)m * (uint64_t)P, b = (u128)m * (uint64_t)(P >> 64);
    const u128 mid = (a >> 64) + (uint64_t)b;
    const u128 hi = ((b >> 64) << 64) + mid;        /* m P = hi 2^64 + lo */
    const uint64_t lo = (uint64_t)a;
    const int s = -(e + EXP10[p - P_MIN]), r = s - 64;  /* value = m P / 2^s */
    uint64_t fraction;
    u128 D;
    if (r < 0 || r >= 128) return 0;
    D = hi >> r;
    fraction = r < 64 ? (r ? (uint64_t)(hi << (64 - r)) | (lo >> r) : lo) : (uint64_t)(hi >> (r - 64));
    if ((fraction > UINT64_C(1) << 63 ? fraction - (UINT64_C(1) << 63) : (UINT64_C(1) << 63) - fraction) <= 1u << 12)
        return 0;
    *digits = (uint64_t)D + (fraction >> 63);
    return 1;
}

/* The 8 decimal digits of v < 10^8. */
static void eight_digits(uint32_t v, char *out)
{
    const uint32_t hi = v / 10000, lo = v % 10000;
    memcpy(out, PAIRS + 2 * (hi / 100), 2);
    memcpy(out + 2, PAIRS + 2 * (hi % 100), 2);
    memcpy(out + 4, PAIRS + 2 * (lo / 100), 2);
    memcpy(out + 6, PAIRS + 2 * (lo % 100), 2);
}

/* floor(L log10 2) for |L| <= 1100 (78913 / 2^18 is log10 2 to 2.6e-6); at worst one more for L < 0,
 * which positive() then hands to snprintf. */
static int floor_log10_pow2(int L)
{
    return L >= 0 ? (L * 78913) >> 18 : -((-L * 78913 + (1 << 18) - 1) >> 18);
}

/* x > 0, finite: writes %.17g; returns the length. */
static size_t positive(double x, char *out)
{
    static const uint64_t E16 = UINT64_C(10000000000000000), E17 = UINT64_C(100000000000000000);
    uint64_t bits, m, digits;
    int e, k, n = 17, used = 0;
    char d[17];
    memcpy(&bits, &x, sizeof bits);
    m = bits & ((UINT64_C(1) << 52) - 1);
    e = (int)(bits >> 52);
    if (e) { m |= UINT64_C(1) << 52; e -= 1075; } else { e = -1074; }
    k = floor_log10_pow2(63 - __builtin_clzll(m) + e);  /* floor(log10 x) or one less */
    if (!scaled(m, e, 16 - k, &digits)) return by_snprintf(x, out);
    if (digits >= E17) {
        k += 1;
        if (!scaled(m, e, 16 - k, &digits)) return by_snprintf(x, out);
    }
    if (digits < E16 || digits >= E17) return by_snprintf(x, out);
    d[0] = (char)('0' + digits / E16);
    eight_digits((uint32_t)(digits / 100000000 % 100000000), d + 1);
    eight_digits((uint32_t)(digits % 100000000), d + 9);
    while (n > 1 && d[n - 1] == '0') n--;
    if (k < -4 || k >= 17) {           /* d.ddde+XX */
        out[used++] = d[0];
        if (n > 1) { out[used++] = '.'; memcpy(out + used, d + 1, (size_t)n - 1); used += n - 1; }
        const int a = k < 0 ? -k : k;
        out[used++] = 'e';
        out[used++] = k < 0 ? '-' : '+';
        if (a >= 100) out[used++] = (char)('0' + a / 100);
        out[used++] = (char)('0' + a / 10 % 10);
        out[used++] = (char)('0' + a % 10);
    } else if (k < 0) {                /* 0.000ddd */
        out[used++] = '0';
        out[used++] = '.';
        for (int i = 0; i < -k - 1; i++) out[used++] = '0';
        memcpy(out + used, d, (size_t)n);
        used += n;
    } else {                           /* ddd.ddd or ddd */
        const int whole = k + 1;
        for (int i = 0; i < whole; i++) out[used++] = i < n ? d[i] : '0';
        if (n > whole) { out[used++] = '.'; memcpy(out + used, d + whole, (size_t)(n - whole)); used += n - whole; }
    }
    return (size_t)used;
}

static size_t format_double(double x, char *out)
{
    if (!isfinite(x)) return non_finite(x, out);
    if (x == 0.0) {
        if (signbit(x)) { memcpy(out, "-0", 2); return 2; }
        *out = '0';
        return 1;
    }
    if (!ready) build_table();
    if (x < 0.0) { *out = '-'; return 1 + positive(-x, out + 1); }
    return positive(x, out);
}

#else

static size_t format_double(double x, char *out)
{
    return isfinite(x) ? by_snprintf(x, out) : non_finite(x, out);
}

#endif

/* Builds the table (also done by the first call; call it once before threads share this). */
void text_init(void)
{
#if defined(__SIZEOF_INT128__)
    if (!ready) build_table();
#endif
}

/* TEXT_MAX, for the caller's buffers (python/cosim/engine/kernel.py). */
size_t text_max(void)
{
    return TEXT_MAX;
}

/* One number as text into out (at least TEXT_MAX bytes, not terminated); returns the length. */
size_t text_double(double x, char *out)
{
    return format_double(x, out);
}

/* CSV rows: time[i] then the `columns` values of row i of `data` (row-major), comma-separated,
 * each row ending in '\n'. `out` holds at least rows (columns + 1) (TEXT_MAX + 1) bytes. Returns
 * the bytes written. */
size_t text_csv_rows(const double *time, const double *data, long rows, long columns, char *out)
{
    char *at = out;
    for (long i = 0; i < rows; i++) {
        at += format_double(time[i], at);
        for (long j = 0; j < columns; j++) {
            *at++ = ',';
            at += format_double(data[i * columns + j], at);
        }
        *at++ = '\n';
    }
    return (size_t)(at - out);
}

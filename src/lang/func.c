/* func.c — lang stage (used at render time too): the evaluator of user
 * functions' bytecode (see func.h).  A plain switch loop over an int
 * array with a local stack of doubles; no allocation, no parser. */
#include <math.h>

#include "lang/func.h"

static double math1(int op, double x)
{
    switch (op) {
    case FM_SIN: return sin(x);
    case FM_COS: return cos(x);
    case FM_TAN: return tan(x);
    case FM_ASIN: return asin(x);
    case FM_ACOS: return acos(x);
    case FM_ATAN: return atan(x);
    case FM_SINH: return sinh(x);
    case FM_COSH: return cosh(x);
    case FM_TANH: return tanh(x);
    case FM_ASINH: return asinh(x);
    case FM_ACOSH: return acosh(x);
    case FM_ATANH: return atanh(x);
    case FM_SQRT: return sqrt(x);
    case FM_EXP: return exp(x);
    case FM_LOG: return log10(x);
    case FM_LN: return log(x);
    case FM_ABS: return fabs(x);
    case FM_FLOOR: return floor(x);
    case FM_CEIL: return ceil(x);
    case FM_INT: return trunc(x);
    case FM_DEGREES: return x * (180.0 / M_PI);
    case FM_RADIANS: return x * (M_PI / 180.0);
    default: return x * x; /* FM_SQR */
    }
}

static double math2(int op, double a, double b)
{
    switch (op) {
    case FM_ATAN2: return atan2(a, b);
    case FM_POW: return pow(a, b);
    case FM_MOD: return fmod(a, b);
    default: return trunc(a / b); /* FM_DIV */
    }
}

double func_eval(const PtFunc *f, const double *args)
{
    if (f->unsupported)
        return NAN;
    double st[FUNC_MAX_STACK];
    int sp = 0;
    const int *c = f->code;
    int pc = 0;
    for (;;) {
        switch (c[pc++]) {
        case FOP_CONST: st[sp++] = f->consts[c[pc++]]; break;
        case FOP_ARG: st[sp++] = args[c[pc++]]; break;
        case FOP_ADD: sp--; st[sp - 1] += st[sp]; break;
        case FOP_SUB: sp--; st[sp - 1] -= st[sp]; break;
        case FOP_MUL: sp--; st[sp - 1] *= st[sp]; break;
        case FOP_DIV: sp--; st[sp - 1] /= st[sp]; break;
        case FOP_NEG: st[sp - 1] = -st[sp - 1]; break;
        case FOP_LT: sp--; st[sp - 1] = st[sp - 1] < st[sp]; break;
        case FOP_LE: sp--; st[sp - 1] = st[sp - 1] <= st[sp]; break;
        case FOP_GT: sp--; st[sp - 1] = st[sp - 1] > st[sp]; break;
        case FOP_GE: sp--; st[sp - 1] = st[sp - 1] >= st[sp]; break;
        case FOP_EQ: sp--; st[sp - 1] = st[sp - 1] == st[sp]; break;
        case FOP_NE: sp--; st[sp - 1] = st[sp - 1] != st[sp]; break;
        case FOP_AND: sp--; st[sp - 1] = st[sp - 1] != 0.0 && st[sp] != 0.0; break;
        case FOP_OR: sp--; st[sp - 1] = st[sp - 1] != 0.0 || st[sp] != 0.0; break;
        case FOP_NOT: st[sp - 1] = st[sp - 1] == 0.0; break;
        case FOP_JZ: {
            int to = c[pc++];
            if (st[--sp] == 0.0)
                pc = to;
            break;
        }
        case FOP_JMP: pc = c[pc]; break;
        case FOP_MATH1: st[sp - 1] = math1(c[pc++], st[sp - 1]); break;
        case FOP_MATH2: sp--; st[sp - 1] = math2(c[pc++], st[sp - 1], st[sp]); break;
        case FOP_MINN: case FOP_MAXN: {
            int n = c[pc++];
            int is_min = c[pc - 2] == FOP_MINN;
            double r = st[sp - n];
            for (int i = sp - n + 1; i < sp; i++)
                r = is_min ? fmin(r, st[i]) : fmax(r, st[i]);
            sp -= n;
            st[sp++] = r;
            break;
        }
        case FOP_SELECT3:
            sp -= 2;
            st[sp - 1] = st[sp - 1] < 0 ? st[sp] : st[sp + 1];
            break;
        case FOP_SELECT4: {
            sp -= 3;
            double a = st[sp - 1];
            st[sp - 1] = a < 0 ? st[sp] : a == 0 ? st[sp + 1] : st[sp + 2];
            break;
        }
        case FOP_CALL: {
            const PtFunc *g = f->calls[c[pc++]];
            sp -= g->nparams;
            double r = func_eval(g, st + sp);
            st[sp++] = r;
            break;
        }
        default: /* FOP_RET */
            return st[sp - 1];
        }
    }
}

double func_eval3(const PtFunc *f, double x, double y, double z)
{
    double a[FUNC_MAX_PARAMS] = {x, y, z};
    return func_eval(f, a);
}

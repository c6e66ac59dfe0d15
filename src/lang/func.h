/* func.h — lang stage: user-defined functions (POV-Ray's `function`),
 * compiled once by the parser (funcparse.c) into a compact stack bytecode
 * with resolved argument slots and constants, and evaluated here without
 * the parser: later stages (isosurfaces, function patterns) only need
 * this header.  A PtFunc lives in the scene arena and is immutable, so
 * several threads may evaluate it at once. */
#ifndef PT_LANG_FUNC_H
#define PT_LANG_FUNC_H

#ifdef __cplusplus
extern "C" {
#endif

/* Bytecode operations (one int each, some followed by an operand int). */
enum {
    FOP_CONST,  /* operand: index into consts; push it */
    FOP_ARG,    /* operand: argument slot; push it */
    FOP_ADD, FOP_SUB, FOP_MUL, FOP_DIV, FOP_NEG,
    FOP_LT, FOP_LE, FOP_GT, FOP_GE, FOP_EQ, FOP_NE, FOP_AND, FOP_OR, FOP_NOT,
    FOP_JZ,     /* operand: target; pop, jump if zero */
    FOP_JMP,    /* operand: target */
    FOP_MATH1,  /* operand: FM_* of one argument */
    FOP_MATH2,  /* operand: FM_* of two arguments */
    FOP_MINN, FOP_MAXN, /* operand: count n; pop n, push min/max */
    FOP_SELECT3, FOP_SELECT4,
    FOP_CALL,   /* operand: index into calls; pops its arguments */
    FOP_RET
};

/* Math functions (FOP_MATH1 / FOP_MATH2 operands). */
enum {
    FM_SIN, FM_COS, FM_TAN, FM_ASIN, FM_ACOS, FM_ATAN, FM_SINH, FM_COSH, FM_TANH,
    FM_ASINH, FM_ACOSH, FM_ATANH, FM_SQRT, FM_EXP, FM_LOG, FM_LN, FM_ABS, FM_FLOOR,
    FM_CEIL, FM_INT, FM_DEGREES, FM_RADIANS, FM_SQR,
    FM_ATAN2, FM_POW, FM_MOD, FM_DIV
};

typedef struct PtFunc {
    int nparams;
    const int *code;
    int ncode;
    const double *consts;
    const struct PtFunc *const *calls; /* functions this one calls */
    int max_stack;                     /* deepest evaluation stack needed */
    /* Non-NULL: the function needs something not implemented yet (one of
     * POV-Ray's internal functions, a pattern function); the parser
     * refuses to call it with this text and func_eval gives NaN. */
    const char *unsupported;
} PtFunc;

/* Deepest evaluation stack a function may need (the compiler refuses
 * deeper expressions), including the arguments of calls. */
#define FUNC_MAX_STACK 256
/* Most parameters a function may take. */
#define FUNC_MAX_PARAMS 32

/* Evaluate f with args[0..nparams-1].  Domain errors give NaN or inf as
 * the C library does (no error path at render time). */
double func_eval(const PtFunc *f, const double *args);
/* The same for a function of (x, y, z) (missing parameters are 0). */
double func_eval3(const PtFunc *f, double x, double y, double z);

#ifdef __cplusplus
}
#endif
#endif /* PT_LANG_FUNC_H */

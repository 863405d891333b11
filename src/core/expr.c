/* SPDX-License-Identifier: MIT
 * core/expr.c - thin wrapper over muparser's C API (muParserDLL.h).
 *
 * The language is the one the decks were written in (GNU libmatheval's until 2026): muparser's
 * own functions and constants are cleared and replaced by the libmatheval set below, each
 * computed by the C library function of that name or by its defining formula, so that
 * expressions evaluate to the same double as before (the inverse hyperbolics excepted: the C
 * library's, where libmatheval used log formulas off by up to 7e5 ulp and -inf at -1e8). */
#include "core/expr.h"

#include <math.h>
#include <muParserDLL.h>
#include <string.h>

#include "core/mem.h"

/* mu::ecUNASSIGNABLE_TOKEN: the C++ enum of muParserDef.h, which C cannot include */
enum { MUP_UNASSIGNABLE_TOKEN = 1 };

struct fsi_expr {
    muParserHandle_t mp;
    double *var; /* x, y, z, t: muparser reads the variables through these addresses */
    bool uniform;
};

/* the Heaviside step: 0 for s < 0, 1 from s = 0 on (-0 included), as libmatheval's */
static double f_step(double s)
{
    return s < 0 ? 0.0 : 1.0;
}
static double f_delta(double s)
{
    return s == 0 ? INFINITY : 0.0;
}
static double f_nandelta(double s)
{
    return s == 0 ? NAN : 0.0;
}
static double f_cot(double s)
{
    return 1 / tan(s);
}
static double f_sec(double s)
{
    return 1 / cos(s);
}
static double f_csc(double s)
{
    return 1 / sin(s);
}
static double f_acot(double s)
{
    return atan(1 / s);
}
static double f_asec(double s)
{
    return acos(1 / s);
}
static double f_acsc(double s)
{
    return asin(1 / s);
}
static double f_coth(double s)
{
    return 1 / tanh(s);
}
static double f_sech(double s)
{
    return 1 / cosh(s);
}
static double f_csch(double s)
{
    return 1 / sinh(s);
}
static double f_acoth(double s)
{
    return atanh(1 / s);
}
static double f_asech(double s)
{
    return acosh(1 / s);
}
static double f_acsch(double s)
{
    return asinh(1 / s);
}

static const struct {
    const char *name;
    muFun1_t f;
} funcs[] = {
    {"exp", exp},       {"log", log},       {"sqrt", sqrt},           {"sin", sin},
    {"cos", cos},       {"tan", tan},       {"cot", f_cot},           {"sec", f_sec},
    {"csc", f_csc},     {"asin", asin},     {"acos", acos},           {"atan", atan},
    {"acot", f_acot},   {"asec", f_asec},   {"acsc", f_acsc},         {"sinh", sinh},
    {"cosh", cosh},     {"tanh", tanh},     {"coth", f_coth},         {"sech", f_sech},
    {"csch", f_csch},   {"asinh", asinh},   {"acosh", acosh},         {"atanh", atanh},
    {"acoth", f_acoth}, {"asech", f_asech}, {"acsch", f_acsch},       {"abs", fabs},
    {"step", f_step},   {"delta", f_delta}, {"nandelta", f_nandelta}, {"erf", erf},
};

/* libmatheval's constants (the M_ values of <math.h>, written out: C17 does not define them) */
static const struct {
    const char *name;
    double v;
} consts[] = {
    {"e", 2.7182818284590452354},         {"log2e", 1.4426950408889634074},
    {"log10e", 0.43429448190325182765},   {"ln2", 0.69314718055994530942},
    {"ln10", 2.30258509299404568402},     {"pi", 3.14159265358979323846},
    {"pi_2", 1.57079632679489661923},     {"pi_4", 0.78539816339744830962},
    {"1_pi", 0.31830988618379067154},     {"2_pi", 0.63661977236758134308},
    {"2_sqrtpi", 1.12837916709551257390}, {"sqrt2", 1.41421356237309504880},
    {"sqrt1_2", 0.70710678118654752440},
};

static bool name_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

/* muparser's names cannot start with a digit: 1_pi, 2_pi and 2_sqrtpi are read as values */
static muInt_t digit_consts(const muChar_t *s, muInt_t *pos, muFloat_t *val)
{
    for (size_t k = 0; k < sizeof consts / sizeof consts[0]; k++) {
        const size_t n = strlen(consts[k].name);
        if (consts[k].name[0] <= '9' && strncmp(s, consts[k].name, n) == 0 && !name_char(s[n])) {
            *pos += (muInt_t)n;
            *val = consts[k].v;
            return 1;
        }
    }
    return 0;
}

/* The first '=' that is not part of ==, <=, >= or != (muparser would assign to a variable). */
static const char *assignment(const char *s)
{
    for (const char *c = s; *c; c++) {
        if (*c != '=') {
            continue;
        }
        if (c[1] == '=') {
            c++;
        } else if (c == s || !strchr("<>!", c[-1])) {
            return c;
        }
    }
    return NULL;
}

fsi_err fsi_expr_create(const char *text, fsi_expr **out)
{
    FSI_CHECK(text && out, FSI_ERR_ARG, "NULL argument");
    const char *eq = assignment(text);
    FSI_CHECK(!eq, FSI_ERR_CONFIG,
              "cannot parse expression '%s': '=' at position %d (an expression assigns nothing; "
              "== compares)",
              text, (int)(eq - text));
    fsi_expr *e = fsi_malloc("expr", 1, sizeof(*e));
    FSI_CHECK(e, FSI_ERR_MEM, "cannot allocate expression");
    e->var = fsi_malloc("expr", 4, sizeof(double));
    e->mp = mupCreate(muBASETYPE_FLOAT);
    fsi_err err = FSI_OK;
    FSI_CHECK_GOTO(e->var && e->mp, err, FSI_ERR_MEM, fail, "cannot allocate expression");
    muParserHandle_t mp = e->mp;
    mupClearFun(mp);
    mupClearConst(mp);
    for (size_t k = 0; k < sizeof funcs / sizeof funcs[0]; k++) {
        mupDefineFun1(mp, funcs[k].name, funcs[k].f, 1);
    }
    for (size_t k = 0; k < sizeof consts / sizeof consts[0]; k++) {
        if (consts[k].name[0] > '9') {
            mupDefineConst(mp, consts[k].name, consts[k].v);
        }
    }
    mupAddValIdent(mp, digit_consts);
    static const char *const vars[4] = {"x", "y", "z", "t"};
    for (int k = 0; k < 4; k++) {
        mupDefineVar(mp, vars[k], &e->var[k]);
    }
    FSI_CHECK_GOTO(!mupError(mp), err, FSI_ERR_INTERNAL, fail, "muparser setup: %s",
                   mupGetErrorMsg(mp));
    mupSetExpr(mp, text);
    int nres = 0;
    if (!mupError(mp)) {
        mupEvalMulti(mp, &nres); /* parses; a ',' outside a call gives several results */
    }
    if (mupError(mp)) {
        const int code = mupGetErrorCode(mp);
        const int pos = mupGetErrorPos(mp);
        char tok[300]; /* the DLL returns its strings in one shared buffer: copy at once */
        snprintf(tok, sizeof tok, "%s", mupGetErrorToken(mp));
        const size_t n = strlen(tok);
        bool ident = n > 0 && !(tok[0] >= '0' && tok[0] <= '9');
        for (size_t k = 0; k < n; k++) {
            ident = ident && name_char(tok[k]);
        }
        if (code == MUP_UNASSIGNABLE_TOKEN && ident && pos >= 0 &&
            (size_t)pos + n <= strlen(text)) {
            const char *after = text + pos + n;
            after += strspn(after, " \t");
            if (*after == '(') {
                FSI_CHECK_GOTO(0, err, FSI_ERR_CONFIG, fail,
                               "expression '%s': unknown function '%s' (docs/deck.md lists them)",
                               text, tok);
            }
            FSI_CHECK_GOTO(0, err, FSI_ERR_CONFIG, fail,
                           "expression '%s': unknown variable '%s' (allowed: x, y, z, t)", text,
                           tok);
        }
        FSI_CHECK_GOTO(0, err, FSI_ERR_CONFIG, fail, "cannot parse expression '%s': %s", text,
                       mupGetErrorMsg(mp));
    }
    FSI_CHECK_GOTO(nres == 1, err, FSI_ERR_CONFIG, fail,
                   "cannot parse expression '%s': one value expected, got %d (a ',' outside a "
                   "function's arguments)",
                   text, nres);
    e->uniform = true;
    const int nv = mupGetExprVarNum(mp);
    for (int k = 0; k < nv; k++) {
        const muChar_t *name = NULL;
        muFloat_t *addr = NULL;
        mupGetExprVar(mp, (unsigned)k, &name, &addr);
        if (addr != &e->var[3]) {
            e->uniform = false;
        }
    }
    *out = e;
    return FSI_OK;
fail:
    fsi_expr_destroy(&e);
    return err;
}

void fsi_expr_destroy(fsi_expr **e)
{
    if (!e || !*e) {
        return;
    }
    if ((*e)->mp) {
        mupRelease((*e)->mp);
    }
    fsi_free((*e)->var);
    fsi_free(*e);
    *e = NULL;
}

fsi_real fsi_expr_eval(const fsi_expr *e, fsi_real x, fsi_real y, fsi_real z, fsi_real t)
{
    e->var[0] = x;
    e->var[1] = y;
    e->var[2] = z;
    e->var[3] = t;
    return mupEval(e->mp);
}

bool fsi_expr_is_uniform(const fsi_expr *e)
{
    return e->uniform;
}

/* Gait files: see gait_file.h. */
#define _POSIX_C_SOURCE 200809L

#include "gait_file.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ini.h>

#include "out_file.h"


/* ---------------------------------------------------------------- table */

const char *const gait_sections[] = {
    "gait", "controller", "model", "ground", "start", "sim", NULL
};

#define OFF(member) offsetof(horse_config, member)

/* The parameters are model/config_params.c's table; this file adds the
 * file syntax around it. Room for the `seen` marks of every key. */
#define MAX_PARAMS 512

const gait_param *gait_params(size_t *count)
{
    return horse_params(count);
}

const gait_param *gait_param_find(const char *section, const char *key)
{
    return horse_param_find(section, key);
}

/* ------------------------------------------------------- [state] table */

/* The optional full initial state. Not part of gait_params(): it is no
 * parameter (no default worth listing, never searched), and keeping it out
 * leaves `horse params`, the search's config fingerprint and the tables as
 * they were. Either every key is given or none. */
static const char *const phase_names[] = {
    [PHASE_SWING] = "swing",
    [PHASE_RETRACT] = "retract",
    [PHASE_HOLD] = "hold",
    [PHASE_STANCE] = "stance",
    NULL
};

#define SDBL(key, member, lo, hi, unit, doc) \
    { "state", key, OFF(state.member), GP_DOUBLE, lo, hi, 0, 0, NULL, unit, doc }
#define SINT(key, member, lo, hi, doc) \
    { "state", key, OFF(state.member), GP_INT, lo, hi, 0, 0, NULL, "", doc }
#define SPHASE(key, member, doc) \
    { "state", key, OFF(state.member), GP_ENUM, 0, 0, 0, 0, phase_names, "", doc }
#define BIG 1e6

#define LIMB_Q(nm, L) \
    SDBL("angle_" nm, q[HQ_ANGLE + (L)], -10, 10, "rad", nm " limb angle relative to its trunk segment, + protracted"), \
    SDBL("length_" nm, q[HQ_LENGTH + (L)], 0, 3, "m", nm " leg length")
#define LIMB_U(nm, L) \
    SDBL("angle_rate_" nm, u[HQ_ANGLE + (L)], -1e4, 1e4, "rad/s", nm " limb angle rate"), \
    SDBL("length_rate_" nm, u[HQ_LENGTH + (L)], -1e4, 1e4, "m/s", nm " leg length rate")
#define LIMB_D(nm, L) \
    SPHASE("phase_" nm, ctrl.phase[L], nm " controller phase: swing, retract, hold or stance"), \
    SDBL("t_off_" nm, ctrl.t_off[L], -BIG, BIG, "s", nm " time its stance foot left the ground; < 0 while in it"), \
    SDBL("t_retract_" nm, ctrl.t_retract[L], -BIG, BIG, "s", nm " last retraction start (bookkeeping)"), \
    SINT("n_retract_" nm, ctrl.n_retract[L], 0, 1000000000, nm " retractions so far (bookkeeping)"), \
    SINT("contact_" nm, contact[L], 0, 1, nm " foot in the ground (raw contact)"), \
    SDBL("anchor_x_" nm, anchor_x[L], -BIG, BIG, "m", nm " touchdown point of the foot while in contact")

static const gait_param state_table[] = {
    SDBL("pitch", q[HQ_PITCH], -10, 10, "rad", "body pitch, + nose up"),
    SDBL("x", q[HQ_X], -BIG, BIG, "m", "back pin, forward"),
    SDBL("z", q[HQ_Z], -10, 10, "m", "back pin, up"),
    SDBL("back_angle", q[HQ_BACK], -10, 10, "rad", "rump relative to the body"),
    SDBL("neck_angle", q[HQ_NECK], -10, 10, "rad", "neck/head relative to the body"),
    LIMB_Q("hind1", LIMB_HIND1), LIMB_Q("hind2", LIMB_HIND2),
    LIMB_Q("fore1", LIMB_FORE1), LIMB_Q("fore2", LIMB_FORE2),
    SDBL("pitch_rate", u[HQ_PITCH], -1e4, 1e4, "rad/s", "body pitch rate"),
    SDBL("vx", u[HQ_X], -1e3, 1e3, "m/s", "back pin velocity, forward"),
    SDBL("vz", u[HQ_Z], -1e3, 1e3, "m/s", "back pin velocity, up"),
    SDBL("back_rate", u[HQ_BACK], -1e4, 1e4, "rad/s", "back angle rate"),
    SDBL("neck_rate", u[HQ_NECK], -1e4, 1e4, "rad/s", "neck angle rate"),
    LIMB_U("hind1", LIMB_HIND1), LIMB_U("hind2", LIMB_HIND2),
    LIMB_U("fore1", LIMB_FORE1), LIMB_U("fore2", LIMB_FORE2),
    LIMB_D("hind1", LIMB_HIND1), LIMB_D("hind2", LIMB_HIND2),
    LIMB_D("fore1", LIMB_FORE1), LIMB_D("fore2", LIMB_FORE2),
    SINT("hind1_extended", ctrl.hind1_extended, 0, 1, "hind1 lengthened for landing this swing"),
    SINT("hind1_clock_armed", ctrl.hind1_clock_armed, 0, 1, "the hind1 clock is armed"),
    SDBL("hind1_clock_time", ctrl.hind1_clock_time, -BIG, BIG, "s", "firing time of the hind1 clock"),
    SINT("fore1_clock_armed", ctrl.fore1_clock_armed, 0, 1, "the fore1 clock is armed"),
    SDBL("fore1_clock_time", ctrl.fore1_clock_time, -BIG, BIG, "s", "firing time of the fore1 clock"),
    SINT("hind2_trigger_armed", ctrl.hind2_trigger_armed, 0, 1, "the hind2 feedback trigger is armed"),
    SINT("fore2_trigger_armed", ctrl.fore2_trigger_armed, 0, 1, "the fore2 feedback trigger is armed"),
    SINT("ground_stage", ground_stage, 0, 2, "ground change: 0 pending, 1 waiting for an aerial phase, 2 done"),
};

#define N_STATE (sizeof state_table / sizeof state_table[0])

const gait_param *gait_state_params(size_t *count)
{
    if (count)
        *count = N_STATE;
    return state_table;
}

static const gait_param *state_param_find(const char *key)
{
    for (size_t i = 0; i < N_STATE; i++)
        if (strcmp(state_table[i].key, key) == 0)
            return &state_table[i];
    return NULL;
}

#define KNOWN_SECTIONS "gait, controller, model, ground, start, sim, state"

static int known_section(const char *name)
{
    for (int i = 0; gait_sections[i]; i++)
        if (strcmp(gait_sections[i], name) == 0)
            return 1;
    return strcmp(name, "state") == 0;
}

static double *dfield(const gait_param *p, horse_config *c)
{
    return (double *)((char *)c + p->offset);
}

static int *ifield(const gait_param *p, horse_config *c)
{
    return (int *)((char *)c + p->offset);
}

static double dvalue(const gait_param *p, const horse_config *c)
{
    return horse_param_double(p, c);
}

static int ivalue(const gait_param *p, const horse_config *c)
{
    return horse_param_int(p, c);
}

/* ------------------------------------------------------------ formatting */

/* Shortest %g text (at least 6 digits, so no needless exponents) that
 * strtod reads back to exactly v. */
static void format_double(double v, char *buf, size_t n)
{
    for (int prec = 6; prec <= 17; prec++) {
        snprintf(buf, n, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            return;
    }
}

static size_t enum_count(const gait_param *p)
{
    size_t k = 0;
    while (p->names[k])
        k++;
    return k;
}

void gait_param_format(const gait_param *p, const horse_config *c, char *buf, size_t n)
{
    switch (p->type) {
    case GP_DOUBLE:
        format_double(dvalue(p, c), buf, n);
        break;
    case GP_INT:
        snprintf(buf, n, "%d", ivalue(p, c));
        break;
    case GP_ENUM: {
        int v = ivalue(p, c);
        if (v >= 0 && (size_t)v < enum_count(p))
            snprintf(buf, n, "%s", p->names[v]);
        else
            snprintf(buf, n, "%d", v);   /* not a known name: reads back as an error */
        break;
    }
    }
}

void gait_param_range(const gait_param *p, char *buf, size_t n)
{
    horse_param_range(p, buf, n);
}

/* "(allowed range [0, 20] m/s)" or "(allowed: merson|rk3|...)" */
static void allowed(const gait_param *p, char *buf, size_t n)
{
    char r[160];
    gait_param_range(p, r, sizeof r);
    snprintf(buf, n, p->type == GP_ENUM ? "(allowed: %s)" : "(allowed range %s)", r);
}

/* --------------------------------------------------------------- parsing */

int gait_param_parse(const gait_param *p, horse_config *c, const char *text,
                     char *why, size_t whylen)
{
    char al[200];
    allowed(p, al, sizeof al);

    if (text[0] == '\0') {
        snprintf(why, whylen, "empty value %s", al);
        return GAIT_ERR_NUMBER;
    }

    if (p->type == GP_ENUM) {
        for (size_t k = 0; p->names[k]; k++)
            if (strcmp(p->names[k], text) == 0) {
                *ifield(p, c) = (int)k;
                return GAIT_OK;
            }
        snprintf(why, whylen, "'%s' is not a known name %s", text, al);
        return GAIT_ERR_NUMBER;
    }

    char *end = NULL;
    if (p->type == GP_INT) {
        errno = 0;
        long v = strtol(text, &end, 10);
        if (end == text || *end != '\0' || isspace((unsigned char)text[0])) {
            snprintf(why, whylen, "'%s' is not an integer %s", text, al);
            return GAIT_ERR_NUMBER;
        }
        if (errno == ERANGE || v < (long)p->min || v > (long)p->max) {
            snprintf(why, whylen, "%s is out of range %s", text, al);
            return GAIT_ERR_RANGE;
        }
        *ifield(p, c) = (int)v;
        return GAIT_OK;
    }

    errno = 0;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || isspace((unsigned char)text[0])) {
        snprintf(why, whylen, "'%s' is not a number %s", text, al);
        return GAIT_ERR_NUMBER;
    }
    if (!isfinite(v)) {
        snprintf(why, whylen, "'%s' is not a finite number %s", text, al);
        return GAIT_ERR_NUMBER;
    }
    if (v > p->max || v < p->min || (p->min_open && v == p->min)) {
        snprintf(why, whylen, "%s is out of range %s", text, al);
        return GAIT_ERR_RANGE;
    }
    *dfield(p, c) = v;
    return GAIT_OK;
}

typedef struct parse_ctx {
    const char *path;
    FILE *fp;
    int lineno;                 /* line the reader returned last */
    int err;                    /* first error, GAIT_OK if none */
    int err_line;
    char *msg;
    size_t msglen;
    horse_config *c;
    int seen[MAX_PARAMS];       /* line a key was first given, 0: not yet */
    int state_seen[N_STATE];    /* the same for [state] */
} parse_ctx;

/* Record the first error only: the reader and handler see lines in order. */
static void fail(parse_ctx *x, int code, const char *fmt, ...)
{
    if (x->err != GAIT_OK)
        return;
    x->err = code;
    x->err_line = x->lineno;
    int w = snprintf(x->msg, x->msglen, "%s:%d: ", x->path, x->lineno);
    if (w >= 0 && (size_t)w < x->msglen) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(x->msg + w, x->msglen - (size_t)w, fmt, ap);
        va_end(ap);
    }
}

/* Line reader for inih: counts lines (so the handler knows its line), strips
 * leading blanks (which turns off inih's multi-line continuation values:
 * an indented line is an error, not a silent append), skips a UTF-8 BOM,
 * refuses UTF-16 and checks section names, which inih does not report to the
 * handler. (CRLF line ends need nothing: inih strips the '\r' as blank.) */
static char *read_line(char *str, int num, void *stream)
{
    parse_ctx *x = stream;
    if (!fgets(str, num, x->fp))
        return NULL;
    x->lineno++;

    /* Windows editors may save UTF-16; inih reads bytes, so say what it is. */
    unsigned char b0 = (unsigned char)str[0], b1 = b0 ? (unsigned char)str[1] : 0;
    if (x->lineno == 1 && ((b0 == 0xFF && b1 == 0xFE) || (b0 == 0xFE && b1 == 0xFF))) {
        fail(x, GAIT_ERR_SYNTAX, "the file is UTF-16 (it starts with a UTF-16 byte-order "
                                 "mark); save it as UTF-8 or ASCII");
        return NULL;
    }

    size_t len = strlen(str);
    int too_long = len > 0 && str[len - 1] != '\n' && !feof(x->fp);
    if (too_long) {
        int ch;
        while ((ch = fgetc(x->fp)) != EOF && ch != '\n')
            ;
    }

    char *s = str;
    if (x->lineno == 1 && (unsigned char)s[0] == 0xEF && (unsigned char)s[1] == 0xBB
        && (unsigned char)s[2] == 0xBF)
        s += 3;
    while (*s && isspace((unsigned char)*s))
        s++;
    if (s != str)
        memmove(str, s, strlen(s) + 1);

    if (too_long) {
        if (str[0] == ';' || str[0] == '#')
            return str;                       /* a long comment is harmless */
        fail(x, GAIT_ERR_SYNTAX, "line longer than %d characters", num - 3);
        str[0] = '\0';
        return str;
    }

    if (str[0] == '[') {
        char *close = strchr(str, ']');
        if (close) {
            size_t n = (size_t)(close - str - 1);
            char name[64];
            if (n >= sizeof name)
                n = sizeof name - 1;
            memcpy(name, str + 1, n);
            name[n] = '\0';
            if (!known_section(name))
                fail(x, GAIT_ERR_SECTION, "[%s]: unknown section (known: " KNOWN_SECTIONS ")",
                     name);
        }
    }
    return str;
}

static int on_value(void *user, const char *section, const char *name, const char *value)
{
    parse_ctx *x = user;

    if (section[0] == '\0') {
        fail(x, GAIT_ERR_SECTION, "%s: key outside any section (start with [gait])", name);
        return 0;
    }
    if (!known_section(section))
        return 0;                     /* already reported at its header */

    int in_state = strcmp(section, "state") == 0;
    const gait_param *p = in_state ? state_param_find(name) : gait_param_find(section, name);
    if (!p) {
        fail(x, GAIT_ERR_KEY,
             in_state ? "[%s] %s: unknown key (docs/orbit.md lists the state keys)"
                      : "[%s] %s: unknown key (`horse params` lists them)",
             section, name);
        return 0;
    }
    int *seen = in_state ? &x->state_seen[p - state_table] : &x->seen[p - gait_params(NULL)];
    if (*seen) {
        fail(x, GAIT_ERR_DUPLICATE, "[%s] %s: given twice (first on line %d)", section, name,
             *seen);
        return 0;
    }
    *seen = x->lineno;

    char why[300];
    int rc = gait_param_parse(p, x->c, value, why, sizeof why);
    if (rc != GAIT_OK) {
        fail(x, rc, "[%s] %s: %s", section, name, why);
        return 0;
    }
    return 1;
}

int gait_file_read(const char *path, horse_config *c, char *err, size_t errlen)
{
    horse_default_config(c);
    size_t n_params;
    gait_params(&n_params);
    if (n_params > MAX_PARAMS) {
        snprintf(err, errlen, "%s: the parameter table outgrew MAX_PARAMS (gait_file.c)", path);
        return GAIT_ERR_FILE;
    }

    parse_ctx x;
    memset(&x, 0, sizeof x);
    x.path = path;
    x.msg = err;
    x.msglen = errlen;
    x.c = c;
    if (errlen)
        err[0] = '\0';

    x.fp = fopen(path, "r");
    if (!x.fp) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return GAIT_ERR_FILE;
    }
    out_file_input(path);
    int rc = ini_parse_stream(read_line, &x, on_value, &x);
    int read_error = ferror(x.fp);
    int saved = errno;
    fclose(x.fp);

    if (read_error) {
        snprintf(err, errlen, "%s: cannot read: %s", path, strerror(saved));
        return GAIT_ERR_FILE;
    }
    /* inih's own errors (no '=' on a line, an unclosed '[') reach no handler. */
    if (rc > 0 && (x.err == GAIT_OK || rc < x.err_line)) {
        x.err = GAIT_OK;
        x.lineno = rc;
        fail(&x, GAIT_ERR_SYNTAX, "syntax error: expected [section] or key = value");
    } else if (rc < 0 && x.err == GAIT_OK) {
        snprintf(err, errlen, "%s: cannot parse (inih error %d)", path, rc);
        return GAIT_ERR_FILE;
    }
    if (x.err != GAIT_OK)
        return x.err;

    const gait_param *table = gait_params(NULL);
    for (size_t i = 0; i < n_params; i++) {
        if (table[i].required && !x.seen[i]) {
            char al[200];
            allowed(&table[i], al, sizeof al);
            snprintf(err, errlen, "%s: [%s] %s: required key missing %s", path,
                     table[i].section, table[i].key, al);
            return GAIT_ERR_MISSING;
        }
    }
    /* [state]: all or nothing, so a run never starts from a half-given state. */
    size_t given = 0;
    for (size_t i = 0; i < N_STATE; i++)
        given += x.state_seen[i] != 0;
    if (given > 0) {
        for (size_t i = 0; i < N_STATE; i++) {
            if (!x.state_seen[i]) {
                snprintf(err, errlen,
                         "%s: [state] %s: missing (a [state] section must give every state key)",
                         path, state_table[i].key);
                return GAIT_ERR_MISSING;
            }
        }
        c->state_given = 1;
        c->state.t = 0.0;
    }
    return GAIT_OK;
}

static void trim(char *s)
{
    char *a = s;
    while (*a && isspace((unsigned char)*a))
        a++;
    size_t n = strlen(a);
    while (n > 0 && isspace((unsigned char)a[n - 1]))
        n--;
    memmove(s, a, n);
    s[n] = '\0';
}

int gait_file_set(horse_config *c, const char *assignment, char *err, size_t errlen)
{
    char buf[512];
    if (strlen(assignment) >= sizeof buf) {
        snprintf(err, errlen, "--set: too long");
        return GAIT_ERR_SYNTAX;
    }
    strcpy(buf, assignment);
    char *eq = strchr(buf, '=');
    char *dot = eq ? memchr(buf, '.', (size_t)(eq - buf)) : NULL;
    if (!eq || !dot) {
        snprintf(err, errlen, "--set %s: expected section.key=value", assignment);
        return GAIT_ERR_SYNTAX;
    }
    *eq = '\0';
    *dot = '\0';
    char *section = buf, *key = dot + 1, *value = eq + 1;
    trim(section);
    trim(key);
    trim(value);
    if (!section[0] || !key[0]) {
        snprintf(err, errlen, "--set %s: expected section.key=value", assignment);
        return GAIT_ERR_SYNTAX;
    }
    if (!known_section(section)) {
        snprintf(err, errlen, "--set: [%s]: unknown section (known: " KNOWN_SECTIONS ")",
                 section);
        return GAIT_ERR_SECTION;
    }
    if (strcmp(section, "state") == 0) {
        const gait_param *sp = state_param_find(key);
        if (!sp) {
            snprintf(err, errlen, "--set: [state] %s: unknown key (docs/orbit.md lists them)",
                     key);
            return GAIT_ERR_KEY;
        }
        if (!c->state_given) {
            snprintf(err, errlen,
                     "--set: [state] %s: the gait has no [state] section to change", key);
            return GAIT_ERR_SECTION;
        }
        char why[300];
        int rc = gait_param_parse(sp, c, value, why, sizeof why);
        if (rc != GAIT_OK)
            snprintf(err, errlen, "--set: [state] %s: %s", key, why);
        return rc;
    }
    const gait_param *p = gait_param_find(section, key);
    if (!p) {
        snprintf(err, errlen, "--set: [%s] %s: unknown key (`horse params` lists them)", section,
                 key);
        return GAIT_ERR_KEY;
    }
    char why[300];
    int rc = gait_param_parse(p, c, value, why, sizeof why);
    if (rc != GAIT_OK)
        snprintf(err, errlen, "--set: [%s] %s: %s", section, key, why);
    return rc;
}

/* --------------------------------------------------------------- writing */

static int differs(const gait_param *p, const horse_config *a, const horse_config *b)
{
    if (p->type == GP_DOUBLE)
        return dvalue(p, a) != dvalue(p, b);
    return ivalue(p, a) != ivalue(p, b);
}

static int write_body(FILE *f, const horse_config *c, const char *comment)
{
    horse_config def;
    horse_default_config(&def);

    if (comment && comment[0]) {
        const char *s = comment;
        while (*s) {
            size_t n = strcspn(s, "\n");
            fprintf(f, "; %.*s\n", (int)n, s);
            s += n;
            if (*s == '\n')
                s++;
        }
        fputc('\n', f);
    }
    for (int k = 0; gait_sections[k]; k++) {
        int header = 0;
        size_t n_params;
        const gait_param *table = gait_params(&n_params);
        for (size_t i = 0; i < n_params; i++) {
            const gait_param *p = &table[i];
            if (strcmp(p->section, gait_sections[k]) != 0)
                continue;
            if (!p->required && !differs(p, c, &def))
                continue;
            if (!header) {
                fprintf(f, "%s[%s]\n", k ? "\n" : "", p->section);
                header = 1;
            }
            char v[64];
            gait_param_format(p, c, v, sizeof v);
            if (p->unit[0])
                fprintf(f, "%s = %s ; %s\n", p->key, v, p->unit);
            else
                fprintf(f, "%s = %s\n", p->key, v);
        }
    }
    if (c->state_given) {
        fprintf(f, "\n[state]\n");
        for (size_t i = 0; i < N_STATE; i++) {
            const gait_param *p = &state_table[i];
            char v[64];
            gait_param_format(p, c, v, sizeof v);
            if (p->unit[0])
                fprintf(f, "%s = %s ; %s\n", p->key, v, p->unit);
            else
                fprintf(f, "%s = %s\n", p->key, v);
        }
    }
    return ferror(f) ? -1 : 0;
}

int gait_file_write(const char *path, const horse_config *c, const char *comment, char *err,
                    size_t errlen)
{
    out_file o;
    if (out_file_open(&o, NULL, path, err, errlen) != 0)
        return GAIT_ERR_WRITE;
    write_body(o.f, c, comment);
    if (out_file_commit(&o, err, errlen) != 0)
        return GAIT_ERR_WRITE;
    return GAIT_OK;
}

/* --------------------------------------------------------------- listing */

void gait_params_print(FILE *f, int markdown)
{
    horse_config def;
    horse_default_config(&def);

    if (markdown) {
        fprintf(f, "| key | default | unit | allowed | description |\n");
        fprintf(f, "| --- | --- | --- | --- | --- |\n");
    } else {
        fprintf(f, "%-42s %-12s %-10s %-26s %s\n", "KEY", "DEFAULT", "UNIT", "ALLOWED",
                "DESCRIPTION");
    }
    size_t n_params;
    const gait_param *table = gait_params(&n_params);
    for (size_t i = 0; i < n_params; i++) {
        const gait_param *p = &table[i];
        char key[96], v[64], r[160];
        snprintf(key, sizeof key, "%s.%s", p->section, p->key);
        if (p->required)
            snprintf(v, sizeof v, "required");
        else
            gait_param_format(p, &def, v, sizeof v);
        if (p->type == GP_DOUBLE) {
            /* range without the unit: the unit has its own column */
            char lo[32], hi[32];
            snprintf(lo, sizeof lo, "%.7g", p->min);
            snprintf(hi, sizeof hi, "%.7g", p->max);
            snprintf(r, sizeof r, "%s%s, %s]", p->min_open ? "(" : "[", lo, hi);
        } else {
            gait_param_range(p, r, sizeof r);
        }
        if (markdown) {
            /* '|' separates the names of a choice but also the table's cells */
            char esc[320];
            size_t k = 0;
            for (const char *s = r; *s && k + 3 < sizeof esc; s++) {
                if (*s == '|')
                    esc[k++] = '\\';
                esc[k++] = *s;
            }
            esc[k] = '\0';
            fprintf(f, "| `%s` | %s | %s | %s | %s |\n", key, v, p->unit[0] ? p->unit : "-",
                    esc, p->doc);
        } else {
            fprintf(f, "%-42s %-12s %-10s %-26s %s\n", key, v, p->unit[0] ? p->unit : "-", r,
                    p->doc);
        }
    }
}

/* `horse gait`: a gait at any speed of a family's stable range, from its continuation
 * branch (docs/orbit.md, "A gait at any speed"): the six per-speed unknowns of the
 * family at U, and a start state on the cycle, interpolated between the two branch
 * points around U and carried to the section by one pass of the stride map. Only
 * between two neighbouring branch points whose multipliers are verified and below 1
 * (make continuation-verify); elsewhere a refusal that names the stable ranges. */
#define _POSIX_C_SOURCE 200809L

#include <glob.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "branch_file.h"
#include "cli.h"
#include "commands.h"
#include "continuation.h"
#include "csv_read.h"
#include "family.h"
#include "gait_file.h"
#include "horse.h"
#include "interrupt.h"
#include "options.h"
#include "stride_map.h"

typedef struct gait_args {
    const char *out, *table, *branch, *verified, *family;
    double speed;
    int unverified, help;
} gait_args;

#define ARG(field) offsetof(gait_args, field)
#define DEFAULT_TABLE "experiments/gaits"
#define DEFAULT_BRANCH "experiments/continuation/gallop-branch.csv"
#define DEFAULT_VERIFIED "experiments/continuation/gallop-branch-verified.csv"
#define SOFT_TABLE "experiments/gaits/soft-neck-family"
#define SOFT_BRANCH "experiments/continuation/soft-neck-branch.csv"
#define SOFT_VERIFIED "experiments/continuation/soft-neck-branch-settled.csv"

static const opt gait_opts[] = {
    { "--speed", OPT_NUMBER, ARG(speed), 0.5, 20, 0, "U", "a speed", "m/s",
      "the nominal speed, m/s (required)" },
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "G.ini", "a file name", NULL,
      "the gait file to write (required)" },
    { "--family", OPT_STRING, ARG(family), 0, 0, 0, "NAME", "paper or soft-neck", NULL,
      "a committed family: paper (the default: the paper-valued\n"
      "table, its branch and verification) or soft-neck (the\n"
      "soft-neck table at every 0.1 m/s,\n" SOFT_TABLE ",\n"
      "its branch and settled points); not with --table,\n"
      "--branch or --verified" },
    { "--table", OPT_STRING, ARG(table), 0, 0, 0, "DIR", "a folder", NULL,
      "the family: DIR/gallop-*.ini (default " DEFAULT_TABLE ")" },
    { "--branch", OPT_STRING, ARG(branch), 0, 0, 0, "B.csv", "a file name", NULL,
      "its branch (default " DEFAULT_BRANCH ");\n"
      "none: the unknowns at U alone, no [state], for any U\n"
      "between the family's first and last speeds, stable or\n"
      "not (a candidate to check or refine:\n"
      "experiments/scripts/family_chain.sh)" },
    { "--verified", OPT_STRING, ARG(verified), 0, 0, 0, "V.csv", "a file name", NULL,
      "its checked multipliers (default\n" DEFAULT_VERIFIED ";\n"
      "or a settled file, make continuation-settle's form)" },
    { "--unverified", OPT_FLAG, ARG(unverified), 0, 0, 0, NULL, NULL, NULL,
      "between any two branch points, stable or not (for a study\n"
      "of the cycle there, e.g. horse orbit --follow; the file\n"
      "says so)" },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, "this text" },
};

static const opt_command gait_command = {
    "gait",
    "usage: horse gait --speed U --out G.ini [--family paper|soft-neck]\n"
    "                  [--table DIR] [--branch B.csv|none] [--verified V.csv]\n"
    "                  [--unverified]\n"
    "\n"
    "A gait at speed U from a family of gaits and its period-1 branch\n"
    "(docs/orbit.md). The family is the table's gait files; between two of them\n"
    "the six per-speed unknowns (aerial angles, target velocities) are linear in\n"
    "the nominal speed U, as horse continue has them. The branch (make\n"
    "continuation) holds the family's cycle at points along U; the verified file\n"
    "(make continuation-verify) their multipliers fitted to simulated strides. U\n"
    "must lie between two neighbouring branch points that are both verified and\n"
    "stable (both simulated estimates below 1); the command names the ranges\n"
    "where that holds otherwise. G.ini gets the family's fixed parameters, the\n"
    "unknowns at U and a [state] section: the two points' section states\n"
    "interpolated in U and run once through the stride at U, so a run from G.ini\n"
    "starts near the cycle. Takes seconds (a 20 s run of the first member places\n"
    "the section).\n"
    "\n",
    "\n"
    "exit status: 0 written, 1 a failure, 2 bad input or U outside the stable\n"
    "ranges.\n",
    NULL, NULL,
    gait_opts, sizeof gait_opts / sizeof gait_opts[0],
    0, 0, "argument", 0, 0, 0,
};

void usage_gait(FILE *f)
{
    opt_usage(&gait_command, f);
}

/* The verified file's verdict per branch point: 1 verified and stable, 0 not. Two forms:
 * horse continue --verify's (point, agree and the two simulated estimates) and
 * experiments/scripts/settle_scan.sh's (item point-K and horse scan's verdict, which is
 * stable only when its two estimates agree and lie below 1). */
static int read_stable(const char *path, int n, int *stable)
{
    csv_table t;
    char err[1024];
    if (csv_load(path, &t, err, sizeof err)) {
        fprintf(stderr, "horse gait: --verified: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    for (int k = 0; k < n; k++)
        stable[k] = 0;
    int settled = csv_column(&t, "item") >= 0 && csv_column(&t, "verdict") >= 0;
    for (int i = 0; i < t.n_rows; i++) {
        if (settled) {
            const char *item = csv_text(&t, i, "item"), *verdict = csv_text(&t, i, "verdict");
            int k = -1, used = 0;
            if (strncmp(item, "u-", 2) == 0)
                continue;                   /* a speed between points: not a point's verdict */
            if (sscanf(item, "point-%d%n", &k, &used) != 1 || item[used] != '\0' || k < 0 ||
                k >= n) {
                fprintf(stderr, "horse gait: --verified: %s, row %d: item '%s' is neither "
                                "point-K of the branch's 0..%d nor u-U\n", path, i + 1, item, n - 1);
                csv_free(&t);
                return HORSE_EXIT_BAD_INPUT;
            }
            stable[k] = strcmp(verdict, "stable") == 0;
            continue;
        }
        double k = csv_number(&t, i, "point");
        double a = csv_number(&t, i, "max_modulus_sim_a");
        double b = csv_number(&t, i, "max_modulus_sim_b");
        double agree = csv_number(&t, i, "agree");
        if (!(k >= 0 && k < n && k == floor(k)) || isnan(agree)) {
            fprintf(stderr, "horse gait: --verified: %s, row %d: no point of the branch's "
                            "0..%d, or no agree column\n", path, i + 1, n - 1);
            csv_free(&t);
            return HORSE_EXIT_BAD_INPUT;
        }
        stable[(int)k] = agree == 1 && a < 1 && b < 1;
    }
    csv_free(&t);
    return HORSE_EXIT_OK;
}

/* The ranges of U between neighbouring stable points, for the refusal. */
static void print_ranges(const branch_point *pts, int n, const int *stable)
{
    int any = 0;
    for (int k = 0; k + 1 < n; k++) {
        if (!(stable[k] && stable[k + 1]))
            continue;
        int j = k + 1;
        while (j + 1 < n && stable[j + 1])
            j++;
        fprintf(stderr, "%s %.4f-%.4f", any ? "," : "", pts[k].u, pts[j].u);
        any = 1;
        k = j - 1;
    }
    fprintf(stderr, "%s m/s\n", any ? "" : " none");
}

static int load_table(const char *dir, family *fam)
{
    static char paths[FAMILY_MAX][4096];
    static const char *names[FAMILY_MAX];     /* the family keeps them */
    char pattern[4200];
    snprintf(pattern, sizeof pattern, "%s/gallop-*.ini", dir);
    glob_t g;
    if (glob(pattern, 0, NULL, &g) != 0 || g.gl_pathc < 2) {
        fprintf(stderr, "horse gait: --table %s: no two gait files gallop-*.ini in it\n", dir);
        if (g.gl_pathc)
            globfree(&g);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (g.gl_pathc > FAMILY_MAX) {
        fprintf(stderr, "horse gait: --table %s: %zu gait files, more than a family's %d\n", dir,
                (size_t)g.gl_pathc, FAMILY_MAX);
        globfree(&g);
        return HORSE_EXIT_BAD_INPUT;
    }
    int n = (int)g.gl_pathc;
    for (int i = 0; i < n; i++) {
        snprintf(paths[i], sizeof paths[i], "%s", g.gl_pathv[i]);
        names[i] = paths[i];
    }
    globfree(&g);
    return cli_load_family("gait", names, n, fam);
}

/* --branch none: the family's unknowns at U on the fixed parameters and [start] of the
 * member just below U (the member itself at a member's speed); no [state]. */
static int write_unknowns(const gait_args *a, const family *fam)
{
    double lo = fam->cfg[0].gait.speed, hi = fam->cfg[fam->n - 1].gait.speed;
    if (!(a->speed >= lo - 1e-9 && a->speed <= hi + 1e-9)) {
        fprintf(stderr, "horse gait: --speed %g m/s: the family of %s spans U %.4f-%.4f m/s "
                        "only\n", a->speed, a->table, lo, hi);
        return HORSE_EXIT_BAD_INPUT;
    }
    int j = 0;
    while (j + 1 < fam->n && fam->cfg[j + 1].gait.speed <= a->speed + 1e-9)
        j++;
    int k = j + 1 < fam->n ? j + 1 : j;
    horse_config out = fam->cfg[j];
    out.gait = family_at(fam, a->speed);
    out.state_given = 0;
    char comment[2048], err[1024];
    snprintf(comment, sizeof comment,
             "A gait at U = %g m/s, written by horse gait --branch none from the family of\n"
             "%s (%d gaits): the six unknowns linear in U between\n"
             "%s and\n%s,\n"
             "every other key and the start from the first. Not checked: no branch says\n"
             "whether its cycle is stable.",
             a->speed, a->table, fam->n, fam->path[j], fam->path[k]);
    if (gait_file_write(a->out, &out, comment, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "horse gait: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    printf("%s: U = %g m/s, the unknowns between %s and %s\n", a->out, a->speed, fam->path[j],
           fam->path[k]);
    return HORSE_EXIT_OK;
}

int cmd_gait(int argc, char **argv)
{
    gait_args a;
    memset(&a, 0, sizeof a);
    a.speed = NAN;
    int npos = 0;
    int rc = opt_parse(&gait_command, &a, argc, argv, &npos);
    if (rc)
        return rc;
    if (a.help) {
        usage_gait(stdout);
        return HORSE_EXIT_OK;
    }
    if (a.family) {
        if (a.table || a.branch || a.verified)
            return opt_bad_usage(&gait_command, "%s", "--family names the table, branch and "
                                 "verified file itself: not with --table, --branch or --verified");
        if (strcmp(a.family, "soft-neck") == 0) {
            a.table = SOFT_TABLE;
            a.branch = SOFT_BRANCH;
            a.verified = SOFT_VERIFIED;
        } else if (strcmp(a.family, "paper") != 0) {
            return opt_bad_usage(&gait_command, "--family %s: the families are paper and "
                                 "soft-neck", a.family);
        }
    }
    if (!a.table)
        a.table = DEFAULT_TABLE;
    if (!a.branch)
        a.branch = DEFAULT_BRANCH;
    if (!a.verified)
        a.verified = DEFAULT_VERIFIED;
    if (isnan(a.speed))
        return opt_bad_usage(&gait_command, "%s", "--speed U is required");
    if (!a.out)
        return opt_bad_usage(&gait_command, "%s", "--out G.ini is required");
    const char *inputs[] = {a.branch, a.verified};
    if (cli_check_output("gait", inputs, 2, NULL, a.out))
        return HORSE_EXIT_BAD_INPUT;

    static family fam;
    rc = load_table(a.table, &fam);
    if (rc)
        return rc;
    char err[1024];
    if (strcmp(a.branch, "none") == 0)
        return write_unknowns(&a, &fam);
    static branch_point pts[BRANCH_FILE_MAX_POINTS];
    static int stable[BRANCH_FILE_MAX_POINTS];
    int n = 0;
    if ((rc = branch_file_read(a.branch, 2, pts, &n, err, sizeof err)) != HORSE_EXIT_OK) {
        fprintf(stderr, "horse gait: --branch: %s\n", err);
        return rc;
    }
    for (int k = 1; k < n; k++)
        if (!(pts[k].u > pts[k - 1].u)) {
            fprintf(stderr, "horse gait: %s turns back in U at point %d: no gait is "
                            "interpolated on it\n", a.branch, k);
            return HORSE_EXIT_BAD_INPUT;
        }
    /* --unverified takes any interval: the verified file is not read (it may be another
     * branch's). */
    if (!a.unverified && (rc = read_stable(a.verified, n, stable)) != HORSE_EXIT_OK)
        return rc;
    int k = -1;
    for (int j = 0; j + 1 < n; j++)
        if (pts[j].u <= a.speed && a.speed <= pts[j + 1].u &&
            (a.unverified || (stable[j] && stable[j + 1])))
            k = j;
    if (k < 0 && a.unverified) {
        fprintf(stderr, "horse gait: --speed %g m/s: the branch %s covers U %.4f-%.4f m/s only\n",
                a.speed, a.branch, pts[0].u, pts[n - 1].u);
        return HORSE_EXIT_BAD_INPUT;
    }
    if (k < 0) {
        fprintf(stderr, "horse gait: --speed %g m/s: the family of %s is verified stable "
                        "only for U in", a.speed, a.table);
        print_ranges(pts, n, stable);
        return HORSE_EXIT_BAD_INPUT;
    }
    int checked = stable[k] && stable[k + 1];

    /* The section state and period at U, between points k and k + 1. */
    double w = (a.speed - pts[k].u) / (pts[k + 1].u - pts[k].u);
    double x0[CONT_SECTION_DIM];
    for (int i = 0; i < CONT_SECTION_DIM; i++)
        x0[i] = pts[k].x0[i] + w * (pts[k + 1].x0[i] - pts[k].x0[i]);
    double period = pts[k].period + w * (pts[k + 1].period - pts[k].period);

    /* The branch's section and templates (point 0's member's reference pass), then one
     * pass at U from x0: the discrete state on the section. */
    static cont_run b;
    cont_settings set = cont_default_settings();     /* the committed branch's */
    if ((rc = cont_open(&b, &fam, &set)) != HORSE_EXIT_OK) {
        fprintf(stderr, "horse gait: %s\n", b.err);
        return rc;
    }
    interrupt_install();
    rc = cont_first_point(&b, pts[0].u, NULL);
    if (rc == HORSE_EXIT_OK)
        rc = cont_remap(&b, x0, a.speed, period);
    if (rc != HORSE_EXIT_OK) {
        fprintf(stderr, "horse gait: %s\n", b.err);
        cont_close(&b);
        return rc;
    }
    horse_state s;
    int l = stride_map_start_state(&b.ctx.map, x0, &s);
    if (l >= 0) {
        fprintf(stderr, "horse gait: the %s foot is in its lift-off debounce on the section: "
                        "no start can be written\n", control_limb_name(l));
        cont_close(&b);
        return HORSE_EXIT_FAILURE;
    }
    horse_config out = fam.cfg[0];
    out.gait = family_at(&fam, a.speed);
    out.state_given = 1;
    out.state = s;
    char comment[2048];
    snprintf(comment, sizeof comment,
             "A gait at U = %g m/s, written by horse gait from the family of %s (%d gaits;\n"
             "the six unknowns linear in U) and its branch %s: [state] is the section\n"
             "state interpolated between points %d (U %.4f) and %d (U %.4f), at t = 0.\n"
             "%s %s.",
             a.speed, a.table, fam.n, a.branch, k, pts[k].u, k + 1, pts[k + 1].u,
             checked ? "Both points are verified stable by" : "NOT both verified stable (written "
                                                             "with --unverified) by",
             a.verified);
    rc = gait_file_write(a.out, &out, comment, err, sizeof err) == GAIT_OK ? HORSE_EXIT_OK
                                                                          : HORSE_EXIT_FAILURE;
    if (rc)
        fprintf(stderr, "horse gait: %s\n", err);
    else
        printf("%s: U = %g m/s, between branch points %d and %d (U %.4f and %.4f m/s)\n", a.out,
               a.speed, k, k + 1, pts[k].u, pts[k + 1].u);
    cont_close(&b);
    return rc;
}

/* `horse table`: the tables of the reproduction, as CSV and LaTeX, from the
 * rows `horse sweep`, `horse cut` and `horse phases` wrote for each gait,
 * and from the gait files themselves. Runs no simulation. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "csv_read.h"
#include "gait_file.h"
#include "options.h"
#include "out_file.h"
#include "reference.h"

#define DEG (180.0 / 3.14159265358979323846)
#define MAX_GAITS 64


typedef struct table_args {
    const char *gaits[MAX_GAITS];
    int n_gaits;
    const char *data, *out;
    const char *results;        /* --robustness: the regression reference, or NULL */
    int help;
} table_args;

#define ARG(field) offsetof(table_args, field)

/* The synopsis describes every option, so none is listed on its own. */
static const opt table_opts[] = {
    { "--data", OPT_STRING, ARG(data), 0, 0, 0, "DIR", "a directory", NULL, NULL },
    { "--out", OPT_STRING, ARG(out), 0, 0, 0, "DIR", "a directory", NULL, NULL },
    { "--robustness", OPT_STRING, ARG(results), 0, 0, 0, "RESULTS.csv",
      "the regression reference (results.csv)", NULL, NULL },
    { "--help", OPT_HELP, ARG(help), 0, 0, 0, NULL, NULL, NULL, NULL },
};

static const opt_command table_command = {
    "table",
    "usage: horse table GAIT.ini... --data DIR --out DIR [--robustness RESULTS.csv]\n"
    "\n"
    "Collects, for each gait file STEM.ini in the order given, DIR/sweep/STEM.csv\n"
    "(horse sweep), DIR/cut/STEM.csv (horse cut) and DIR/phases/STEM/onsets.csv\n"
    "(horse phases); a missing file is an error. Writes into the --out directory,\n"
    "each as CSV and as a LaTeX table (booktabs) of the same name:\n"
    "  gaits.csv            every gait's sweep row with its cut and onset columns\n"
    "                       (the data of Figs. 8 and 9)\n"
    "  table_cost           Tables 1 and 2 of the paper beside ours: contact time,\n"
    "                       cost of transport with Table 1's C_o, the horse\n"
    "                       reference, the C_o that matches it, Table 2's measured\n"
    "                       C_o +- s.e.m. at the neighbouring speeds\n"
    "  table_mechanics      stride frequency, relative stride length, Froude number,\n"
    "                       leg stiffness (eq. 3), penetration, largest cut survived\n"
    "  table_ground         what the paper's ground hides: peak vertical force per\n"
    "                       foot (body weights), friction coefficient needed\n"
    "  table_onsets         retraction onsets against the horse's\n"
    "  table_params         the paper's parameters beside ours\n"
    "  table_gaits          the six searched unknowns of each gait\n"
    "With --robustness, also (the robustness map):\n"
    "  table_robustness     the largest stiffness cut, forward and backward push and\n"
    "                       step down survived (DIR/{cut,push,pull,step}/STEM.csv,\n"
    "                       horse cut --disturbance), and the largest Floquet\n"
    "                       modulus, floquet_max_abs of RESULTS.csv (the regression\n"
    "                       reference of make reference: horse orbit; empty: none)\n"
    "Each file is written to a temporary file and renamed.\n"
    "\n"
    "exit status: 0 done, 2 bad input (a missing or malformed file), 1 failure.\n",
    "", NULL, NULL,
    table_opts, sizeof table_opts / sizeof table_opts[0],
    ARG(gaits), MAX_GAITS, "gait file", 0, 0, 0,
};

void usage_table(FILE *f)
{
    opt_usage(&table_command, f);
}

static int parse_args(int argc, char **argv, table_args *a)
{
    memset(a, 0, sizeof *a);
    int rc = opt_parse(&table_command, a, argc, argv, &a->n_gaits);
    if (rc)
        return rc;
    if (a->help)
        return HORSE_EXIT_OK;
    if (a->n_gaits == 0)
        return opt_bad_usage(&table_command, "%s", "no gait file given");
    if (!a->data || !a->out)
        return opt_bad_usage(&table_command, "%s", "--data DIR and --out DIR are required");
    return HORSE_EXIT_OK;
}

static const char *const limb_name[LIMB_COUNT] = { "hind1", "hind2", "fore1", "fore2" };

typedef struct gait_data {
    char stem[256];
    horse_config cfg;
    csv_table sweep, cut, onsets;
    csv_table push, pull, step;     /* --robustness only */
} gait_data;

static int load_one(const char *path, csv_table *t, int rows_wanted)
{
    char err[1024];
    if (csv_load(path, t, err, sizeof err) != 0) {
        fprintf(stderr, "horse table: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    out_file_input(path);
    if (t->n_rows < rows_wanted) {
        fprintf(stderr, "horse table: %s: %d rows, %d wanted\n", path, t->n_rows, rows_wanted);
        return HORSE_EXIT_BAD_INPUT;
    }
    return 0;
}

static int load(const table_args *a, int g, gait_data *d)
{
    char err[1024], path[4096];
    cli_gait_stem(a->gaits[g], d->stem, sizeof d->stem);
    if (gait_file_read(a->gaits[g], &d->cfg, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "horse table: %s\n", err);
        return HORSE_EXIT_BAD_INPUT;
    }
    int rc;
    snprintf(path, sizeof path, "%s/sweep/%s.csv", a->data, d->stem);
    if ((rc = load_one(path, &d->sweep, 1)))
        return rc;
    snprintf(path, sizeof path, "%s/cut/%s.csv", a->data, d->stem);
    if ((rc = load_one(path, &d->cut, 1)))
        return rc;
    snprintf(path, sizeof path, "%s/phases/%s/onsets.csv", a->data, d->stem);
    if ((rc = load_one(path, &d->onsets, 4)))
        return rc;
    if (!a->results)
        return 0;
    const char *kind[3] = { "push", "pull", "step" };
    csv_table *t[3] = { &d->push, &d->pull, &d->step };
    for (int k = 0; k < 3; k++) {
        snprintf(path, sizeof path, "%s/%s/%s.csv", a->data, kind[k], d->stem);
        if ((rc = load_one(path, t[k], 1)))
            return rc;
    }
    return 0;
}

/* ------------------------------------------------------- table writer */

/* A table held as text cells, written both as CSV and as LaTeX. */
#define MAX_COLS 24
typedef struct table {
    const char *name, *caption;
    int n_cols;
    const char *csv_head[MAX_COLS];   /* CSV column names (with units) */
    const char *tex_head[MAX_COLS];   /* LaTeX column heads */
    char cells[MAX_GAITS + 40][MAX_COLS][64];
    int n_rows;
    const char *notes;                /* comment lines for both files */
} table;

static void cell(table *t, int col, const char *fmt, double v)
{
    if (isfinite(v))
        snprintf(t->cells[t->n_rows][col], sizeof t->cells[0][0], fmt, v);
    else
        snprintf(t->cells[t->n_rows][col], sizeof t->cells[0][0], "nan");
}

static void cell_text(table *t, int col, const char *s)
{
    snprintf(t->cells[t->n_rows][col], sizeof t->cells[0][0], "%s", s);
}

/* The column heads: CSV names and LaTeX heads, n of each. */
static void set_heads(table *t, const char *const *csv, const char *const *tex, int n)
{
    t->n_cols = n;
    for (int c = 0; c < n; c++) {
        t->csv_head[c] = csv[c];
        t->tex_head[c] = tex[c];
    }
}

static void tex_escape(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '_' || *s == '%' || *s == '&' || *s == '#' || *s == '$')
            fprintf(f, "\\%c", *s);
        else if (*s == '^')
            fputs("\\textasciicircum{}", f);
        else if (*s == '~')
            fputs("\\textasciitilde{}", f);
        else if (*s == '<' || *s == '>')
            fprintf(f, "$%c$", *s);
        else
            fputc(*s, f);
    }
}

static int write_table(const char *dir, const table *t, int argc, char **argv)
{
    char err[1024], name[300];
    out_file o;
    snprintf(name, sizeof name, "%s.csv", t->name);
    if (out_file_open(&o, dir, name, err, sizeof err) != 0)
        goto fail;
    out_provenance(o.f, argc, argv, t->notes);
    for (int c = 0; c < t->n_cols; c++)
        fprintf(o.f, "%s%s", c ? "," : "", t->csv_head[c]);
    fputc('\n', o.f);
    for (int r = 0; r < t->n_rows; r++)
        for (int c = 0; c < t->n_cols; c++)
            fprintf(o.f, "%s%s", t->cells[r][c], c + 1 < t->n_cols ? "," : "\n");
    if (out_file_commit(&o, err, sizeof err) != 0)
        goto fail;

    snprintf(name, sizeof name, "%s.tex", t->name);
    if (out_file_open(&o, dir, name, err, sizeof err) != 0)
        goto fail;
    fputs("% written by: horse", o.f);
    for (int i = 0; i < argc; i++)
        fprintf(o.f, " %s", argv[i]);
    fputs("\n% needs \\usepackage{booktabs}\n", o.f);
    if (t->notes) {
        for (const char *p = t->notes; *p;) {
            const char *nl = strchr(p, '\n');
            size_t len = nl ? (size_t)(nl - p) : strlen(p);
            fprintf(o.f, "%% %.*s\n", (int)len, p);
            p += len + (nl ? 1 : 0);
        }
    }
    fputs("\\begin{table}[htbp]\n\\centering\n\\small\n\\begin{tabular}{l", o.f);
    for (int c = 1; c < t->n_cols; c++)
        fputc('r', o.f);
    fputs("}\n\\toprule\n", o.f);
    for (int c = 0; c < t->n_cols; c++)
        fprintf(o.f, "%s%s", c ? " & " : "", t->tex_head[c]);
    fputs(" \\\\\n\\midrule\n", o.f);
    for (int r = 0; r < t->n_rows; r++) {
        for (int c = 0; c < t->n_cols; c++) {
            if (c)
                fputs(" & ", o.f);
            const char *s = t->cells[r][c];
            if (strcmp(s, "nan") == 0)
                fputs("--", o.f);
            else
                tex_escape(o.f, s);
        }
        fputs(" \\\\\n", o.f);
    }
    fprintf(o.f, "\\bottomrule\n\\end{tabular}\n\\caption{");
    tex_escape(o.f, t->caption);
    fprintf(o.f, "}\n\\label{tab:%s}\n\\end{table}\n", t->name);
    if (out_file_commit(&o, err, sizeof err) != 0)
        goto fail;
    return 0;
fail:
    fprintf(stderr, "horse table: %s\n", err);
    return HORSE_EXIT_FAILURE;
}

/* ----------------------------------------------------------- the tables */

/* Table 2's band at speed u: the two measured speeds around it (the nearest
 * one outside their range), mean - s.e.m. to mean + s.e.m. of both. */
static void table2_band(double u, double *lo, double *hi, double *interp)
{
    int k = 0;
    while (k < REF_TABLE2_N - 2 && u > ref_table2_speed[k + 1])
        k++;
    int a = k, b = k + 1;
    if (u <= ref_table2_speed[0])
        b = a = 0;
    if (u >= ref_table2_speed[REF_TABLE2_N - 1])
        a = b = REF_TABLE2_N - 1;
    *lo = fmin(ref_table2_co[a] - ref_table2_sem[a], ref_table2_co[b] - ref_table2_sem[b]);
    *hi = fmax(ref_table2_co[a] + ref_table2_sem[a], ref_table2_co[b] + ref_table2_sem[b]);
    if (a == b)
        *interp = ref_table2_co[a];
    else
        *interp = ref_table2_co[a] + (ref_table2_co[b] - ref_table2_co[a]) *
                                         (u - ref_table2_speed[a]) /
                                         (ref_table2_speed[b] - ref_table2_speed[a]);
}

static double table1_exact(double speed)
{
    for (int k = 0; k < REF_TABLE1_N; k++)
        if (fabs(speed - ref_table1_speed[k]) < 1e-9)
            return ref_table1_co[k];
    return NAN;
}

static double sw(const gait_data *d, const char *col)
{
    return csv_number(&d->sweep, 0, col);
}

static int table_cost(const char *dir, const gait_data *d, int n, int argc, char **argv)
{
    static table t;
    memset(&t, 0, sizeof t);
    t.name = "table_cost";
    t.caption = "Cost coefficients. C_o used: the paper's Table 1 (at 5.2, 6.8, 7.4 m/s) and "
                "its interpolation, with our mean contact time t_c giving our cost of "
                "transport C_o/(t_c u). C_o fit: the C_o that makes our cost of transport "
                "equal the horse reference (0.23 J/(N m), Taylor et al. 1982, quoted from "
                "memory). Measured: the paper's Table 2 (Kram & Taylor 1990) +- s.e.m. at "
                "the neighbouring speeds.";
    t.notes = "C_o (J/N): Table 1 and Table 2 of Herr & McMahon 2001 [paper];\n"
              "horse reference cost of transport: 0.53 M^-0.316 ml O2/(kg m) x 20.1 J/ml / g\n"
              "(Taylor et al. 1982) [memory, derived], paper/sources.md;\n"
              "fit_in_band: 1 if C_o fit lies in [min(mean - sem), max(mean + sem)] of the\n"
              "Table 2 speeds around u.";
    const char *ch[] = { "speed_m_s", "mean_speed_m_s", "contact_time_s", "co_paper_table1_j_per_n",
                         "co_used_j_per_n", "cost_of_transport", "horse_cost_of_transport",
                         "co_fit_j_per_n", "co_table2_interp_j_per_n", "table2_band_low_j_per_n",
                         "table2_band_high_j_per_n", "fit_in_band" };
    const char *th[] = { "$U$ (m/s)", "$u$ (m/s)", "$t_c$ (s)", "Table 1", "$C_o$ used",
                         "CoT", "horse CoT", "$C_o$ fit", "Table 2", "band low", "band high",
                         "in band" };
    set_heads(&t, ch, th, 12);
    for (int g = 0; g < n; g++) {
        double u = sw(&d[g], "mean_speed_m_s"), fit = sw(&d[g], "co_match_horse_j_per_n");
        double lo, hi, t2;
        table2_band(u, &lo, &hi, &t2);
        cell(&t, 0, "%.1f", sw(&d[g], "speed_m_s"));
        cell(&t, 1, "%.2f", u);
        cell(&t, 2, "%.3f", sw(&d[g], "contact_time_s"));
        cell(&t, 3, "%.3f", table1_exact(sw(&d[g], "speed_m_s")));
        cell(&t, 4, "%.3f", sw(&d[g], "co_table1_j_per_n"));
        cell(&t, 5, "%.3f", sw(&d[g], "cost_of_transport"));
        cell(&t, 6, "%.3f", sw(&d[g], "horse_cost_of_transport"));
        cell(&t, 7, "%.3f", fit);
        cell(&t, 8, "%.3f", t2);
        cell(&t, 9, "%.3f", lo);
        cell(&t, 10, "%.3f", hi);
        cell_text(&t, 11, isfinite(fit) ? (fit >= lo && fit <= hi ? "1" : "0") : "nan");
        t.n_rows++;
    }
    return write_table(dir, &t, argc, argv);
}

static int table_mechanics(const char *dir, const gait_data *d, int n, int argc, char **argv)
{
    static table t;
    memset(&t, 0, sizeof t);
    t.name = "table_mechanics";
    t.caption = "Mechanics of our gaits over the 20 cycles after 5 s. Paper and animals: "
                "stride frequency about 1/0.447 s = 2.24 Hz, changing < 10 % over the speeds; "
                "s/l0 against Alexander's 2.3 U^0.6; total leg stiffness k_leg = F_max/dl "
                "(eq. 3) 22-40 kN/m for trotting horses of this size; penetration about "
                "0.3 cm; ground-stiffness cuts of 20 % and more survived. Cut: the largest "
                "cut after which a 20-cycle window passes the stability test with every cycle "
                "clean (20%: whether a 20 % cut does); cut, trends: by the trend test alone.";
    t.notes = "references: Herr & McMahon 2001 [paper] (cycle time, k_leg band, penetration,\n"
              "cuts); Alexander 1976 [lit] (s/l0); paper/sources.md";
    const char *ch[] = { "speed_m_s", "mean_speed_m_s", "clean_cycles", "stable",
                         "stride_frequency_hz", "relative_stride_length", "alexander",
                         "froude", "k_leg_kn_per_m", "stance_legs_at_fmax", "k_vert_kn_per_m",
                         "max_penetration_cm", "largest_cut_pct", "survived_20pct",
                         "largest_cut_paper_pct" };
    const char *th[] = { "$U$ (m/s)", "$u$ (m/s)", "clean", "stable", "$f$ (Hz)", "$s/l_0$",
                         "Alexander", "Froude", "$k_{leg}$ (kN/m)", "legs", "$k_{vert}$ (kN/m)",
                         "pen. (cm)", "cut (\\%)", "20\\%", "cut, trends (\\%)" };
    set_heads(&t, ch, th, 15);
    for (int g = 0; g < n; g++) {
        cell(&t, 0, "%.1f", sw(&d[g], "speed_m_s"));
        cell(&t, 1, "%.2f", sw(&d[g], "mean_speed_m_s"));
        cell(&t, 2, "%.0f", sw(&d[g], "clean_cycles"));
        cell(&t, 3, "%.0f", sw(&d[g], "stable"));
        cell(&t, 4, "%.3f", sw(&d[g], "stride_frequency_hz"));
        cell(&t, 5, "%.2f", sw(&d[g], "relative_stride_length"));
        cell(&t, 6, "%.2f", sw(&d[g], "alexander_relative_stride_length"));
        cell(&t, 7, "%.2f", sw(&d[g], "froude"));
        cell(&t, 8, "%.1f", 1e-3 * sw(&d[g], "k_leg_n_per_m"));
        cell(&t, 9, "%.1f", sw(&d[g], "stance_legs_at_fmax"));
        cell(&t, 10, "%.1f", 1e-3 * sw(&d[g], "k_vert_n_per_m"));
        cell(&t, 11, "%.2f", sw(&d[g], "max_penetration_cm"));
        cell(&t, 12, "%.0f", 100.0 * csv_number(&d[g].cut, 0, "largest_cut"));
        cell(&t, 13, "%.0f", csv_number(&d[g].cut, 0, "survived_20pct"));
        cell(&t, 14, "%.0f", 100.0 * csv_number(&d[g].cut, 0, "largest_cut_paper"));
        t.n_rows++;
    }
    return write_table(dir, &t, argc, argv);
}

static int table_ground(const char *dir, const gait_data *d, int n, int argc, char **argv)
{
    static table t;
    memset(&t, 0, sizeof t);
    t.name = "table_ground";
    t.caption = "What the paper's ground hides: the largest vertical force of each foot in a "
                "cycle, in body weights (mean over the cycles), and the largest |Fx|/Fz of "
                "each stance while Fz exceeds 10 % of body weight, the friction coefficient "
                "the no-slip horizontal ground spring supplies (mean over the cycles, and the "
                "largest of all).";
    t.notes = "from horse sweep: peak_fz_L_bw, max_peak_fz_bw, friction_L, max_friction";
    static const char *ch[14], *th[14];
    static char chb[14][40], thb[14][40];
    int c = 0;
    ch[c] = "speed_m_s";
    th[c++] = "$U$ (m/s)";
    for (int i = 0; i < LIMB_COUNT; i++, c++) {
        snprintf(chb[c], sizeof chb[c], "peak_fz_%s_bw", limb_name[i]);
        snprintf(thb[c], sizeof thb[c], "$F_z$ %s", limb_name[i]);
        ch[c] = chb[c];
        th[c] = thb[c];
    }
    ch[c] = "max_peak_fz_bw";
    th[c++] = "max $F_z$";
    for (int i = 0; i < LIMB_COUNT; i++, c++) {
        snprintf(chb[c], sizeof chb[c], "friction_%s", limb_name[i]);
        snprintf(thb[c], sizeof thb[c], "$\\mu$ %s", limb_name[i]);
        ch[c] = chb[c];
        th[c] = thb[c];
    }
    ch[c] = "max_friction";
    th[c++] = "max $\\mu$";
    set_heads(&t, ch, th, c);
    for (int g = 0; g < n; g++) {
        cell(&t, 0, "%.1f", sw(&d[g], "speed_m_s"));
        for (int k = 1; k < c; k++)
            cell(&t, k, "%.2f", sw(&d[g], ch[k]));
        t.n_rows++;
    }
    return write_table(dir, &t, argc, argv);
}

static int table_onsets(const char *dir, const gait_data *d, int n, int argc, char **argv)
{
    static table t;
    memset(&t, 0, sizeof t);
    t.name = "table_onsets";
    t.caption = "Onset of retraction, in percent of the interval of Figs. 2-5: hind1 of the "
                "aerial time, hind2 of hind1 to hind2 footfalls, fore1 of hind1 to fore1, "
                "fore2 of fore1 to fore2. ctrl: the controller starts the retraction; kin: the "
                "limb's angle to vertical peaks. The horse: about 80, 60, 70, 70 %.";
    t.notes = "horse onsets: Herr & McMahon 2001, Figs. 2-5 [paper]; ours: horse phases";
    static const char *ch[10], *th[10];
    static char chb[10][48], thb[10][48];
    ch[0] = "speed_m_s";
    th[0] = "$U$ (m/s)";
    for (int i = 0; i < LIMB_COUNT; i++) {
        snprintf(chb[1 + 2 * i], sizeof chb[0], "onset_%s_pct", limb_name[i]);
        snprintf(thb[1 + 2 * i], sizeof thb[0], "%s ctrl (%.0f)", limb_name[i],
                 ref_onset_percent[i]);
        snprintf(chb[2 + 2 * i], sizeof chb[0], "kinematic_onset_%s_pct", limb_name[i]);
        snprintf(thb[2 + 2 * i], sizeof thb[0], "%s kin", limb_name[i]);
        for (int j = 1; j <= 2; j++) {
            ch[j + 2 * i] = chb[j + 2 * i];
            th[j + 2 * i] = thb[j + 2 * i];
        }
    }
    set_heads(&t, ch, th, 9);
    for (int g = 0; g < n; g++) {
        cell(&t, 0, "%.1f", sw(&d[g], "speed_m_s"));
        for (int i = 0; i < LIMB_COUNT; i++) {
            cell(&t, 1 + 2 * i, "%.0f", csv_number(&d[g].onsets, i, "onset_mean_pct"));
            cell(&t, 2 + 2 * i, "%.0f", csv_number(&d[g].onsets, i, "kinematic_onset_mean_pct"));
        }
        t.n_rows++;
    }
    cell_text(&t, 0, "horse");
    for (int i = 0; i < LIMB_COUNT; i++) {
        cell(&t, 1 + 2 * i, "%.0f", ref_onset_percent[i]);
        cell_text(&t, 2 + 2 * i, "nan");
    }
    t.n_rows++;
    return write_table(dir, &t, argc, argv);
}

static void param_text(const horse_config *c, const char *section, const char *key, char *buf,
                       size_t n)
{
    const gait_param *p = gait_param_find(section, key);
    if (p)
        gait_param_format(p, c, buf, n);
    else
        snprintf(buf, n, "?");
}

static int table_params(const char *dir, const gait_data *d, int n, int argc, char **argv)
{
    static table t;
    memset(&t, 0, sizeof t);
    t.name = "table_params";
    t.caption = "The paper's parameters beside ours (ours: the first gait file; every later "
                "gait holds the same fixed parameters unless table_gaits says otherwise).";
    t.notes = "paper: Herr & McMahon 2001 [paper]; lit: Herr, Huang & McMahon 2002 Table 1 [lit];\n"
              "paper/sources.md";
    const char *ch[] = { "parameter", "unit", "paper", "ours" };
    set_heads(&t, ch, ch, 4);
    struct {
        const char *name, *unit, *paper, *section, *key;
        double scale;
    } rows[] = {
        { "delay fore1 -> hind1 retraction", "s", "0.41", "controller", "delay_fore1_to_hind1", 1 },
        { "delay hind1 -> fore1 retraction", "s", "0.037", "controller", "delay_hind1_to_fore1", 1 },
        { "hind leg stiffness", "kN/m", "7-15 (9.1 lit)", "controller", "k_leg_hind", 1e-3 },
        { "fore leg stiffness", "kN/m", "15-30 (18 lit)", "controller", "k_leg_fore", 1e-3 },
        { "leg rest length", "m", "0.75 (lit)", "controller", "leg_rest_length", 1 },
        { "back stiffness (stance)", "kN m/rad", "1.7", "controller", "k_back", 1e-3 },
        { "neck stiffness (stance)", "kN m/rad", "1.0", "controller", "k_neck", 1e-3 },
        { "G_v hind", "N s", "not given", "controller", "gv_hind", 1 },
        { "G_v fore", "N s", "not given", "controller", "gv_fore", 1 },
        { "aerial PD kp", "N m/rad", "not given", "controller", "swing_kp", 1 },
        { "aerial PD kd", "N m s/rad", "not given", "controller", "swing_kd", 1 },
        { "ground stiffness", "kN/m", "964 (soft 698)", "ground", "k_z", 1e-3 },
        { "ground damping", "N s/m", "not given", "ground", "c_z", 1 },
    };
    char buf[64];
    for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++) {
        cell_text(&t, 0, rows[r].name);
        cell_text(&t, 1, rows[r].unit);
        cell_text(&t, 2, rows[r].paper);
        const gait_param *p = gait_param_find(rows[r].section, rows[r].key);
        if (p && p->type == GP_DOUBLE) {
            double v = *(const double *)((const char *)&d[0].cfg + p->offset) * rows[r].scale;
            cell(&t, 3, "%.4g", v);
        } else {
            param_text(&d[0].cfg, rows[r].section, rows[r].key, buf, sizeof buf);
            cell_text(&t, 3, buf);
        }
        t.n_rows++;
    }
    cell_text(&t, 0, "body mass");
    cell_text(&t, 1, "kg");
    cell_text(&t, 2, "135");
    cell(&t, 3, "%.4g", sw(&d[0], "body_mass_kg"));
    t.n_rows++;
    char integ[24], acc[24];
    param_text(&d[0].cfg, "sim", "integrator", integ, sizeof integ);
    param_text(&d[0].cfg, "sim", "accuracy", acc, sizeof acc);
    snprintf(buf, sizeof buf, "%s; accuracy %s", integ, acc);
    cell_text(&t, 0, "integrator");
    cell_text(&t, 1, "");
    cell_text(&t, 2, "RK4; fixed 0.4 ms");
    cell_text(&t, 3, buf);
    t.n_rows++;
    for (int g = 0; g < n; g++) {
        if (fabs(d[g].cfg.gait.speed - 5.2) > 1e-9)
            continue;
        cell_text(&t, 0, "target velocity hind at 5.2 m/s");
        cell_text(&t, 1, "m/s");
        cell_text(&t, 2, "6.1 (lit)");
        cell(&t, 3, "%.3f", d[g].cfg.gait.v_target_hind);
        t.n_rows++;
        cell_text(&t, 0, "target velocity fore at 5.2 m/s");
        cell_text(&t, 1, "m/s");
        cell_text(&t, 2, "4.3 (lit)");
        cell(&t, 3, "%.3f", d[g].cfg.gait.v_target_fore);
        t.n_rows++;
    }
    return write_table(dir, &t, argc, argv);
}

/* Keys outside [gait] whose value differs from the first gait's. */
static int differing_keys(const horse_config *a, const horse_config *b)
{
    size_t n;
    const gait_param *p = gait_params(&n);
    int diff = 0;
    for (size_t k = 0; k < n; k++) {
        if (strcmp(p[k].section, "gait") == 0)
            continue;
        char x[64], y[64];
        gait_param_format(&p[k], a, x, sizeof x);
        gait_param_format(&p[k], b, y, sizeof y);
        diff += strcmp(x, y) != 0;
    }
    return diff;
}

static int table_gaits(const char *dir, const gait_data *d, int n, int argc, char **argv)
{
    static table t;
    memset(&t, 0, sizeof t);
    t.name = "table_gaits";
    t.caption = "The six unknowns searched at each speed (aerial target angles relative to "
                "the trunk, + protracted; target foot velocities of eq. 2), and how many other "
                "parameters differ from the first gait's (the paper holds them fixed).";
    t.notes = "from the gait files the written-by line names";
    const char *ch[] = { "speed_m_s", "hind1_angle_deg", "hind2_angle_deg", "fore1_angle_deg",
                         "fore2_angle_deg", "v_target_hind_m_s", "v_target_fore_m_s",
                         "other_keys_differing" };
    const char *th[] = { "$U$ (m/s)", "hind1 (deg)", "hind2 (deg)", "fore1 (deg)",
                         "fore2 (deg)", "$V_{hind}$ (m/s)", "$V_{fore}$ (m/s)", "differ" };
    set_heads(&t, ch, th, 8);
    for (int g = 0; g < n; g++) {
        const horse_gait *q = &d[g].cfg.gait;
        cell(&t, 0, "%.1f", q->speed);
        for (int i = 0; i < LIMB_COUNT; i++)
            cell(&t, 1 + i, "%.1f", DEG * q->aerial_angle[i]);
        cell(&t, 5, "%.3f", q->v_target_hind);
        cell(&t, 6, "%.3f", q->v_target_fore);
        cell(&t, 7, "%.0f", (double)differing_keys(&d[0].cfg, &d[g].cfg));
        t.n_rows++;
    }
    return write_table(dir, &t, argc, argv);
}

/* The robustness map: what each gait survives, and how fast it forgets. */
static int table_robustness(const char *dir, const char *results, const gait_data *d, int n,
                            int argc, char **argv)
{
    csv_table ref;
    if (load_one(results, &ref, 1))
        return HORSE_EXIT_BAD_INPUT;
    static table t;
    memset(&t, 0, sizeof t);
    t.name = "table_robustness";
    t.caption = "Robustness of our gaits: the largest disturbance after which a 20-cycle window "
                "starting at most 20 cycles later passes the stability test with every cycle "
                "clean (for the cut also by the trend test alone: trends), each applied at "
                "the first moment after 5 s with every foot in the air: a cut of the ground "
                "stiffness, a "
                "forward or backward push (velocity added to the whole horse; 1 m/s is an "
                "impulse of 135 N s), a step down. |mu|: the largest non-trivial Floquet "
                "multiplier modulus of the gait's period-1 cycle (horse orbit, make reference; "
                "-- where it does not converge; above 1 the gait circles an unstable cycle).";
    t.notes = "sources: horse cut --disturbance stiffness|push|pull|step (DIR/{cut,push,pull,step});\n"
              "floquet_max_abs of the regression reference (tests/reference/results.csv)";
    const char *ch[] = { "speed_m_s", "cut_pct", "cut_paper_pct", "push_m_s", "pull_m_s",
                         "step_cm", "floquet_max_abs" };
    const char *th[] = { "$U$ (m/s)", "cut (\\%)", "trends", "push (m/s)", "pull (m/s)",
                         "step (cm)", "$|\\mu|_{max}$" };
    set_heads(&t, ch, th, 7);
    for (int g = 0; g < n; g++) {
        cell(&t, 0, "%.1f", sw(&d[g], "speed_m_s"));
        cell(&t, 1, "%.0f", 100.0 * csv_number(&d[g].cut, 0, "largest_cut"));
        cell(&t, 2, "%.0f", 100.0 * csv_number(&d[g].cut, 0, "largest_cut_paper"));
        cell(&t, 3, "%.2f", csv_number(&d[g].push, 0, "largest"));
        cell(&t, 4, "%.2f", csv_number(&d[g].pull, 0, "largest"));
        cell(&t, 5, "%.1f", 100.0 * csv_number(&d[g].step, 0, "largest"));
        double mu = NAN;
        for (int r = 0; r < ref.n_rows; r++) {
            const char *name = csv_text(&ref, r, "gait");
            if (name && strcmp(name, d[g].stem) == 0)
                mu = csv_number(&ref, r, "floquet_max_abs");
        }
        cell(&t, 6, "%.3f", mu);
        t.n_rows++;
    }
    csv_free(&ref);
    return write_table(dir, &t, argc, argv);
}

/* gaits.csv: the sweep rows with the cut and onset columns beside them. */
static int write_gaits(const char *dir, const gait_data *d, int n, int argc, char **argv)
{
    static const char *const cut_cols[] = { "baseline_stable", "largest_cut", "first_failed_cut",
                                            "survived_20pct", "recovery_cycles_20pct",
                                            "survived_fig7", "recovery_cycles_fig7",
                                            "baseline_stable_paper", "largest_cut_paper",
                                            "survived_20pct_paper" };
    char err[1024];
    out_file o;
    if (out_file_open(&o, dir, "gaits.csv", err, sizeof err) != 0) {
        fprintf(stderr, "horse table: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    out_provenance(o.f, argc, argv,
                   "one row per gait: the columns of horse sweep (see horse sweep --help), then\n"
                   "cut_* from horse cut, then the retraction onsets of horse phases (% of each\n"
                   "figure's interval: hind1 fig2, hind2 fig3, fore1 fig4, fore2 fig5)");
    const csv_table *s0 = &d[0].sweep;
    for (int c = 0; c < s0->n_cols; c++)
        fprintf(o.f, "%s%s", c ? "," : "", s0->names[c]);
    for (size_t k = 0; k < sizeof cut_cols / sizeof cut_cols[0]; k++)
        fprintf(o.f, ",cut_%s", cut_cols[k]);
    for (int i = 0; i < LIMB_COUNT; i++)
        fprintf(o.f, ",onset_%s_pct,onset_%s_sd_pct,kinematic_onset_%s_pct", limb_name[i],
                limb_name[i], limb_name[i]);
    fputc('\n', o.f);
    for (int g = 0; g < n; g++) {
        for (int c = 0; c < s0->n_cols; c++) {
            const char *v = csv_text(&d[g].sweep, 0, s0->names[c]);
            fprintf(o.f, "%s%s", c ? "," : "", v ? v : "nan");
        }
        for (size_t k = 0; k < sizeof cut_cols / sizeof cut_cols[0]; k++) {
            const char *v = csv_text(&d[g].cut, 0, cut_cols[k]);
            fprintf(o.f, ",%s", v ? v : "nan");
        }
        for (int i = 0; i < LIMB_COUNT; i++) {
            const char *cols[] = { "onset_mean_pct", "onset_sd_pct", "kinematic_onset_mean_pct" };
            for (int j = 0; j < 3; j++) {
                const char *v = csv_text(&d[g].onsets, i, cols[j]);
                fprintf(o.f, ",%s", v ? v : "nan");
            }
        }
        fputc('\n', o.f);
    }
    if (out_file_commit(&o, err, sizeof err) != 0) {
        fprintf(stderr, "horse table: %s\n", err);
        return HORSE_EXIT_FAILURE;
    }
    return 0;
}

int cmd_table(int argc, char **argv)
{
    table_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != HORSE_EXIT_OK || a.help) {
        if (a.help)
            usage_table(stdout);
        return rc;
    }
    gait_data *d = calloc((size_t)a.n_gaits, sizeof *d);
    if (!d) {
        fprintf(stderr, "horse table: out of memory\n");
        return HORSE_EXIT_FAILURE;
    }
    for (int g = 0; g < a.n_gaits && rc == 0; g++)
        rc = load(&a, g, &d[g]);
    char err[1024];
    if (rc == 0 && out_mkdir(a.out, err, sizeof err) != 0) {
        fprintf(stderr, "horse table: %s\n", err);
        rc = HORSE_EXIT_FAILURE;
    }
    if (rc == 0)
        rc = write_gaits(a.out, d, a.n_gaits, argc, argv);
    if (rc == 0)
        rc = table_cost(a.out, d, a.n_gaits, argc, argv);
    if (rc == 0)
        rc = table_mechanics(a.out, d, a.n_gaits, argc, argv);
    if (rc == 0)
        rc = table_ground(a.out, d, a.n_gaits, argc, argv);
    if (rc == 0)
        rc = table_onsets(a.out, d, a.n_gaits, argc, argv);
    if (rc == 0)
        rc = table_params(a.out, d, a.n_gaits, argc, argv);
    if (rc == 0)
        rc = table_gaits(a.out, d, a.n_gaits, argc, argv);
    if (rc == 0 && a.results)
        rc = table_robustness(a.out, a.results, d, a.n_gaits, argc, argv);
    for (int g = 0; g < a.n_gaits; g++) {
        csv_free(&d[g].sweep);
        csv_free(&d[g].cut);
        csv_free(&d[g].onsets);
        csv_free(&d[g].push);
        csv_free(&d[g].pull);
        csv_free(&d[g].step);
    }
    free(d);
    if (rc == 0)
        printf("table: %d gaits -> %s/gaits.csv and table_{cost,mechanics,ground,onsets,params,"
               "gaits}.{csv,tex}\n",
               a.n_gaits, a.out);
    return rc;
}

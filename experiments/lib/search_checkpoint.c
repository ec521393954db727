/* The checkpoint of `horse search` (search_checkpoint.h). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gait_file.h"
#include "out_file.h"
#include "search_checkpoint.h"
#include "strides.h"

#define CKPT_MAGIC "horse-search-checkpoint 1"

void search_ckpt_path(const char *out, char *buf, size_t n)
{
    snprintf(buf, n, "%s.ckpt", out);
}

int search_write_checkpoint(const search *s, const char *path, int done, const double *pop,
                            const eval_result *res, char *err, size_t errlen)
{
    out_file o;
    if (out_file_open(&o, NULL, path, err, errlen) != 0)
        return -1;
    FILE *f = o.f;
    int ng = s->n_genes;
    fprintf(f, "%s\n", CKPT_MAGIC);
    fprintf(f, "seed %llu\n", (unsigned long long)s->seed);
    fprintf(f, "speed %a\n", s->speed);
    fprintf(f, "population %d\n", s->population);
    fprintf(f, "eval_time %a\n", s->eval_time);
    if (s->steady > 0)
        fprintf(f, "steady %a\n", s->steady);
    if (s->touchdown > 0)
        fprintf(f, "touchdown %a\n", s->touchdown);
    if (s->touchdown_over >= 0)
        fprintf(f, "touchdown_over %a\n", s->touchdown_over);
    fprintf(f, "base %016llx\n", (unsigned long long)s->fingerprint);
    fprintf(f, "genes %d\n", ng);
    for (int k = 0; k < ng; k++)
        fprintf(f, "gene %s %a %a\n", s->genes[k].name, s->genes[k].min, s->genes[k].max);
    fprintf(f, "generations_done %d\n", done);
    for (int i = 0; i < s->population; i++) {
        const eval_result *e = &res[i];
        fprintf(f, "candidate %d %a %d %a %a %a", i, e->fitness, e->clean, e->margin, e->t_end,
                e->speed);
        for (int k = 0; k < ng; k++)
            fprintf(f, " %a", pop[(size_t)i * ng + k]);
        fputc('\n', f);
    }
    fprintf(f, "end\n");
    return out_file_commit(&o, err, errlen);
}

static void describe_over(double over, char *buf, size_t n)
{
    if (over >= 0)
        snprintf(buf, n, "--touchdown-over %.17g", over);
    else
        snprintf(buf, n, "no --touchdown-over");
}

static int ckpt_line(FILE *f, char *line, size_t n)
{
    if (!fgets(line, (int)n, f))
        return 0;
    line[strcspn(line, "\n")] = '\0';
    return 1;
}

static int read_double(const char *s, char **end, double *v)
{
    errno = 0;
    *v = strtod(s, end);
    return *end != s && isfinite(*v);
}

/* LINE starts with KEY and a space. */
static int has_key(const char *line, const char *key)
{
    size_t n = strlen(key);
    return strncmp(line, key, n) == 0 && line[n] == ' ';
}

/* "KEY NUMBER" with nothing after the number: 1 and *v set when LINE is one. */
static int number_line(const char *line, const char *key, double *v)
{
    char *end;
    return has_key(line, key) && read_double(line + strlen(key) + 1, &end, v) && *end == '\0';
}

/* An optional line, written only when its option was given: when LINE has KEY,
 * reads its number into *v (above 0, or at least 0 when zero_allowed) and the
 * next line into LINE; otherwise leaves both. 0 when the line is malformed or no
 * line follows. */
static int optional_number_line(FILE *f, char *line, size_t n, const char *key,
                                int zero_allowed, double *v)
{
    if (!has_key(line, key))
        return 1;
    if (!number_line(line, key, v) || !(*v > 0 || (zero_allowed && *v == 0)))
        return 0;
    return ckpt_line(f, line, n);
}

/* Reads the checkpoint and checks it against s. Returns 0 and fills pop,
 * res, *done; 1 (message in err) when it is unreadable or does not match. */
int search_read_checkpoint(const search *s, const char *path, int *done, double *pop,
                           eval_result *res, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, errlen, "cannot read the checkpoint %s: %s", path, strerror(errno));
        return 1;
    }
    char line[8192];
    int ng = s->n_genes;
    unsigned long long seed;
    double speed, eval_time;
    int population, genes;
    unsigned long long fp;
    char mismatch[512] = "";

    if (!ckpt_line(f, line, sizeof line) || strcmp(line, CKPT_MAGIC) != 0)
        goto bad;
    if (!ckpt_line(f, line, sizeof line) || sscanf(line, "seed %llu", &seed) != 1)
        goto bad;
    if (!ckpt_line(f, line, sizeof line) || !number_line(line, "speed", &speed))
        goto bad;
    if (!ckpt_line(f, line, sizeof line) || sscanf(line, "population %d", &population) != 1)
        goto bad;
    if (!ckpt_line(f, line, sizeof line) || !number_line(line, "eval_time", &eval_time))
        goto bad;
    /* Absent lines: the search was made without the option. */
    double steady = 0.0, touchdown = 0.0, touchdown_over = -1.0;
    if (!ckpt_line(f, line, sizeof line) ||
        !optional_number_line(f, line, sizeof line, "steady", 0, &steady) ||
        !optional_number_line(f, line, sizeof line, "touchdown", 0, &touchdown) ||
        !optional_number_line(f, line, sizeof line, "touchdown_over", 1, &touchdown_over))
        goto bad;
    if (sscanf(line, "base %llx", &fp) != 1)
        goto bad;
    if (!ckpt_line(f, line, sizeof line) || sscanf(line, "genes %d", &genes) != 1)
        goto bad;

    if (seed != s->seed)
        snprintf(mismatch, sizeof mismatch, "it was made with --seed %llu, not %llu", seed,
                 (unsigned long long)s->seed);
    else if (speed != s->speed)
        snprintf(mismatch, sizeof mismatch, "it was made with --speed %.17g, not %.17g", speed,
                 s->speed);
    else if (population != s->population)
        snprintf(mismatch, sizeof mismatch, "it was made with --population %d, not %d",
                 population, s->population);
    else if (eval_time != s->eval_time)
        snprintf(mismatch, sizeof mismatch, "it was made with --eval-time %.17g, not %.17g",
                 eval_time, s->eval_time);
    else if (steady != s->steady)
        snprintf(mismatch, sizeof mismatch, "it was made with --steady %.17g, not %.17g",
                 steady, s->steady);
    else if (touchdown != s->touchdown)
        snprintf(mismatch, sizeof mismatch, "it was made with --touchdown %.17g, not %.17g",
                 touchdown, s->touchdown);
    else if (touchdown_over != s->touchdown_over) {
        char was[64], now[64];
        describe_over(touchdown_over, was, sizeof was);
        describe_over(s->touchdown_over, now, sizeof now);
        snprintf(mismatch, sizeof mismatch, "it was made with %s, not %s", was, now);
    }
    else if (fp != s->fingerprint)
        snprintf(mismatch, sizeof mismatch,
                 "it was made with other base parameters (--base file or its contents)");
    else if (genes != ng)
        snprintf(mismatch, sizeof mismatch, "it has %d genes, this command %d", genes, ng);
    if (mismatch[0])
        goto mismatched;

    for (int k = 0; k < ng; k++) {
        char name[128];
        if (!ckpt_line(f, line, sizeof line) || strncmp(line, "gene ", 5) != 0)
            goto bad;
        const char *q = line + 5;
        size_t len = strcspn(q, " ");
        if (len == 0 || len >= sizeof name)
            goto bad;
        memcpy(name, q, len);
        name[len] = '\0';
        char *end;
        double lo, hi;
        if (!read_double(q + len, &end, &lo) || !read_double(end, &end, &hi) || *end)
            goto bad;
        const gene *gn = &s->genes[k];
        if (strcmp(name, gn->name) != 0 || lo != gn->min || hi != gn->max) {
            snprintf(mismatch, sizeof mismatch,
                     "gene %d is %s=%.17g:%.17g there, %s=%.17g:%.17g here", k + 1, name, lo, hi,
                     gn->name, gn->min, gn->max);
            goto mismatched;
        }
    }
    if (!ckpt_line(f, line, sizeof line) || sscanf(line, "generations_done %d", done) != 1 ||
        *done < 1)
        goto bad;
    for (int i = 0; i < s->population; i++) {
        if (!ckpt_line(f, line, sizeof line))
            goto bad;
        int idx, n_used = 0;
        if (sscanf(line, "candidate %d %n", &idx, &n_used) != 1 || idx != i || n_used == 0)
            goto bad;
        char *q = line + n_used, *end;
        eval_result *e = &res[i];
        if (!read_double(q, &end, &e->fitness))
            goto bad;
        errno = 0;
        long c = strtol(end, &q, 10);
        if (q == end || c < 0 || c > STRIDE_MAX)
            goto bad;
        e->clean = (int)c;
        if (!read_double(q, &end, &e->margin) || !read_double(end, &end, &e->t_end) ||
            !read_double(end, &end, &e->speed))
            goto bad;
        for (int k = 0; k < ng; k++)
            if (!read_double(end, &end, &pop[(size_t)i * ng + k]))
                goto bad;
        if (*end)
            goto bad;
    }
    if (!ckpt_line(f, line, sizeof line) || strcmp(line, "end") != 0)
        goto bad;
    fclose(f);
    return 0;

mismatched:
    fclose(f);
    snprintf(err, errlen,
             "the checkpoint %s does not belong to this search: %s.\n"
             "Run the command that made it, or remove the checkpoint to start afresh.",
             path, mismatch);
    return 1;
bad:
    fclose(f);
    snprintf(err, errlen, "%s is not a complete search checkpoint", path);
    return 1;
}

/* FNV-1a over the text of every parameter of the base. */
uint64_t search_config_fingerprint(const horse_config *c)
{
    size_t n;
    const gait_param *t = gait_params(&n);
    uint64_t h = 0xcbf29ce484222325ull;
    for (size_t i = 0; i < n; i++) {
        char buf[256], v[64];
        gait_param_format(&t[i], c, v, sizeof v);
        snprintf(buf, sizeof buf, "%s.%s=%s\n", t[i].section, t[i].key, v);
        for (const char *q = buf; *q; q++) {
            h ^= (unsigned char)*q;
            h *= 0x100000001b3ull;
        }
    }
    return h;
}

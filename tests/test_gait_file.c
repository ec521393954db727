/* Gait files: parsing, every kind of error, --set, writing and re-reading.
 * Exit status 0 when every check passes. */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "gait_file.h"

static char dir[200];         /* TMPDIR/test_gait_file.XXXXXX, made by main */

static const char *tmp_path(const char *name)
{
    static char buf[4][256];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        exit(1);
    }
    fputs(text, f);
    fclose(f);
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return NULL;
    static char buf[65536];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

static const char *GOOD_GAIT =
    "[gait]\n"
    "speed = 5.2\n"
    "hind1_angle = 0.229\n"
    "hind2_angle = 0.520\n"
    "fore1_angle = 0.683\n"
    "fore2_angle = 0.308\n"
    "v_target_hind = 5.456\n"
    "v_target_fore = 4.536\n";

/* Write GOOD_GAIT + extra to a file, parse it, expect code; the message must
 * name the file, the line (if line > 0) and every string in needles. */
static void expect_error(const char *name, const char *extra, int code, int line,
                         const char *needle)
{
    char text[4096];
    snprintf(text, sizeof text, "%s%s", GOOD_GAIT, extra);
    const char *path = tmp_path(name);
    write_text(path, text);

    horse_config c;
    char err[1024] = "";
    int rc = gait_file_read(path, &c, err, sizeof err);
    CHECK(rc == code, "%s: return code %d, expected %d (%s)", name, rc, code, err);
    char where[300];
    if (line > 0)
        snprintf(where, sizeof where, "%s:%d: ", path, line);
    else
        snprintf(where, sizeof where, "%s: ", path);
    CHECK(strncmp(err, where, strlen(where)) == 0, "%s: message '%s' does not start with '%s'",
          name, err, where);
    CHECK(needle == NULL || strstr(err, needle) != NULL, "%s: message '%s' does not name '%s'",
          name, err, needle);
}

static int same_values(const horse_config *a, const horse_config *b, const char **which)
{
    size_t n;
    const gait_param *t = gait_params(&n);
    for (size_t i = 0; i < n; i++) {
        char x[64], y[64];
        gait_param_format(&t[i], a, x, sizeof x);
        gait_param_format(&t[i], b, y, sizeof y);
        if (strcmp(x, y) != 0) {
            *which = t[i].key;
            return 0;
        }
    }
    return 1;
}

static void test_good_file(void)
{
    const char *path = tmp_path("good.ini");
    char text[4096];
    snprintf(text, sizeof text,
             "\xEF\xBB\xBF; a comment\r\n# another\r\n%s"
             "\n[controller]\ngv_hind = 80 ; inline comment\nearly_touchdown_starts_clock = 0\n"
             "[model]\nupper_mass_fore = 7.5\n[ground]\nenabled=1\nchange_time = -1\n"
             "[start]\nvx = -0.5\n[sim]\nintegrator = cpodes\ndrive = hold\naccuracy = 1e-4\n"
             "[gait]\n",
             GOOD_GAIT);
    write_text(path, text);
    horse_config c;
    char err[1024] = "";
    int rc = gait_file_read(path, &c, err, sizeof err);
    CHECK(rc == GAIT_OK, "good file: %d %s", rc, err);
    CHECK(c.gait.speed == 5.2, "speed %g", c.gait.speed);
    CHECK(c.gait.aerial_angle[LIMB_HIND1] == 0.229 && c.gait.aerial_angle[LIMB_HIND2] == 0.520 &&
              c.gait.aerial_angle[LIMB_FORE1] == 0.683 && c.gait.aerial_angle[LIMB_FORE2] == 0.308,
          "aerial angles");
    CHECK(c.gait.v_target_hind == 5.456 && c.gait.v_target_fore == 4.536, "target velocities");
    CHECK(c.control.gv_hind == 80 && c.control.early_touchdown_starts_clock == 0, "controller");
    CHECK(c.body.upper_mass[1] == 7.5, "upper_mass_fore %g", c.body.upper_mass[1]);
    CHECK(c.start.vx == -0.5, "vx");
    CHECK(c.sim.integrator == INTEGRATOR_CPODES && c.sim.drive == DRIVE_HOLD, "enums");
    CHECK(c.sim.accuracy == 1e-4, "accuracy");

    /* Keys not in the file keep their defaults. */
    horse_config d;
    horse_default_config(&d);
    CHECK(c.control.gv_fore == d.control.gv_fore && c.body.gravity == d.body.gravity,
          "defaults kept");
}

static void test_errors(void)
{
    expect_error("section.ini", "[foo]\nx = 1\n", GAIT_ERR_SECTION, 9, "[foo]");
    expect_error("section_empty.ini", "[bar]\n", GAIT_ERR_SECTION, 9, "[bar]");
    expect_error("key.ini", "sped = 4\n", GAIT_ERR_KEY, 9, "sped");
    expect_error("key2.ini", "[model]\nrump_masss = 20\n", GAIT_ERR_KEY, 10, "[model] rump_masss");
    expect_error("dup.ini", "speed = 5\n", GAIT_ERR_DUPLICATE, 9, "[gait] speed");
    expect_error("dup2.ini", "[sim]\naccuracy=1e-3\n[gait]\n[sim]\naccuracy=1e-4\n",
                 GAIT_ERR_DUPLICATE, 13, "accuracy");
    expect_error("abc.ini", "[controller]\ngv_fore = abc\n", GAIT_ERR_NUMBER, 10, "gv_fore");
    expect_error("x.ini", "[controller]\ngv_fore = 1.5x\n", GAIT_ERR_NUMBER, 10, "gv_fore");
    expect_error("empty.ini", "[controller]\ngv_fore =\n", GAIT_ERR_NUMBER, 10, "gv_fore");
    expect_error("nan.ini", "[controller]\ngv_fore = nan\n", GAIT_ERR_NUMBER, 10, "gv_fore");
    expect_error("inf.ini", "[controller]\ngv_fore = inf\n", GAIT_ERR_NUMBER, 10, "gv_fore");
    expect_error("huge.ini", "[controller]\ngv_fore = 1e999\n", GAIT_ERR_NUMBER, 10, "gv_fore");
    expect_error("range.ini", "[controller]\ngv_fore = -1\n", GAIT_ERR_RANGE, 10,
                 "allowed range [0, 100000] N s");
    expect_error("range_open.ini", "[model]\nrump_mass = 0\n", GAIT_ERR_RANGE, 10, "(0, 1000] kg");
    expect_error("range_angle.ini", "[controller]\nback_target = 2\n", GAIT_ERR_RANGE, 10,
                 "back_target");
    expect_error("int.ini", "[ground]\nenabled = 1.5\n", GAIT_ERR_NUMBER, 10, "enabled");
    expect_error("int_range.ini", "[ground]\nenabled = 2\n", GAIT_ERR_RANGE, 10, "enabled");
    expect_error("enum.ini", "[sim]\nintegrator = rk4\n", GAIT_ERR_NUMBER, 10,
                 "merson|rk3|feldberg|cpodes|fixed");
    expect_error("syntax.ini", "[sim]\naccuracy 1e-3\n", GAIT_ERR_SYNTAX, 10, "syntax");
    expect_error("indent.ini", "[sim]\naccuracy = 1e-3\n  1e-4\n", GAIT_ERR_SYNTAX, 11, "syntax");
    expect_error("first_error.ini", "[sim]\naccuracy = bad\n[foo]\n", GAIT_ERR_NUMBER, 10,
                 "accuracy");
    char longline[600];
    memset(longline, '1', sizeof longline);
    memcpy(longline, "[sim]\naccuracy = ", 17);
    longline[sizeof longline - 2] = '\n';
    longline[sizeof longline - 1] = '\0';
    expect_error("long.ini", longline, GAIT_ERR_SYNTAX, 10, "longer");

    /* A key before any section. */
    const char *path = tmp_path("nosection.ini");
    char text[2048];
    snprintf(text, sizeof text, "speed = 5\n%s", GOOD_GAIT);
    write_text(path, text);
    horse_config c;
    char err[1024] = "";
    CHECK(gait_file_read(path, &c, err, sizeof err) == GAIT_ERR_SECTION, "no section: %s", err);
    CHECK(strstr(err, ":1: ") && strstr(err, "speed"), "no section message: %s", err);

    /* Missing required keys: no line, names the key. */
    path = tmp_path("missing.ini");
    write_text(path, "[gait]\nspeed = 5.2\nhind1_angle = 0.229\nhind2_angle = 0.52\n"
                     "fore1_angle = 0.683\nv_target_hind = 5.456\nv_target_fore = 4.536\n");
    int rc = gait_file_read(path, &c, err, sizeof err);
    CHECK(rc == GAIT_ERR_MISSING, "missing key: %d %s", rc, err);
    char want[512];
    snprintf(want, sizeof want, "%s: [gait] fore2_angle: ", path);
    CHECK(strncmp(err, want, strlen(want)) == 0, "missing key message: %s", err);

    path = tmp_path("no_gait.ini");
    write_text(path, "; nothing\n");
    CHECK(gait_file_read(path, &c, err, sizeof err) == GAIT_ERR_MISSING, "empty file: %s", err);

    /* A missing file, a directory. */
    path = tmp_path("does-not-exist.ini");
    rc = gait_file_read(path, &c, err, sizeof err);
    CHECK(rc == GAIT_ERR_FILE, "missing file: %d %s", rc, err);
    CHECK(strstr(err, path) != NULL, "missing file message: %s", err);
    rc = gait_file_read(dir, &c, err, sizeof err);
    CHECK(rc == GAIT_ERR_FILE, "directory: %d %s", rc, err);

    /* The codes are distinct. */
    int codes[] = { GAIT_OK, GAIT_ERR_FILE, GAIT_ERR_SYNTAX, GAIT_ERR_SECTION, GAIT_ERR_KEY,
                    GAIT_ERR_DUPLICATE, GAIT_ERR_MISSING, GAIT_ERR_NUMBER, GAIT_ERR_RANGE,
                    GAIT_ERR_WRITE };
    size_t nc = sizeof codes / sizeof codes[0];
    for (size_t i = 0; i < nc; i++)
        for (size_t j = i + 1; j < nc; j++)
            CHECK(codes[i] != codes[j], "codes %zu and %zu equal", i, j);
}

static void test_set(void)
{
    horse_config c, before;
    horse_default_config(&c);
    char err[1024] = "";
    CHECK(gait_file_set(&c, "gait.speed=6", err, sizeof err) == GAIT_OK, "%s", err);
    CHECK(c.gait.speed == 6, "speed %g", c.gait.speed);
    CHECK(gait_file_set(&c, " controller.gv_hind = 81.5 ", err, sizeof err) == GAIT_OK, "%s", err);
    CHECK(c.control.gv_hind == 81.5, "gv_hind %g", c.control.gv_hind);
    CHECK(gait_file_set(&c, "sim.integrator=rk3", err, sizeof err) == GAIT_OK, "%s", err);
    CHECK(c.sim.integrator == INTEGRATOR_RK3, "integrator %d", c.sim.integrator);
    CHECK(gait_file_set(&c, "model.lower_mass_hind=1.25", err, sizeof err) == GAIT_OK, "%s", err);
    CHECK(c.body.lower_mass[0] == 1.25, "lower_mass_hind");
    CHECK(gait_file_set(&c, "gait.fore2_angle=-0.1", err, sizeof err) == GAIT_OK, "%s", err);
    CHECK(c.gait.aerial_angle[LIMB_FORE2] == -0.1, "fore2_angle");

    struct { const char *s; int code; const char *needle; } bad[] = {
        { "gait.speed", GAIT_ERR_SYNTAX, "section.key=value" },
        { "speed=5", GAIT_ERR_SYNTAX, "section.key=value" },
        { ".speed=5", GAIT_ERR_SYNTAX, "section.key=value" },
        { "foo.speed=5", GAIT_ERR_SECTION, "[foo]" },
        { "gait.sped=5", GAIT_ERR_KEY, "sped" },
        { "gait.speed=abc", GAIT_ERR_NUMBER, "speed" },
        { "gait.speed=5x", GAIT_ERR_NUMBER, "speed" },
        { "gait.speed=", GAIT_ERR_NUMBER, "speed" },
        { "gait.speed=nan", GAIT_ERR_NUMBER, "speed" },
        { "gait.speed=99", GAIT_ERR_RANGE, "m/s" },
        { "sim.integrator=rk4", GAIT_ERR_NUMBER, "merson" },
        { "ground.enabled=yes", GAIT_ERR_NUMBER, "enabled" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        before = c;
        err[0] = '\0';
        int rc = gait_file_set(&c, bad[i].s, err, sizeof err);
        CHECK(rc == bad[i].code, "--set %s: %d, expected %d (%s)", bad[i].s, rc, bad[i].code, err);
        CHECK(strstr(err, bad[i].needle) != NULL, "--set %s: message '%s'", bad[i].s, err);
        CHECK(memcmp(&before, &c, sizeof c) == 0, "--set %s changed the config", bad[i].s);
    }
}

static int count_tmp_files(void)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (strstr(e->d_name, ".tmp."))
            n++;
    if (d)
        closedir(d);
    return n;
}

static void test_write(void)
{
    /* A config with a non-default value in every section. */
    horse_config c, back;
    horse_default_config(&c);
    char err[1024];
    const char *sets[] = {
        "gait.speed=6.8", "gait.hind1_angle=0.1234567890123", "gait.v_target_fore=4.9",
        "controller.back_target=0.3", "controller.early_touchdown_starts_clock=0",
        "model.upper_mass_hind=7.25", "model.gravity=9.80665", "ground.enabled=0",
        "ground.change_time=2.5", "start.vx=6.1", "sim.integrator=fixed", "sim.drive=passive",
    };
    for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++)
        CHECK(gait_file_set(&c, sets[i], err, sizeof err) == GAIT_OK, "%s: %s", sets[i], err);
    c.control.k_leg_hind = 1.0 / 3.0 * 27000.0;   /* not a short decimal */

    const char *path = tmp_path("written.ini");
    int rc = gait_file_write(path, &c, "written by test_gait_file\nsecond comment line", err,
                             sizeof err);
    CHECK(rc == GAIT_OK, "write: %d %s", rc, err);
    CHECK(count_tmp_files() == 0, "temporary file left behind");
    rc = gait_file_read(path, &back, err, sizeof err);
    CHECK(rc == GAIT_OK, "re-read: %d %s", rc, err);
    const char *which = "";
    CHECK(same_values(&c, &back, &which), "round trip differs in %s", which);
    CHECK(back.control.k_leg_hind == c.control.k_leg_hind, "k_leg_hind not exact");

    char *text = read_text(path);
    CHECK(text && strstr(text, "; written by test_gait_file\n; second comment line\n"),
          "comment");
    CHECK(text && strstr(text, "[start]") && strstr(text, "[sim]") && !strstr(text, "gv_fore"),
          "only non-default keys:\n%s", text ? text : "");

    /* Defaults only: just the [gait] section. */
    horse_default_config(&c);
    path = tmp_path("defaults.ini");
    CHECK(gait_file_write(path, &c, NULL, err, sizeof err) == GAIT_OK, "write defaults: %s", err);
    text = read_text(path);
    CHECK(text && strncmp(text, "[gait]\n", 7) == 0 && !strstr(text, "[controller]"),
          "defaults file:\n%s", text ? text : "");
    CHECK(gait_file_read(path, &back, err, sizeof err) == GAIT_OK, "%s", err);
    CHECK(same_values(&c, &back, &which), "defaults round trip differs in %s", which);

    /* Overwrite an existing file; write below a regular file (no directory
     * can be made there, even as root). */
    path = tmp_path("overwritten.ini");
    CHECK(gait_file_write(path, &c, "first", err, sizeof err) == GAIT_OK, "write: %s", err);
    CHECK(gait_file_write(path, &c, "again", err, sizeof err) == GAIT_OK, "overwrite: %s", err);
    text = read_text(path);
    CHECK(text && strstr(text, "; again\n"), "overwritten file:\n%s", text ? text : "");
    /* A file this process has read is an input: never written over. */
    path = tmp_path("defaults.ini");
    rc = gait_file_write(path, &c, "again", err, sizeof err);
    CHECK(rc == GAIT_ERR_WRITE && strstr(err, "input"), "an input overwritten: %d %s", rc, err);
    char below[600];
    snprintf(below, sizeof below, "%s/x.ini", path);
    rc = gait_file_write(below, &c, NULL, err, sizeof err);
    CHECK(rc == GAIT_ERR_WRITE && strstr(err, path), "below a file: %d %s", rc, err);
    CHECK(count_tmp_files() == 0, "temporary file left behind");
}

/* Every field horse_default_config writes is in the table, and every default
 * lies in its allowed range. */
static void test_table(void)
{
    horse_config a, b;
    memset(&a, 0x00, sizeof a);
    memset(&b, 0xFF, sizeof b);
    horse_default_config(&a);
    horse_default_config(&b);
    unsigned char covered[sizeof(horse_config)];
    memset(covered, 0, sizeof covered);

    size_t n;
    const gait_param *t = gait_params(&n);
    for (size_t i = 0; i < n; i++) {
        size_t size = t[i].type == GP_DOUBLE ? sizeof(double) : sizeof(int);
        CHECK(t[i].offset + size <= sizeof(horse_config), "%s out of the struct", t[i].key);
        for (size_t k = 0; k < size && t[i].offset + k < sizeof covered; k++) {
            CHECK(!covered[t[i].offset + k], "%s.%s overlaps another key", t[i].section,
                  t[i].key);
            covered[t[i].offset + k] = 1;
        }
        CHECK(gait_param_find(t[i].section, t[i].key) == &t[i], "%s not unique", t[i].key);

        char v[64], why[300];
        horse_config c = a;
        gait_param_format(&t[i], &a, v, sizeof v);
        int rc = gait_param_parse(&t[i], &c, v, why, sizeof why);
        CHECK(rc == GAIT_OK, "default of %s.%s: %s", t[i].section, t[i].key, why);
    }
    /* The optional [state] section has its own table; its time and flag are
     * set by reading the section, not by keys. */
    size_t ns;
    const gait_param *st = gait_state_params(&ns);
    for (size_t i = 0; i < ns; i++) {
        size_t size = st[i].type == GP_DOUBLE ? sizeof(double) : sizeof(int);
        for (size_t k = 0; k < size && st[i].offset + k < sizeof covered; k++) {
            CHECK(!covered[st[i].offset + k], "state.%s overlaps another key", st[i].key);
            covered[st[i].offset + k] = 1;
        }
    }
    memset(covered + offsetof(horse_config, state_given), 1, sizeof a.state_given);
    memset(covered + offsetof(horse_config, state.t), 1, sizeof a.state.t);
    const unsigned char *pa = (const unsigned char *)&a, *pb = (const unsigned char *)&b;
    size_t missing = 0;
    for (size_t k = 0; k < sizeof a; k++) {
        int written = pa[k] == pb[k];
        if (written && !covered[k])
            missing++;
        CHECK(!(covered[k] && !written), "horse_default_config leaves byte %zu of a key unset",
              k);
    }
    CHECK(missing == 0, "%zu bytes of horse_config set by the defaults have no gait-file key",
          missing);

    for (int s = 0; gait_sections[s]; s++) {
        size_t keys = 0;
        for (size_t i = 0; i < n; i++)
            keys += strcmp(t[i].section, gait_sections[s]) == 0;
        CHECK(keys > 0, "section %s has no keys", gait_sections[s]);
    }

    /* The listings name every key. */
    for (int md = 0; md <= 1; md++) {
        const char *path = tmp_path(md ? "params.md" : "params.txt");
        FILE *f = fopen(path, "w");
        gait_params_print(f, md);
        fclose(f);
        char *text = read_text(path);
        for (size_t i = 0; i < n; i++) {
            char key[128];
            snprintf(key, sizeof key, md ? "`%s.%s`" : "%s.%s ", t[i].section, t[i].key);
            CHECK(text && strstr(text, key), "listing lacks %s", key);
        }
        size_t lines = 0;
        for (char *p = text; p && *p; p++)
            lines += *p == '\n';
        CHECK(lines == n + (md ? 2 : 1), "listing has %zu lines for %zu keys", lines, n);
    }
}

static void test_example(void)
{
    const char *src = getenv("HORSE_SOURCE_DIR");
    if (!src) {
        fprintf(stderr, "HORSE_SOURCE_DIR not set: example gait not checked\n");
        return;
    }
    char path[1024], err[1024];
    snprintf(path, sizeof path, "%s/experiments/gaits/example-5.2.ini", src);
    horse_config c;
    int rc = gait_file_read(path, &c, err, sizeof err);
    CHECK(rc == GAIT_OK, "example: %s", err);
    CHECK(c.gait.speed == 5.2 && c.gait.aerial_angle[LIMB_HIND1] == 0.229 &&
              c.gait.aerial_angle[LIMB_HIND2] == 0.520 &&
              c.gait.aerial_angle[LIMB_FORE1] == 0.683 &&
              c.gait.aerial_angle[LIMB_FORE2] == 0.308 && c.gait.v_target_hind == 5.456 &&
              c.gait.v_target_fore == 4.536,
          "example gait values");
    CHECK(c.control.back_target == 0.25 && c.control.neck_target == 0.197 &&
              c.control.gv_hind == 79.4 && c.control.gv_fore == 600 &&
              c.control.hip_torque_limit == 451,
          "example controller values");
    CHECK(horse_config_check(&c, err, sizeof err) == 0, "example config check: %s", err);
}

/* horse_config_check holds every single-field range of the table, so a C
 * caller of model/horse.h that never reads a gait file is checked too. */
static void test_config_check(void)
{
    char err[512];
    horse_config c;
    horse_default_config(&c);
    CHECK(horse_config_check(&c, err, sizeof err) == 0, "defaults: %s", err);

    c.ground.k_z = -1;
    CHECK(horse_config_check(&c, err, sizeof err) != 0 && strstr(err, "ground.k_z = -1")
              && strstr(err, "(0, 1e+09] N/m"),
          "k_z = -1 accepted or badly named: %s", err);

    size_t n;
    const gait_param *t = gait_params(&n);
    for (size_t i = 0; i < n; i++) {
        horse_default_config(&c);
        char *field = (char *)&c + t[i].offset;
        if (t[i].type == GP_DOUBLE) {
            double bad[] = { NAN, t[i].max * 2 + 1, t[i].min_open ? t[i].min : t[i].min - 1 };
            for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
                memcpy(field, &bad[k], sizeof bad[k]);
                err[0] = '\0';
                CHECK(horse_config_check(&c, err, sizeof err) != 0 && strstr(err, t[i].key),
                      "%s.%s = %g accepted (%s)", t[i].section, t[i].key, bad[k], err);
            }
        } else {
            int bad = t[i].type == GP_INT ? (int)t[i].max + 1 : 1000;
            memcpy(field, &bad, sizeof bad);
            err[0] = '\0';
            CHECK(horse_config_check(&c, err, sizeof err) != 0 && strstr(err, t[i].key),
                  "%s.%s = %d accepted (%s)", t[i].section, t[i].key, bad, err);
        }
    }
}

static void cleanup(void)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char p[512];
    while (d && (e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        unlink(p);
    }
    if (d)
        closedir(d);
    rmdir(dir);
}

/* [state]: all or nothing, written back exactly, --set only when present. */
static void test_state_section(void)
{
    horse_config c, back;
    char err[1024] = "";
    const char *src = tmp_path("nostate.ini");
    write_text(src, GOOD_GAIT);
    CHECK(gait_file_read(src, &c, err, sizeof err) == GAIT_OK, "%s", err);
    CHECK(c.state_given == 0, "no [state] section, yet state_given");
    CHECK(gait_file_set(&c, "state.pitch=0.1", err, sizeof err) == GAIT_ERR_SECTION &&
              strstr(err, "no [state]"),
          "--set state.* without a [state] section: %s", err);

    /* A full state survives write and read bit for bit. */
    c.state_given = 1;
    for (int i = 0; i < HORSE_NQ; i++) {
        c.state.q[i] = 0.1 + i / 30.0;
        c.state.u[i] = -1.0 / (i + 7.0);
    }
    c.state.q[HQ_X] = 12345.678901234567;
    c.state.ctrl.phase[LIMB_FORE1] = PHASE_STANCE;
    c.state.ctrl.fore1_clock_armed = 1;
    c.state.ctrl.fore1_clock_time = 0.0123456789012345;
    c.state.ctrl.n_retract[LIMB_HIND2] = 41;
    c.state.contact[LIMB_FORE1] = 1;
    c.state.anchor_x[LIMB_FORE1] = 12346.1;
    const char *path = tmp_path("state.ini");
    CHECK(gait_file_write(path, &c, "with a state", err, sizeof err) == GAIT_OK, "write: %s", err);
    CHECK(gait_file_read(path, &back, err, sizeof err) == GAIT_OK, "read back: %s", err);
    CHECK(back.state_given == 1, "state_given not set by reading [state]");
    CHECK(memcmp(&back.state.q, &c.state.q, sizeof c.state.q) == 0 &&
              memcmp(&back.state.u, &c.state.u, sizeof c.state.u) == 0,
          "q, u not read back exactly");
    CHECK(back.state.ctrl.phase[LIMB_FORE1] == PHASE_STANCE && back.state.ctrl.fore1_clock_armed &&
              back.state.ctrl.fore1_clock_time == c.state.ctrl.fore1_clock_time &&
              back.state.ctrl.n_retract[LIMB_HIND2] == 41 && back.state.contact[LIMB_FORE1] == 1 &&
              back.state.anchor_x[LIMB_FORE1] == 12346.1,
          "discrete state not read back");
    CHECK(gait_file_set(&back, "state.phase_hind1=hold", err, sizeof err) == GAIT_OK &&
              back.state.ctrl.phase[LIMB_HIND1] == PHASE_HOLD,
          "--set state.phase_hind1: %s", err);
    CHECK(gait_file_set(&back, "state.phase_hind1=flying", err, sizeof err) == GAIT_ERR_NUMBER,
          "bad phase name accepted");

    /* A partial section is refused, naming a missing key. */
    char *text = read_text(path);     /* a static buffer */
    char *line = text ? strstr(text, "\nvz = ") : NULL;
    CHECK(line != NULL, "written file lacks vz");
    if (line) {
        char *end = strchr(line + 1, '\n');
        memmove(line, end, strlen(end) + 1);
        const char *partial = tmp_path("partial.ini");
        write_text(partial, text);
        int rc = gait_file_read(partial, &back, err, sizeof err);
        CHECK(rc == GAIT_ERR_MISSING && strstr(err, "[state] vz"), "partial [state]: %d %s", rc,
              err);
    }
}

int main(void)
{
    const char *tmp = getenv("TMPDIR");
    if (!tmp || !*tmp || strlen(tmp) > sizeof dir - 30)
        tmp = "/tmp";
    snprintf(dir, sizeof dir, "%s/test_gait_file.XXXXXX", tmp);
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    test_good_file();
    test_errors();
    test_set();
    test_write();
    test_table();
    test_state_section();
    test_example();
    test_config_check();
    cleanup();
    return check_summary();
}

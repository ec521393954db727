/* The horse as a stick figure (experiments/lib/stick_figure.h).
 *
 * Frames: the body segment's origin is the back pin (body_x, body_z); the
 * body is rotated by pitch, the rump by pitch + back_angle, the neck/head by
 * pitch + neck_angle (all + nose up, counter-clockwise with x forward and z
 * up). Hip pins are on the rump, shoulder and neck pins on the body
 * (model/horse.h). Feet come from the sample itself. */
#include "stick_figure.h"

#include <math.h>

/* The neck as drawn: a 0.57 m rod 45 deg up from the neck pin (docs/model.md,
 * "neck/head"); the head runs from its end to the nose. */
#define NECK_ROD 0.57
#define NECK_ELEVATION (3.14159265358979323846 / 4.0)
#define PI 3.14159265358979323846

typedef struct pt {
    double x, z;
} pt;

static pt rot(double th, double x, double z, pt origin)
{
    pt p = { origin.x + x * cos(th) - z * sin(th), origin.z + x * sin(th) + z * cos(th) };
    return p;
}

typedef struct frame_geom {
    pt pin, hip, shoulder, neck, poll, nose;
    pt rump[4], body[4];
    pt foot[LIMB_COUNT];
} frame_geom;

static void geometry(const horse_body_params *b, const horse_sample *s, frame_geom *g)
{
    pt o = { s->body_x, s->body_z };
    double tb = s->pitch, tr = s->pitch + s->back_angle, th = s->pitch + s->neck_angle;
    double h = 0.5 * b->trunk_depth;
    g->pin = o;
    g->hip = rot(tr, b->hip_x, b->hip_z, o);
    g->shoulder = rot(tb, b->shoulder_x, b->shoulder_z, o);
    g->neck = rot(tb, b->neck_x, b->neck_z, o);
    g->poll = rot(th, NECK_ROD * cos(NECK_ELEVATION), NECK_ROD * sin(NECK_ELEVATION), g->neck);
    g->nose = rot(th, b->nose_x, b->nose_z, g->neck);
    double rx[4] = { 0, -b->rump_length, -b->rump_length, 0 }, rz[4] = { h, h, -h, -h };
    double bx[4] = { 0, b->body_length, b->body_length, 0 };
    for (int k = 0; k < 4; k++) {
        g->rump[k] = rot(tr, rx[k], rz[k], o);
        g->body[k] = rot(tb, bx[k], rz[k], o);
    }
    for (int i = 0; i < LIMB_COUNT; i++)
        g->foot[i] = (pt){ s->foot_x[i], s->foot_z[i] };
}

void stick_header(FILE *f)
{
    fputs("frame,part,color,x1_m,z1_m,x2_m,z2_m\n", f);
}

static void seg(FILE *f, int frame, int part, int color, double x0, pt a, pt b)
{
    fprintf(f, "%d,%d,%d,%.5f,%.5f,%.5f,%.5f\n", frame, part, color, a.x - x0, a.z, b.x - x0,
            b.z);
}

static void polygon(FILE *f, int frame, double x0, const pt *p, int n)
{
    for (int k = 0; k < n; k++)
        seg(f, frame, STICK_TRUNK, STICK_COLOR_TRUNK, x0, p[k], p[(k + 1) % n]);
}

/* An arc of 270 deg around c, radius r, counter-clockwise if ccw, ending in
 * an arrow head of two short strokes. */
static void torque_arc(FILE *f, int frame, int color, double x0, pt c, double r, int ccw)
{
    const int n = 18;
    double a0 = -PI / 4.0, span = 1.5 * PI;
    pt end = c;
    for (int k = 0; k < n; k++) {
        double u0 = (double)k / n, u1 = (double)(k + 1) / n;
        if (!ccw) {
            u0 = 1.0 - u0;
            u1 = 1.0 - u1;
        }
        pt p0 = { c.x + r * cos(a0 + span * u0), c.z + r * sin(a0 + span * u0) };
        pt p1 = { c.x + r * cos(a0 + span * u1), c.z + r * sin(a0 + span * u1) };
        seg(f, frame, STICK_TORQUE, color, x0, p0, p1);
        end = p1;
    }
    /* Direction of travel at the end: the tangent, + for counter-clockwise. */
    double a = atan2(end.z - c.z, end.x - c.x), sgn = ccw ? 1.0 : -1.0;
    double dx = -sgn * sin(a), dz = sgn * cos(a);
    const double len = 0.05, half = PI / 6.0;
    for (int side = -1; side <= 1; side += 2) {
        double cs = cos(side * half), sn = sin(side * half);
        pt tail = { end.x - len * (dx * cs - dz * sn), end.z - len * (dx * sn + dz * cs) };
        seg(f, frame, STICK_TORQUE_HEAD, color, x0, tail, end);
    }
}

void stick_write(FILE *f, int frame, const horse_body_params *b, const horse_sample *s,
                 double x_min, double x_max)
{
    frame_geom g;
    geometry(b, s, &g);
    double x0 = s->body_x;
    polygon(f, frame, x0, g.rump, 4);
    polygon(f, frame, x0, g.body, 4);
    seg(f, frame, STICK_TRUNK, STICK_COLOR_TRUNK, x0, g.neck, g.poll);
    seg(f, frame, STICK_TRUNK, STICK_COLOR_TRUNK, x0, g.poll, g.nose);
    for (int i = 0; i < LIMB_COUNT; i++) {
        pt pin = i >= LIMB_FORE1 ? g.shoulder : g.hip;
        seg(f, frame, s->contact[i] ? STICK_LEG_STANCE : STICK_LEG_AIR, i + 1, x0, pin, g.foot[i]);
    }
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (fabs(s->hip_torque[i]) < STICK_TORQUE_MIN)
            continue;
        pt pin = i >= LIMB_FORE1 ? g.shoulder : g.hip;
        double r = (i == LIMB_HIND1 || i == LIMB_FORE1) ? 0.08 : 0.13;
        torque_arc(f, frame, i + 1, x0, pin, r, s->hip_torque[i] > 0);
    }
    pt l = { x0 + x_min, 0 }, rgt = { x0 + x_max, 0 };
    seg(f, frame, STICK_GROUND, STICK_COLOR_GROUND, x0, l, rgt);
    const double step = 0.25;
    for (double x = ceil((x0 + x_min) / step) * step; x <= x0 + x_max; x += step) {
        pt a = { x, 0 }, c = { x - 0.03, -0.04 };
        seg(f, frame, STICK_GROUND, STICK_COLOR_GROUND, x0, a, c);
    }
}

double stick_leg_error(const horse_body_params *b, const horse_sample *s)
{
    frame_geom g;
    geometry(b, s, &g);
    double worst = 0;
    for (int i = 0; i < LIMB_COUNT; i++) {
        pt pin = i >= LIMB_FORE1 ? g.shoulder : g.hip;
        double d = hypot(g.foot[i].x - pin.x, g.foot[i].z - pin.z) - s->length[i];
        if (fabs(d) > worst)
            worst = fabs(d);
    }
    return worst;
}

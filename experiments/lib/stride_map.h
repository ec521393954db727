/* The gallop's stride as a multiple-shooting problem (experiments/lib/shooting.h):
 * the hybrid state vector, the section, the cuts and the segment flows.
 * horse orbit and horse continue build on it; docs/orbit.md explains the
 * choices. */
#ifndef HORSE_STRIDE_MAP_H
#define HORSE_STRIDE_MAP_H

#include "horse.h"
#include "shooting.h"

#define STRIDE_MAP_MAX_CUTS 32
#define STRIDE_LIMIT 2.0         /* s, a stride longer than this is no gallop */

/* Every segment starts at this time (s), not 0: a debouncing foot's
 * t_off = T0 - elapsed stays >= 0 (t_off < 0 means "in the ground" to the
 * controller). The flow is autonomous: T0 changes only the clock readings. */
#define STRIDE_MAP_T0 1.0

typedef struct stride_map {
    horse_sim *sim;              /* the simulator of the segment flows */
    int m;                       /* segments, 1..STRIDE_MAP_MAX_CUTS */
    int strides;                 /* strides a period: 1, or 2 past a period doubling (0: 1) */
    horse_state tmpl[STRIDE_MAP_MAX_CUTS]; /* normalized discrete state at each cut */
    int dim[STRIDE_MAP_MAX_CUTS];
    double cut[STRIDE_MAP_MAX_CUTS + 1];   /* fractions of the period */
    double section_height;       /* m, hind1 foot height on the section */
    long evaluations;            /* derivative evaluations of the segment flows so far (the
                                    flows add to it; a caller zeroes it to count) */
    char err[512];               /* the message of the last failure, for the caller */
} stride_map;

/* The shooting problem on m (flow and phase condition read m). */
shoot_problem stride_map_problem(stride_map *m);

/* From the gait's initial state: `transient` s on `fast`, then hind1
 * touchdowns on m->sim. Chooses the section (hind1 foot height a few ms before
 * hind1 retracts) and then does what stride_map_from_section does. With
 * average > 1 the section state is the mean over that many strides (a guess
 * near a cycle that the gallop circles rather than settles on). With
 * m->strides 2 the period is the two strides from the section (average must
 * be 1). m->sim and m->m must be set. Returns a status code (status.h), with the message of
 * a failure in m->err; *delta is the time from the section to hind1's touchdown (s). */
int stride_map_reference(stride_map *m, horse_sim *fast, double transient, int average,
                         double *x, double *period, double *delta);

/* From a state on the section (m->section_height set): one period of m->sim
 * from it, cuts placed clear of its events, the templates and the guess x
 * (the pass through the cuts). Fails (message in m->err) when the pass does not
 * come back to the section's discrete state. */
int stride_map_from_section(stride_map *m, const horse_state *section, double period,
                            double *x);

/* The packed vector of a state (returns its dimension), and back on a
 * template; normalize shifts a state to t = origin and x = 0. */
int stride_map_pack(const horse_state *s, double *v);
void stride_map_unpack(const horse_state *tmpl, const double *v, horse_state *s);
void stride_map_normalize(horse_state *s, double origin);

/* Disturb each of the n packed entries of v by eps: pattern 0 with alternating signs
 * (+ - + ...), 1 with the signs of a fixed linear congruential sequence. The two
 * disturbances of the simulated multiplier estimates (horse continue --verify,
 * horse scan). */
void stride_map_disturb(double *v, int n, double eps, int pattern);

/* The start of a gait file on the cycle: the packed section state x0 on m's section
 * template, at t = 0 and x = 0 (a `[state]` section). Returns the limb whose stance
 * foot is in its lift-off debounce on the section (such a start cannot be written:
 * at t = 0 its t_off would be negative, which the controller reads as "in the
 * ground"), or -1. */
int stride_map_start_state(const stride_map *m, const double *x0, horse_state *s);

/* The mean forward speed (m/s) over one period from the packed state x on
 * the section: the back pin's travel on sim over `period` s. NAN if that run
 * fails. */
double stride_map_mean_speed(const stride_map *m, horse_sim *sim, const double *x,
                             double period);

/* Same discrete state (phases, contacts, debounces, clocks, flags); if not,
 * why says which. */
int stride_map_same_mode(const horse_state *a, const horse_state *b, char *why, size_t n);

/* The gait at a shooting accuracy: error-controlled Merson, events located to
 * 1 % of the accuracy in time. */
horse_config stride_map_at_accuracy(const horse_config *cfg, double accuracy);

#endif

/* The same horse on MuJoCo (libmujoco 2.2.2): an independent second engine
 * for cross-checking the Simbody model (docs/mujoco.md).
 *
 * The MuJoCo model is generated from the same horse_config as horse_sim
 * (bodies, joints, masses, inertias, gravity); the ground springs, slider
 * stops and the controller's efforts are applied as generalized forces at
 * every Runge-Kutta stage, exactly as horse_sim applies them. Differences
 * from horse_sim: MuJoCo steps at the fixed cfg.sim.fixed_step (0.4 ms by
 * default) with classic RK4 (mjINT_RK4), and touchdown, lift-off and
 * controller transitions are detected at step boundaries rather than
 * located as events (the paper's own scheme, section 2.4.1).
 * cfg.sim.integrator, accuracy, event_window and max_step are ignored; a
 * given full state (cfg.state_given) is honoured as by horse_sim.
 *
 * Samples: at the step boundary nearest each multiple of
 * cfg.sim.output_interval (s->t is the boundary's time; choose an interval
 * that is a multiple of the step to get evenly spaced samples).
 *
 * Threads: MuJoCo's force callback is a process-wide pointer; each run
 * finds its horse through a thread-local one, so one horse_mj_run at a time
 * per thread (nothing else in the process may set mjcb_control).
 * Units: SI; frames as in horse.h (x forward, z up, pitch + nose-up). */
#ifndef HORSE_MUJOCO_H
#define HORSE_MUJOCO_H

#include <stddef.h>
#include "horse.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct horse_mj horse_mj;

/* NULL on failure, with a message in err (config check, MJCF compile). */
horse_mj *horse_mj_create(const horse_config *c, char *err, size_t errlen);
void horse_mj_destroy(horse_mj *h);

/* As horse_sim_run: from the config's initial state to t_end (s); samples
 * (see above) and events through the same callback types; out->steps counts
 * RK4 steps, out->realizations derivative evaluations (4 per step). */
int horse_mj_run(horse_mj *h, double t_end, horse_sample_fn on_sample,
                 horse_event_fn on_event, void *user, horse_result *out);

/* Mass properties of the assembled MuJoCo model in its initial pose, as
 * horse_sim_mass_report. */
void horse_mj_mass_report(horse_mj *h, horse_mass_report *out);

/* For measurements only (tests/test_mujoco.c): window > 0 locates every
 * discrete change to within window (s) by bisecting the step in which it
 * happens, and lands steps on the sample times, instead of the paper's
 * step-boundary scheme; 0 (the default) goes back to that scheme. */
void horse_mj_locate_events(horse_mj *h, double window);

/* The generated MJCF text (owned by h), for inspection and docs. */
const char *horse_mj_xml(const horse_mj *h);

#ifdef __cplusplus
}
#endif
#endif

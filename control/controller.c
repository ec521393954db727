/* The gallop controller: transitions and continuous laws (see controller.h). */
#include "controller.h"

#include <math.h>

void control_default_params(horse_control_params *p)
{
    /* Delays: paper, section 3.1. */
    p->delay_fore1_to_hind1 = 0.41;
    p->delay_hind1_to_fore1 = 0.037;
    /* Leg springs: Herr, Huang & McMahon 2002, Table 1 (within the paper's ranges). */
    p->k_leg_hind = 9100.0;
    p->k_leg_fore = 18000.0;
    p->leg_rest_length = 0.75;
    /* Eq. 2 gains and clip: prototype values that galloped (feasibility study). */
    p->gv_hind = 79.4;
    p->gv_fore = 600.0;
    for (int i = 0; i < LIMB_COUNT; i++)
        p->retract_v_offset[i] = 0.0; /* the paper: one target, retraction to lift-off */
    p->hip_torque_limit = 451.0;
    p->swing_kp = 1612.0;
    p->swing_kd = 69.6;
    p->back_target = 0.25;
    p->neck_target = 0.197;
    p->back_kp = 1700.0;
    p->back_kd = 150.0;
    p->neck_kp = 1000.0;
    p->neck_kd = 80.0;
    /* Stance back and neck springs: paper, section 2.4.3. */
    p->k_back = 1700.0;
    p->k_neck = 1000.0;
    p->leg_short_length = 0.48;
    p->leg_long_length = 0.75;
    p->hind1_long_length = 0.0;   /* hind1 lands at leg_long_length too (the paper) */
    p->short_kp = 5000.0;
    p->short_kd = 150.0;
    p->land_kp = 20000.0;
    p->land_kd = 300.0;
    /* Open rules (docs/controller.md). */
    p->liftoff_debounce = 0.005;
    p->early_touchdown_starts_clock = 1;
    p->retract_stop_angle = -0.35;
    p->hind1_extend_angle = 0.1;
}

void control_init(const horse_control_params *p, horse_control_state *s, double t_first_retract)
{
    (void)p;
    for (int i = 0; i < LIMB_COUNT; i++) {
        s->phase[i] = PHASE_SWING;
        s->t_off[i] = -1.0;
        s->t_retract[i] = -1.0;
        s->n_retract[i] = 0;
    }
    s->hind1_extended = 1;
    s->hind1_clock_armed = 1;
    s->hind1_clock_time = t_first_retract;
    s->fore1_clock_armed = 0;
    s->fore1_clock_time = 0.0;
    s->hind2_trigger_armed = 0;
    s->fore2_trigger_armed = 0;
}

int control_pair_in_stance(const horse_control_state *s, int fore)
{
    int a = fore ? LIMB_FORE1 : LIMB_HIND1;
    return s->phase[a] == PHASE_STANCE || s->phase[a + 1] == PHASE_STANCE;
}

static int any_stance(const horse_control_state *s)
{
    return control_pair_in_stance(s, 0) || control_pair_in_stance(s, 1);
}

void control_witnesses(const horse_control_params *p, const horse_gait *g,
                       const horse_control_state *s, const horse_sensors *in,
                       double w[CONTROL_N_WITNESS])
{
    (void)g;
    for (int i = 0; i < CONTROL_N_WITNESS; i++)
        w[i] = CONTROL_INACTIVE;
    if (s->hind1_clock_armed)
        w[W_HIND1_CLOCK] = in->t - s->hind1_clock_time;
    if (s->fore1_clock_armed)
        w[W_FORE1_CLOCK] = in->t - s->fore1_clock_time;
    if (s->hind2_trigger_armed)
        w[W_HIND2_TRIGGER] = -in->limb_angle[LIMB_HIND1];
    if (s->fore2_trigger_armed)
        w[W_FORE2_TRIGGER] = -in->limb_angle[LIMB_FORE1];
    if (s->phase[LIMB_HIND1] == PHASE_SWING && !s->hind1_extended && !any_stance(s))
        w[W_HIND1_EXTEND] = in->limb_angle[LIMB_HIND1] - p->hind1_extend_angle;
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (s->phase[i] == PHASE_RETRACT && !in->contact[i])
            w[W_STOP_FIRST + i] = p->retract_stop_angle - in->limb_angle[i];
        if (s->phase[i] == PHASE_STANCE && s->t_off[i] >= 0.0)
            w[W_LIFTOFF_FIRST + i] = in->t - (s->t_off[i] + p->liftoff_debounce);
    }
}

int control_is_timer(int w)
{
    return w == W_HIND1_CLOCK || w == W_FORE1_CLOCK ||
           (w >= W_LIFTOFF_FIRST && w < W_LIFTOFF_FIRST + LIMB_COUNT);
}

double control_next_timer(const horse_control_params *p, const horse_control_state *s)
{
    double t = INFINITY;
    if (s->hind1_clock_armed)
        t = fmin(t, s->hind1_clock_time);
    if (s->fore1_clock_armed)
        t = fmin(t, s->fore1_clock_time);
    for (int i = 0; i < LIMB_COUNT; i++)
        if (s->phase[i] == PHASE_STANCE && s->t_off[i] >= 0.0)
            t = fmin(t, s->t_off[i] + p->liftoff_debounce);
    return t;
}

/* Retraction of a limb begins now (by clock, trigger, or early touchdown). */
static void start_retraction(const horse_control_params *p, horse_control_state *s, int limb, double t)
{
    s->t_retract[limb] = t;
    s->n_retract[limb]++;
    if (s->phase[limb] == PHASE_SWING)
        s->phase[limb] = PHASE_RETRACT;
    /* The first limb of a pair starts the clock of the other pair and arms
     * the trigger of its partner. */
    if (limb == LIMB_HIND1) {
        s->hind1_clock_armed = 0;
        s->fore1_clock_armed = 1;
        s->fore1_clock_time = t + p->delay_hind1_to_fore1;
        s->hind2_trigger_armed = 1;
    } else if (limb == LIMB_FORE1) {
        s->fore1_clock_armed = 0;
        s->hind1_clock_armed = 1;
        s->hind1_clock_time = t + p->delay_fore1_to_hind1;
        s->fore2_trigger_armed = 1;
    } else if (limb == LIMB_HIND2) {
        s->hind2_trigger_armed = 0;
    } else {
        s->fore2_trigger_armed = 0;
    }
}

/* Apply the first due transition found; 1 if one was applied. */
static int apply_one(const horse_control_params *p, const horse_gait *g,
                     horse_control_state *s, const horse_sensors *in)
{
    double t = in->t;
    /* Touchdown and lost contact come from the contact sensor. */
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (in->contact[i] && s->phase[i] != PHASE_STANCE) {
            int was_swing = s->phase[i] == PHASE_SWING;
            s->phase[i] = PHASE_STANCE;
            s->t_off[i] = -1.0;
            /* Landing before retraction began. A first limb whose clock is
             * still pending may count it as its retraction start; a second
             * limb's trigger is void once it has landed. */
            if (was_swing) {
                if (i == LIMB_HIND1 && s->hind1_clock_armed && p->early_touchdown_starts_clock)
                    start_retraction(p, s, i, t);
                else if (i == LIMB_FORE1 && s->fore1_clock_armed && p->early_touchdown_starts_clock)
                    start_retraction(p, s, i, t);
                else if (i == LIMB_HIND2)
                    s->hind2_trigger_armed = 0;
                else if (i == LIMB_FORE2)
                    s->fore2_trigger_armed = 0;
            }
            return 1;
        }
        if (s->phase[i] == PHASE_STANCE) {
            if (in->contact[i] && s->t_off[i] >= 0.0) {
                s->t_off[i] = -1.0;
                return 1;
            }
            if (!in->contact[i] && s->t_off[i] < 0.0) {
                s->t_off[i] = t;
                return 1;
            }
        }
    }
    double w[CONTROL_N_WITNESS];
    control_witnesses(p, g, s, in, w);
    if (w[W_HIND1_CLOCK] >= 0.0) {
        start_retraction(p, s, LIMB_HIND1, t);
        return 1;
    }
    if (w[W_FORE1_CLOCK] >= 0.0) {
        start_retraction(p, s, LIMB_FORE1, t);
        return 1;
    }
    if (w[W_HIND2_TRIGGER] >= 0.0) {
        if (s->phase[LIMB_HIND2] == PHASE_SWING)
            start_retraction(p, s, LIMB_HIND2, t);
        else
            s->hind2_trigger_armed = 0;
        return 1;
    }
    if (w[W_FORE2_TRIGGER] >= 0.0) {
        if (s->phase[LIMB_FORE2] == PHASE_SWING)
            start_retraction(p, s, LIMB_FORE2, t);
        else
            s->fore2_trigger_armed = 0;
        return 1;
    }
    if (w[W_HIND1_EXTEND] >= 0.0) {
        s->hind1_extended = 1;
        return 1;
    }
    for (int i = 0; i < LIMB_COUNT; i++) {
        if (w[W_STOP_FIRST + i] >= 0.0) {
            s->phase[i] = PHASE_HOLD;
            return 1;
        }
        if (w[W_LIFTOFF_FIRST + i] >= 0.0) {
            s->phase[i] = PHASE_SWING;
            s->t_off[i] = -1.0;
            if (i == LIMB_HIND1)
                s->hind1_extended = 0;
            return 1;
        }
    }
    return 0;
}

int control_update(const horse_control_params *p, const horse_gait *g,
                   horse_control_state *s, const horse_sensors *in)
{
    int n = 0;
    /* Each transition changes the state so that it cannot recur at the
     * same instant; the bound only guards against a logic error. */
    while (n < 64 && apply_one(p, g, s, in))
        n++;
    return n;
}

static double clip(double x, double limit)
{
    return x > limit ? limit : (x < -limit ? -limit : x);
}

double control_foot_velocity_torque(double gv, double v_target, double leg_length,
                                    double limb_rate, double torque_limit)
{
    /* Eq. 1 with retraction positive: the foot moves back relative to the hip. */
    double v_tang = -leg_length * limb_rate;
    /* Eq. 2, -G_v (V_tang - V_target) in the retraction sense = + in ours. */
    return clip(gv * (v_tang - v_target), torque_limit);
}

static double long_length(const horse_control_params *p, int limb)
{
    return limb == LIMB_HIND1 && p->hind1_long_length > 0 ? p->hind1_long_length
                                                          : p->leg_long_length;
}

void control_commands(const horse_control_params *p, const horse_gait *g,
                      const horse_control_state *s, const horse_sensors *in,
                      horse_commands *out)
{
    for (int i = 0; i < LIMB_COUNT; i++) {
        int fore = i >= LIMB_FORE1;
        double gv = fore ? p->gv_fore : p->gv_hind;
        double v_target = fore ? g->v_target_fore : g->v_target_hind;
        double q = in->limb_angle[i], qd = in->limb_rate[i];
        double l = in->leg_length[i], ld = in->leg_rate[i];
        double torque, force;
        switch (s->phase[i]) {
        case PHASE_RETRACT: {
            torque = control_foot_velocity_torque(gv, v_target + p->retract_v_offset[i], l, qd,
                                                  p->hip_torque_limit);
            force = p->land_kp * (long_length(p, i) - l) - p->land_kd * ld;
            break;
        }
        case PHASE_HOLD:
            torque = clip(-p->swing_kp * (q - p->retract_stop_angle) - p->swing_kd * qd,
                          p->hip_torque_limit);
            force = p->land_kp * (long_length(p, i) - l) - p->land_kd * ld;
            break;
        case PHASE_STANCE:
            torque = control_foot_velocity_torque(gv, v_target, l, qd, p->hip_torque_limit);
            force = (fore ? p->k_leg_fore : p->k_leg_hind) * (p->leg_rest_length - l);
            break;
        case PHASE_SWING:
        default: {
            torque = clip(-p->swing_kp * (q - g->aerial_angle[i]) - p->swing_kd * qd,
                          p->hip_torque_limit);
            double target = (i == LIMB_HIND1 && s->hind1_extended) ? long_length(p, i)
                                                                   : p->leg_short_length;
            force = p->short_kp * (target - l) - p->short_kd * ld;
            break;
        }
        }
        out->hip_torque[i] = torque;
        out->leg_force[i] = force;
    }
    if (control_pair_in_stance(s, 0))
        out->back_torque = -p->k_back * (in->back_angle - p->back_target);
    else
        out->back_torque = -p->back_kp * (in->back_angle - p->back_target) - p->back_kd * in->back_rate;
    if (control_pair_in_stance(s, 1))
        out->neck_torque = -p->k_neck * (in->neck_angle - p->neck_target);
    else
        out->neck_torque = -p->neck_kp * (in->neck_angle - p->neck_target) - p->neck_kd * in->neck_rate;
}

const char *control_phase_name(int phase)
{
    static const char *names[] = {"swing", "retract", "hold", "stance"};
    return phase >= 0 && phase < 4 ? names[phase] : "?";
}

const char *control_limb_name(int limb)
{
    static const char *names[] = {"hind1", "hind2", "fore1", "fore2"};
    return limb >= 0 && limb < LIMB_COUNT ? names[limb] : "?";
}

/* The descriptor table of the horse_config parameters (model/config_params.h). */
#include "config_params.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define HALF_PI 1.5707963267948966

static const char *const integrator_names[] = {
    [INTEGRATOR_RK_MERSON] = "merson",
    [INTEGRATOR_RK3] = "rk3",
    [INTEGRATOR_RK_FELDBERG] = "feldberg",
    [INTEGRATOR_CPODES] = "cpodes",
    [INTEGRATOR_FIXED] = "fixed",
    NULL
};

static const char *const drive_names[] = {
    [DRIVE_GALLOP] = "gallop",
    [DRIVE_PASSIVE] = "passive",
    [DRIVE_HOLD] = "hold",
    NULL
};

#define OFF(member) offsetof(horse_config, member)

/* Closed range [lo, hi]. */
#define DBL(sec, key, member, lo, hi, unit, doc) \
    { sec, key, OFF(member), HORSE_PARAM_DOUBLE, lo, hi, 0, 0, NULL, unit, doc }
/* Half-open range (lo, hi]: strictly positive quantities. */
#define POS(sec, key, member, hi, unit, doc) \
    { sec, key, OFF(member), HORSE_PARAM_DOUBLE, 0.0, hi, 1, 0, NULL, unit, doc }
/* Required [gait] key. */
#define REQ(key, member, lo, hi, unit, doc) \
    { "gait", key, OFF(member), HORSE_PARAM_DOUBLE, lo, hi, 0, 1, NULL, unit, doc }
#define INT(sec, key, member, lo, hi, doc) \
    { sec, key, OFF(member), HORSE_PARAM_INT, lo, hi, 0, 0, NULL, "", doc }
#define ENUM(sec, key, member, names, doc) \
    { sec, key, OFF(member), HORSE_PARAM_ENUM, 0, 0, 0, 0, names, "", doc }

static const horse_param table[] = {
    /* [gait]: the six per-speed unknowns of the paper and the speed. */
    { "gait", "speed", OFF(gait.speed), HORSE_PARAM_DOUBLE, 0, 20, 1, 1, NULL, "m/s", "target mean forward speed" },
    REQ("hind1_angle", gait.aerial_angle[LIMB_HIND1], -HALF_PI, HALF_PI, "rad", "aerial target limb angle, first hind limb (+ protracted)"),
    REQ("hind2_angle", gait.aerial_angle[LIMB_HIND2], -HALF_PI, HALF_PI, "rad", "aerial target limb angle, second hind limb"),
    REQ("fore1_angle", gait.aerial_angle[LIMB_FORE1], -HALF_PI, HALF_PI, "rad", "aerial target limb angle, first fore limb"),
    REQ("fore2_angle", gait.aerial_angle[LIMB_FORE2], -HALF_PI, HALF_PI, "rad", "aerial target limb angle, second fore limb"),
    REQ("v_target_hind", gait.v_target_hind, 0, 20, "m/s", "eq. 2 target tangential foot velocity, hind limbs"),
    REQ("v_target_fore", gait.v_target_fore, 0, 20, "m/s", "eq. 2 target tangential foot velocity, fore limbs"),

    /* [controller]: horse_control_params. */
    POS("controller", "delay_fore1_to_hind1", control.delay_fore1_to_hind1, 10, "s", "fore1 retraction start -> next hind1 retraction start"),
    DBL("controller", "delay_hind1_to_fore1", control.delay_hind1_to_fore1, 0, 10, "s", "hind1 retraction start -> fore1 retraction start"),
    POS("controller", "k_leg_hind", control.k_leg_hind, 1e8, "N/m", "stance leg spring, hind limbs"),
    POS("controller", "k_leg_fore", control.k_leg_fore, 1e8, "N/m", "stance leg spring, fore limbs"),
    POS("controller", "leg_rest_length", control.leg_rest_length, 3, "m", "stance leg spring rest length"),
    DBL("controller", "gv_hind", control.gv_hind, 0, 1e5, "N s", "eq. 2 foot-velocity gain G_v, hind limbs"),
    DBL("controller", "gv_fore", control.gv_fore, 0, 1e5, "N s", "eq. 2 foot-velocity gain G_v, fore limbs"),
    DBL("controller", "retract_v_offset_hind1", control.retract_v_offset[LIMB_HIND1], -20, 20, "m/s", "added to V_target while hind1 retracts in the air (0: the paper)"),
    DBL("controller", "retract_v_offset_hind2", control.retract_v_offset[LIMB_HIND2], -20, 20, "m/s", "added to V_target while hind2 retracts in the air (0: the paper)"),
    DBL("controller", "retract_v_offset_fore1", control.retract_v_offset[LIMB_FORE1], -20, 20, "m/s", "added to V_target while fore1 retracts in the air (0: the paper)"),
    DBL("controller", "retract_v_offset_fore2", control.retract_v_offset[LIMB_FORE2], -20, 20, "m/s", "added to V_target while fore2 retracts in the air (0: the paper)"),
    POS("controller", "hip_torque_limit", control.hip_torque_limit, 1e6, "N m", "every hip/shoulder torque is clipped to +-this"),
    DBL("controller", "swing_kp", control.swing_kp, 0, 1e6, "N m/rad", "aerial hip/shoulder PD, stiffness"),
    DBL("controller", "swing_kd", control.swing_kd, 0, 1e5, "N m s/rad", "aerial hip/shoulder PD, damping"),
    DBL("controller", "back_target", control.back_target, -HALF_PI, HALF_PI, "rad", "back target angle (aerial PD target, stance spring rest)"),
    DBL("controller", "neck_target", control.neck_target, -HALF_PI, HALF_PI, "rad", "neck target angle (aerial PD target, stance spring rest)"),
    DBL("controller", "back_kp", control.back_kp, 0, 1e6, "N m/rad", "aerial back PD, stiffness"),
    DBL("controller", "back_kd", control.back_kd, 0, 1e5, "N m s/rad", "aerial back PD, damping"),
    DBL("controller", "neck_kp", control.neck_kp, 0, 1e6, "N m/rad", "aerial neck PD, stiffness"),
    DBL("controller", "neck_kd", control.neck_kd, 0, 1e5, "N m s/rad", "aerial neck PD, damping"),
    DBL("controller", "k_back", control.k_back, 0, 1e6, "N m/rad", "stance back spring"),
    DBL("controller", "k_neck", control.k_neck, 0, 1e6, "N m/rad", "stance neck spring"),
    POS("controller", "leg_short_length", control.leg_short_length, 3, "m", "swing legs shortened to this for clearance"),
    POS("controller", "leg_long_length", control.leg_long_length, 3, "m", "landing leg length"),
    DBL("controller", "hind1_long_length", control.hind1_long_length, 0, 3, "m", "hind1's landing leg length instead (0: leg_long_length)"),
    DBL("controller", "short_kp", control.short_kp, 0, 1e8, "N/m", "clearance leg-length servo, stiffness"),
    DBL("controller", "short_kd", control.short_kd, 0, 1e6, "N s/m", "clearance leg-length servo, damping"),
    DBL("controller", "land_kp", control.land_kp, 0, 1e8, "N/m", "landing leg-length servo, stiffness"),
    DBL("controller", "land_kd", control.land_kd, 0, 1e6, "N s/m", "landing leg-length servo, damping"),
    DBL("controller", "liftoff_debounce", control.liftoff_debounce, 0, 1, "s", "a stance foot counts as lifted off after this long out of the ground"),
    INT("controller", "early_touchdown_starts_clock", control.early_touchdown_starts_clock, 0, 1, "1: a first limb landing before its clock fired counts it as its retraction start"),
    DBL("controller", "retract_stop_angle", control.retract_stop_angle, -HALF_PI, HALF_PI, "rad", "an airborne retracting limb is held at this angle"),
    DBL("controller", "hind1_extend_angle", control.hind1_extend_angle, -HALF_PI, HALF_PI, "rad", "hind1 extends for landing when airborne and protracted past this"),

    /* [model]: horse_body_params. */
    POS("model", "rump_mass", body.rump_mass, 1000, "kg", "rump segment mass"),
    POS("model", "body_mass", body.body_mass, 1000, "kg", "body segment mass"),
    POS("model", "head_mass", body.head_mass, 1000, "kg", "neck and head mass"),
    POS("model", "rump_inertia", body.rump_inertia, 100, "kg m^2", "rump pitch inertia about its centre of mass"),
    POS("model", "body_inertia", body.body_inertia, 100, "kg m^2", "body pitch inertia about its centre of mass"),
    POS("model", "head_inertia", body.head_inertia, 100, "kg m^2", "neck/head pitch inertia about its centre of mass"),
    DBL("model", "rump_com_x", body.rump_com_x, -2, 2, "m", "rump centre of mass from the back pin, forward"),
    DBL("model", "rump_com_z", body.rump_com_z, -2, 2, "m", "rump centre of mass from the back pin, up"),
    DBL("model", "body_com_x", body.body_com_x, -2, 2, "m", "body centre of mass from the back pin, forward"),
    DBL("model", "body_com_z", body.body_com_z, -2, 2, "m", "body centre of mass from the back pin, up"),
    DBL("model", "hip_x", body.hip_x, -2, 2, "m", "hip pin from the back pin, forward"),
    DBL("model", "hip_z", body.hip_z, -2, 2, "m", "hip pin from the back pin, up"),
    DBL("model", "shoulder_x", body.shoulder_x, -2, 2, "m", "shoulder pin from the back pin, forward"),
    DBL("model", "shoulder_z", body.shoulder_z, -2, 2, "m", "shoulder pin from the back pin, up"),
    DBL("model", "neck_x", body.neck_x, -2, 2, "m", "neck pin from the back pin, forward"),
    DBL("model", "neck_z", body.neck_z, -2, 2, "m", "neck pin from the back pin, up"),
    DBL("model", "head_com_x", body.head_com_x, -2, 2, "m", "neck/head centre of mass from the neck pin, forward (zero neck angle)"),
    DBL("model", "head_com_z", body.head_com_z, -2, 2, "m", "neck/head centre of mass from the neck pin, up (zero neck angle)"),
    POS("model", "rump_length", body.rump_length, 3, "m", "rump outline length (fall check, drawings)"),
    POS("model", "body_length", body.body_length, 3, "m", "body outline length (fall check, drawings)"),
    POS("model", "trunk_depth", body.trunk_depth, 3, "m", "trunk outline depth (fall check, drawings)"),
    DBL("model", "nose_x", body.nose_x, -2, 2, "m", "nose from the neck pin, forward (zero neck angle)"),
    DBL("model", "nose_z", body.nose_z, -2, 2, "m", "nose from the neck pin, up (zero neck angle)"),
    POS("model", "upper_mass_hind", body.upper_mass[0], 1000, "kg", "upper leg segment mass, hind"),
    POS("model", "upper_mass_fore", body.upper_mass[1], 1000, "kg", "upper leg segment mass, fore"),
    POS("model", "lower_mass_hind", body.lower_mass[0], 1000, "kg", "lower leg segment mass, hind"),
    POS("model", "lower_mass_fore", body.lower_mass[1], 1000, "kg", "lower leg segment mass, fore"),
    POS("model", "upper_inertia_hind", body.upper_inertia[0], 100, "kg m^2", "upper leg segment inertia about its centre of mass, hind"),
    POS("model", "upper_inertia_fore", body.upper_inertia[1], 100, "kg m^2", "upper leg segment inertia about its centre of mass, fore"),
    POS("model", "lower_inertia_hind", body.lower_inertia[0], 100, "kg m^2", "lower leg segment inertia about its centre of mass, hind"),
    POS("model", "lower_inertia_fore", body.lower_inertia[1], 100, "kg m^2", "lower leg segment inertia about its centre of mass, fore"),
    DBL("model", "upper_com_hind", body.upper_com[0], 0, 2, "m", "upper segment centre of mass below the hip pin, along the leg"),
    DBL("model", "upper_com_fore", body.upper_com[1], 0, 2, "m", "upper segment centre of mass below the shoulder pin, along the leg"),
    DBL("model", "lower_com_hind", body.lower_com[0], 0, 2, "m", "lower segment centre of mass above the foot, hind"),
    DBL("model", "lower_com_fore", body.lower_com[1], 0, 2, "m", "lower segment centre of mass above the foot, fore"),
    POS("model", "leg_min_length", body.leg_min_length, 3, "m", "knee/elbow slider stop, short end"),
    POS("model", "leg_max_length", body.leg_max_length, 3, "m", "knee/elbow slider stop, long end"),
    POS("model", "stop_stiffness", body.stop_stiffness, 1e9, "N/m", "one-sided slider stop spring"),
    DBL("model", "stop_damping", body.stop_damping, 0, 1e7, "N s/m", "one-sided slider stop damping"),
    DBL("model", "gravity", body.gravity, 0, 100, "m/s^2", "gravitational acceleration (magnitude, pointing down)"),

    /* [ground]: horse_ground_params. */
    INT("ground", "enabled", ground.enabled, 0, 1, "0: no ground at all (free-fall tests)"),
    POS("ground", "k_z", ground.k_z, 1e9, "N/m", "vertical ground stiffness per foot"),
    DBL("ground", "c_z", ground.c_z, 0, 1e7, "N s/m", "vertical ground damping per foot"),
    POS("ground", "k_x", ground.k_x, 1e9, "N/m", "horizontal ground stiffness per foot (anchored at touchdown)"),
    DBL("ground", "c_x", ground.c_x, 0, 1e7, "N s/m", "horizontal ground damping per foot"),
    DBL("ground", "mu", ground.mu, 0, 10, "", "Coulomb friction coefficient: the foot slides where the horizontal force would exceed mu Fz; 0: no limit (no-slip, the paper's ground)"),
    DBL("ground", "change_time", ground.change_time, -1, 1e6, "s", "the change (k_after, push_vx, step_down) at the first all-feet-up moment after this; < 0: never"),
    POS("ground", "k_after", ground.k_after, 1e9, "N/m", "k_z and k_x after the change"),
    DBL("ground", "push_vx", ground.push_vx, -10, 10, "m/s", "forward velocity added to the whole horse at the change (a push; < 0 backward)"),
    DBL("ground", "step_down", ground.step_down, 0, 1, "m", "the ground falls by this at the change (a step down crossed in the air)"),

    /* [start]: horse_start_params. */
    DBL("start", "foot_clearance", start.foot_clearance, 0, 2, "m", "initial height of the lowest foot"),
    DBL("start", "vx", start.vx, -1, 20, "m/s", "initial forward trunk velocity; < 0: use [gait] speed"),
    DBL("start", "vz", start.vz, -20, 20, "m/s", "initial vertical trunk velocity"),
    DBL("start", "pitch", start.pitch, -HALF_PI, HALF_PI, "rad", "initial body pitch, + nose up"),
    DBL("start", "pitch_rate", start.pitch_rate, -100, 100, "rad/s", "initial pitch rate of the whole horse spinning as one (tumble tests)"),
    DBL("start", "first_retract_time", start.first_retract_time, 0, 100, "s", "hind1 starts retracting at this time"),

    /* [sim]: horse_sim_options. */
    ENUM("sim", "integrator", sim.integrator, integrator_names, "merson, rk3, feldberg, cpodes (error-controlled) or fixed (Merson at fixed_step)"),
    POS("sim", "accuracy", sim.accuracy, 0.1, "", "relative accuracy of the error-controlled integrators"),
    POS("sim", "fixed_step", sim.fixed_step, 0.1, "s", "step of the fixed integrator"),
    POS("sim", "event_window", sim.event_window, 1, "", "Simbody's event window: events are located to within it times accuracy times 0.1 s"),
    POS("sim", "max_step", sim.max_step, 1, "s", "longest step of the error-controlled integrators"),
    POS("sim", "output_interval", sim.output_interval, 100, "s", "sample spacing (simulate --rate overrides it)"),
    ENUM("sim", "drive", sim.drive, drive_names, "gallop (the paper's controller), passive (no actuation) or hold (stiff PD at the initial pose)"),
};

#define N_PARAMS (sizeof table / sizeof table[0])

const horse_param *horse_params(size_t *count)
{
    if (count)
        *count = N_PARAMS;
    return table;
}

const horse_param *horse_param_find(const char *section, const char *key)
{
    for (size_t i = 0; i < N_PARAMS; i++)
        if (strcmp(table[i].section, section) == 0 && strcmp(table[i].key, key) == 0)
            return &table[i];
    return NULL;
}

double horse_param_double(const horse_param *p, const horse_config *c)
{
    return *(const double *)((const char *)c + p->offset);
}

int horse_param_int(const horse_param *p, const horse_config *c)
{
    return *(const int *)((const char *)c + p->offset);
}

static size_t enum_count(const horse_param *p)
{
    size_t k = 0;
    while (p->names[k])
        k++;
    return k;
}

void horse_param_range(const horse_param *p, char *buf, size_t n)
{
    if (p->type == HORSE_PARAM_ENUM) {
        size_t used = 0;
        buf[0] = '\0';
        for (size_t k = 0; p->names[k] && used < n; k++) {
            int w = snprintf(buf + used, n - used, "%s%s", k ? "|" : "", p->names[k]);
            if (w < 0)
                break;
            used += (size_t)w;
        }
        return;
    }
    if (p->type == HORSE_PARAM_INT) {
        snprintf(buf, n, "[%d, %d]", (int)p->min, (int)p->max);
        return;
    }
    char lo[32], hi[32];
    snprintf(lo, sizeof lo, "%.7g", p->min);
    snprintf(hi, sizeof hi, "%.7g", p->max);
    snprintf(buf, n, "%s%s, %s]%s%s", p->min_open ? "(" : "[", lo, hi,
             p->unit[0] ? " " : "", p->unit);
}

int horse_param_in_range(const horse_param *p, const horse_config *c)
{
    if (p->type == HORSE_PARAM_ENUM) {
        int v = horse_param_int(p, c);
        return v >= 0 && (size_t)v < enum_count(p);
    }
    if (p->type == HORSE_PARAM_INT) {
        int v = horse_param_int(p, c);
        return v >= p->min && v <= p->max;
    }
    double v = horse_param_double(p, c);
    /* Written so that NaN fails. */
    return isfinite(v) && (p->min_open ? v > p->min : v >= p->min) && v <= p->max;
}

int horse_params_check(const horse_config *c, char *err, size_t errlen)
{
    for (size_t i = 0; i < N_PARAMS; i++) {
        const horse_param *p = &table[i];
        if (horse_param_in_range(p, c))
            continue;
        char range[160];
        horse_param_range(p, range, sizeof range);
        if (p->type == HORSE_PARAM_DOUBLE)
            snprintf(err, errlen, "%s.%s = %.9g is outside its allowed range %s", p->section,
                     p->key, horse_param_double(p, c), range);
        else
            snprintf(err, errlen, "%s.%s = %d is outside its allowed %s %s", p->section, p->key,
                     horse_param_int(p, c), p->type == HORSE_PARAM_ENUM ? "values" : "range",
                     range);
        return 1;
    }
    return 0;
}

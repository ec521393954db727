/* Reference numbers the figure and table subcommands compare with. Every
 * number is listed in paper/sources.md with its full source and label:
 * [paper] Herr & McMahon 2001 (the paper reproduced), [lit] read in the
 * cited source, [memory] a classic value quoted without its source at hand
 * (a band centre, never a tight target), [derived] arithmetic on those.
 * figures/ref/ holds the same numbers for gnuplot, with the same sources. */
#ifndef HORSE_REFERENCE_H
#define HORSE_REFERENCE_H

/* [paper] sec. 3.1: 37 ms + 0.41 s, total cycle time about 0.447 s. */
#define REF_CYCLE_TIME 0.447

/* [paper] Table 1: the C_o (J/N) the paper used for the model's cost of
 * transport (Fig. 9), at three speeds (m/s). */
#define REF_TABLE1_N 3
extern const double ref_table1_speed[REF_TABLE1_N];
extern const double ref_table1_co[REF_TABLE1_N];

/* [paper] Table 2 (Kram & Taylor 1990, four small horses of 141 kg):
 * measured C_o (J/N), mean and standard error of the mean. */
#define REF_TABLE2_N 3
extern const double ref_table2_speed[REF_TABLE2_N];
extern const double ref_table2_co[REF_TABLE2_N];
extern const double ref_table2_sem[REF_TABLE2_N];

/* C_o of Table 1 at speed u: linear interpolation between the three
 * speeds, and beyond them the nearest segment's line extended. */
double ref_table1_co_at(double u);

/* [paper] Figs. 2-5: the horse's retraction onsets, % of the figure's
 * interval: hind1 of aerial time, hind2 of hind1->hind2 footfalls, fore1 of
 * hind1->fore1, fore2 of fore1->fore2. */
extern const double ref_onset_percent[4];

/* [paper] sec. 2.4.3 (Farley, Glasheen & McMahon 1993): total leg stiffness
 * of trotting horses of this size, k_leg = F_max / delta_l (eq. 3), N/m. */
#define REF_KLEG_MIN 22.0e3
#define REF_KLEG_MAX 40.0e3

/* [paper] Fig. 1 caption: running penetration about 0.3 cm (m). */
#define REF_PENETRATION 0.003

/* [paper] sec. 2.4.4: ground-stiffness cuts of 20 % and more survived at
 * every speed; Fig. 7: 964 -> 698 kN/m at t = 3 s (6.8 m/s), a new stable
 * limit cycle at t = 8 s, about 10 cycles later. */
#define REF_CUT_SURVIVED 0.20
#define REF_GROUND_STIFF 964.0e3
#define REF_GROUND_SOFT 698.0e3
#define REF_DISTURB_SPEED 6.8
#define REF_DISTURB_TIME 3.0
#define REF_RECOVERY_TIME 8.0
#define REF_RECOVERY_CYCLES 10

/* [lit] Alexander 1976 (paper/sources.md): s / l0 = 2.3 U^0.6 with the Froude
 * number U = u / sqrt(g l0). */
double ref_alexander_relative_stride(double froude);

/* [memory, derived] Taylor et al. 1982 incremental cost of transport of a
 * quadruped of mass M (kg), 0.53 M^-0.316 ml O2 / (kg m), at 20.1 J per
 * ml O2, divided by g: J / (N m). At 135 kg about 0.23. It is the slope of
 * metabolic power against speed, so it leaves out the speed-independent
 * (postural) cost: the gross cost of transport of a horse is above it. */
double ref_horse_cost_of_transport(double mass, double g);

/* [memory] Heglund, Taylor & McMahon 1974: trot-gallop transition of a
 * mammal of mass M (kg), stride frequency 269 M^-0.14 strides/min and speed
 * 1.53 M^0.24 m/s. [paper] (Heglund & Taylor 1988): in galloping the stride
 * frequency changes by less than 10 % while speed doubles. */
double ref_transition_frequency(double mass);   /* Hz */
double ref_transition_speed(double mass);       /* m/s */
#define REF_FREQUENCY_CHANGE 0.10

/* [memory, derived] McMahon & Cheng 1990: dimensionless leg stiffness
 * k L0 / (m g) about 15 fits running animals (about 26 kN/m at 135 kg). */
#define REF_KLEG_DIMENSIONLESS 15.0

#endif

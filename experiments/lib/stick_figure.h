/* The horse as a stick figure, for Fig. 6 and the stride animation: line
 * segments in the sagittal plane computed from one horse_sample and the
 * body geometry. x is relative to the back pin of the sample, so that
 * frames can be drawn side by side or as an animation that follows the
 * horse; z is height above the undeflected ground. Units: m. */
#ifndef HORSE_STICK_FIGURE_H
#define HORSE_STICK_FIGURE_H

#include <stdio.h>
#include "horse.h"

/* What a segment is, and the colour index gnuplot uses for it. */
enum stick_part {
    STICK_TRUNK,                /* rump and body outlines, neck and head */
    STICK_LEG_STANCE,           /* a leg whose foot is in the ground */
    STICK_LEG_AIR,              /* a leg in the air */
    STICK_TORQUE,               /* arc around a hip or shoulder: the hip/shoulder torque's sense */
    STICK_TORQUE_HEAD,          /* the two strokes of the arc's arrow head */
    STICK_GROUND                /* the ground line and tick marks fixed to the ground */
};

/* Colour index per segment: 1-4 the limbs hind1 hind2 fore1 fore2, 5 the
 * trunk, 6 the ground. */
#define STICK_COLOR_TRUNK 5
#define STICK_COLOR_GROUND 6

/* Torques smaller than this draw no arc (N m). */
#define STICK_TORQUE_MIN 5.0

/* Header row of the segment CSV. */
void stick_header(FILE *f);

/* Rows frame,part,color,x1_m,z1_m,x2_m,z2_m for the sample: the trunk, four
 * legs, one arc per limb with |hip torque| >= STICK_TORQUE_MIN (counter-
 * clockwise, seen with the horse running to the right, is protraction), and
 * the ground from x_min to x_max with a tick every 0.25 m of ground. */
void stick_write(FILE *f, int frame, const horse_body_params *b, const horse_sample *s,
                 double x_min, double x_max);

/* Distance between the hip (shoulder) and foot as drawn, minus the leg
 * length of the sample: a check of the geometry (m, largest over the limbs). */
double stick_leg_error(const horse_body_params *b, const horse_sample *s);

#endif

/* Reference numbers (experiments/lib/reference.h gives each source). */
#include "reference.h"

#include <math.h>

const double ref_table1_speed[REF_TABLE1_N] = { 5.2, 6.8, 7.4 };
const double ref_table1_co[REF_TABLE1_N] = { 0.174, 0.183, 0.186 };

const double ref_table2_speed[REF_TABLE2_N] = { 5.0, 6.0, 7.0 };
const double ref_table2_co[REF_TABLE2_N] = { 0.174, 0.179, 0.184 };
const double ref_table2_sem[REF_TABLE2_N] = { 0.015, 0.007, 0.008 };

const double ref_onset_percent[4] = { 80.0, 60.0, 70.0, 70.0 };

double ref_table1_co_at(double u)
{
    int k = 0;
    while (k < REF_TABLE1_N - 2 && u > ref_table1_speed[k + 1])
        k++;
    double u0 = ref_table1_speed[k], u1 = ref_table1_speed[k + 1];
    double c0 = ref_table1_co[k], c1 = ref_table1_co[k + 1];
    return c0 + (c1 - c0) * (u - u0) / (u1 - u0);
}

double ref_alexander_relative_stride(double froude)
{
    return 2.3 * pow(froude, 0.6);
}

double ref_horse_cost_of_transport(double mass, double g)
{
    double ml_o2_per_kg_m = 0.53 * pow(mass, -0.316);
    return ml_o2_per_kg_m * 20.1 / g;
}

double ref_transition_frequency(double mass)
{
    return 269.0 * pow(mass, -0.14) / 60.0;
}

double ref_transition_speed(double mass)
{
    return 1.53 * pow(mass, 0.24);
}

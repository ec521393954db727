/* A first program on the model's C interface (model/horse.h): read a gait file,
 * gallop 5 s, print the mean speed. Build it with the project (make; the binary is
 * build/one_gallop) and run
 *
 *     build/one_gallop experiments/gaits/soft-neck/gallop-6.8.ini
 *
 * A gait file holds the paper's six per-speed unknowns and any change to the
 * defaults (`build/horse params` lists every key). */
#include <stdio.h>

#include "gait_file.h"
#include "horse.h"

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: one_gallop GAIT.ini\n");
        return 2;
    }
    horse_config cfg;
    char err[1024];
    if (gait_file_read(argv[1], &cfg, err, sizeof err) != GAIT_OK) {
        fprintf(stderr, "one_gallop: %s\n", err);
        return 2;
    }
    horse_sim *sim = horse_sim_create(&cfg, err, sizeof err);   /* the Simbody system */
    if (!sim) {
        fprintf(stderr, "one_gallop: %s: %s\n", argv[1], err);
        return 2;
    }
    horse_result r;
    horse_sim_run(sim, 5.0, NULL, NULL, NULL, &r);   /* no samples, no event callback */
    horse_sim_destroy(sim);
    if (r.status != HORSE_COMPLETED) {
        fprintf(stderr, "one_gallop: the run ended at t = %.3f s: %s\n", r.t_end, r.reason);
        return r.status == HORSE_FELL ? 3 : 1;
    }
    printf("%s: %.3f m/s over 5 s (%.2f m; %ld derivative evaluations)\n", argv[1],
           r.mean_speed, r.distance, r.realizations);
    return 0;
}

# Beyond the paper: the period-1 gallop followed across speed by
# pseudo-arclength continuation (horse continue, docs/orbit.md): period, stride length
# and the largest Floquet multiplier along the branch, against the mean speed.
# Data: branch (default experiments/continuation/gallop-branch.csv, from make continuation);
# verified (default experiments/continuation/gallop-branch-verified.csv, from make
# continuation-verify), optional: the multipliers of some points re-evaluated at two FD steps
# and two accuracies and estimated twice from simulation (two disturbances). When it
# exists, panel (c) draws filled the verified points, whose two simulated values agree
# (the first of them), with a bar over the four FD values; the checked ones whose
# simulated values disagree as open points; the rest as small open grey points.
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
if (!exists("branch")) branch = 'experiments/continuation/gallop-branch.csv'
if (!exists("verified")) verified = 'experiments/continuation/gallop-branch-verified.csv'
if (!exists("settled")) settled = 'experiments/continuation/gallop-branch-settled.csv'
have_verified = system("test -f '".verified."' && echo 1 || echo 0") + 0
have_settled = system("test -f '".settled."' && echo 1 || echo 0") + 0
# Without the file the same plot command reads nothing there and draws no key entry.
settled_data = have_settled ? settled : '/dev/null'
# The family's members' own cycles, settled and fitted by horse scan (make gait-verdicts),
# where the branch does not reach; optional.
if (!exists("members")) members = '/nonexistent'
have_members = system("test -f '".members."' && echo 1 || echo 0") + 0
# Its tolerance, from its settings line.
tol = have_verified ? system("sed -n 's/^# settings:.*tolerance \\([0-9.e+-]*\\);.*/\\1/p' '".verified."'") : ''
if (!exists("name")) name = 'fig_continuation'
# Which family (the title's words) and the speeds drawn.
if (!exists("family")) family = 'The paper-valued family'
if (!exists("umin")) umin = 5.0
if (!exists("umax")) umax = 7.5

# The four values of a verified point: fd 1e-5, 1e-4, 1e-6 at 1e-8, 1e-5 at 1e-10.
vmin(a, b, c, d) = a < b ? (a < c ? (a < d ? a : d) : (c < d ? c : d)) : (b < c ? (b < d ? b : d) : (c < d ? c : d))
vmax(a, b, c, d) = -vmin(-a, -b, -c, -d)
m4min = 'vmin(column("max_modulus_base"), column("max_modulus_fd_large"), column("max_modulus_fd_small"), column("max_modulus_accurate"))'
m4max = 'vmax(column("max_modulus_base"), column("max_modulus_fd_large"), column("max_modulus_fd_small"), column("max_modulus_accurate"))'

# The last point: where the branch ended or the computation stopped.
stats branch using 'mean_speed_m_per_s' nooutput
last = STATS_records - 1
eval cell_cmd(branch, last, 'mean_speed_m_per_s'); u_end = VALUE
eval cell_cmd(branch, last, 'max_modulus'); m_end = VALUE

do for [fmt in 'pdf png'] {
    eval term_for(fmt, name, 18, 7)
    keyfont = fmt eq 'pdf' ? ',6' : ',14'
    set multiplot layout 1,3 title family.': the period-1 gallop along its branch (pseudo-arclength continuation in U)' margins 0.07, 0.98, 0.25, 0.8 spacing 0.08
    set grid lc rgb '#dddddd' lw 1 dt solid
    set xlabel 'mean speed (m/s)'
    # Whole and half metres a second: finer ticks run into each other at this width.
    set xrange [umin:umax]
    set xtics 5.0, 0.5, umax format '%.1f'
    set mxtics 5
    # Keys where the curves are not: above the flat period, left of the rising stride
    # length, below the multipliers (which stay above 0.3).
    set key top right reverse Left box lc rgb '#cccccc' samplen 1.5 width -4 font ''
    set label 90 '{/*0.75 Points: converged orbits (residual < 1e-6 at accuracy 1e-8). U: the six per-speed unknowns interpolated linearly between the committed gaits.}' at screen 0.01, screen 0.02 left
    if (have_verified) {
        set label 91 sprintf('{/*0.75 (c) red: verified (fits to simulated strides after two disturbances agree within %s, in kind); grey: FD, 4 settings (bars), 1 a point (line)%s.}', tol, have_settled ? '; blue: settled first' : '') at screen 0.01, screen 0.065 left
    } else {
        if (have_settled) {
            set label 91 '{/*0.75 (c) grey: one FD Jacobian a point; blue: the branch points, orange: the members, each settled onto its cycle and fitted to simulated strides after two disturbances.}' at screen 0.01, screen 0.065 left
        } else {
            set label 91 '{/*0.75 (c): not verified: one FD Jacobian a point (step 1e-5, accuracy 1e-8); make continuation-verify checks points.}' at screen 0.01, screen 0.065 left
        }
    }

    set title '(a) period'
    set ylabel 'period (s)'
    set yrange [0.440:0.455]
    set format y '%.3f'
    plot branch using 'mean_speed_m_per_s':'period_s' with linespoints pt 7 ps 0.8 lc rgb '#222222' title 'branch', \
         0.447 with lines lc rgb '#000000' dt (4,3) title 'clock: 0.41 + 0.037 s'
    set format y '%g'
    unset label

    set title '(b) stride length'
    set ylabel 'stride length (m)'
    set yrange [*:*]
    set key top left
    plot branch using 'mean_speed_m_per_s':'stride_length_m' with linespoints pt 7 ps 0.8 lc rgb '#2166ac' title 'branch'

    set title '(c) largest non-trivial multiplier'
    set ylabel '|{/Symbol m}|_{max}'
    set yrange [0:1.3]
    # Small and right: the one low point (0.3) is at 5.55 m/s.
    set key bottom right width -6 font keyfont
    set label 1 'last point' at u_end, m_end offset -1, -1.5 right font keyfont
    if (!have_verified && have_settled) {
    set key bottom left width -2 font keyfont
    plot 1 with lines lc rgb '#000000' dt (4,3) title 'stability limit', \
         branch using 'mean_speed_m_per_s':'max_modulus' with linespoints pt 7 ps 0.5 lw 0.5 lc rgb '#aaaaaa' title 'branch (one FD Jacobian)', \
         settled using 'mean_speed_m_per_s':((strcol('verdict') eq 'stable' || strcol('verdict') eq 'unstable') ? column('max_modulus_a') : NaN) with linespoints pt 9 ps 1.0 lc rgb '#2166ac' title 'verified (settled, simulated)', \
         settled using 'mean_speed_m_per_s':((strcol('verdict') eq 'stable' || strcol('verdict') eq 'unstable') ? NaN : column('max_modulus_a')) with points pt 8 ps 1.0 lc rgb '#555555' title 'not verified', \
         (have_members ? members : '/dev/null') using 'mean_speed_m_per_s':((strcol('scan_verdict') eq 'stable' || strcol('scan_verdict') eq 'unstable') ? column('max_modulus_a') : NaN) with linespoints pt 13 ps 0.9 lw 0.8 lc rgb '#e08214' title (have_members ? 'members, settled and fitted' : '')
    } else { if (!have_verified) {
    plot 1 with lines lc rgb '#000000' dt (4,3) title 'stability limit', \
         branch using 'mean_speed_m_per_s':'max_modulus' with linespoints pt 7 ps 0.8 lc rgb '#b2182b' title 'modulus (not verified)', \
         branch using 'mean_speed_m_per_s':(abs($7)) with lines lc rgb '#ef8a62' dt (2,2) title '|Re| of the leading one'
    } else {
    set key bottom left width -2 font keyfont
    plot 1 with lines lc rgb '#000000' dt (4,3) title 'stability limit', \
         branch using 'mean_speed_m_per_s':'max_modulus' with lines lw 0.5 lc rgb '#aaaaaa' title 'branch (one FD Jacobian)', \
         verified using 'mean_speed_m_per_s':(column('max_modulus_accurate')):(@m4min):(@m4max) with yerrorbars pt 0 lw 0.6 lc rgb '#999999' title 'FD, 4 settings', \
         verified using 'mean_speed_m_per_s':(column('agree') == 1 ? column('max_modulus_sim_a') : NaN) with linespoints pt 7 ps 0.8 lw 1.2 lc rgb '#b2182b' title 'verified (simulated)', \
         verified using 'mean_speed_m_per_s':(column('agree') == 1 ? NaN : column('max_modulus_sim_a')) with points pt 6 ps 0.9 lc rgb '#555555' title 'simulations disagree', \
         settled_data using 'mean_speed_m_per_s':((strcol('verdict') eq 'stable' || strcol('verdict') eq 'unstable') ? column('max_modulus_a') : NaN) with points pt 9 ps 1.1 lc rgb '#2166ac' title (have_settled ? 'settled first (horse scan)' : '')
    } }
    unset label 1
    unset multiplot
    unset output
}

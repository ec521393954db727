# Beyond the paper: the robustness map of our gaits against speed. The largest
# ground-stiffness cut, forward and backward push and step down each gait survives (a new
# stable limit cycle within 20 cycles, every cycle clean; for the cut, open symbols: the
# trend test alone), and the largest Floquet multiplier modulus of its period-1 cycle
# (above 1 the gait circles an unstable cycle: docs/orbit.md).
# Data: horse table --robustness (table_robustness.csv); beside it, when the file exists,
# the same searches along the paper-valued family's verified stable branch and at that
# table's own gaits (make robustness-branch: experiments/continuation/robustness-branch-paper.csv).
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
r = tables.'/table_robustness.csv'
name = 'fig_robustness'
if (!exists('branch')) branch = 'experiments/continuation/robustness-branch-paper.csv'
# The branch's rows (u-U items) as line segments, broken where the verified stable range
# is (more than 0.1 m/s between neighbours); the paper-valued table's own gaits as points.
# /dev/null when the file is absent: the soft-neck table alone.
have_branch = system("test -f '".branch."' && echo 1 || echo 0") + 0
bseg = have_branch ? "< awk -F, '/^#/ || $1 == \"item\" || $1 !~ /^u-/ { next } n && $3 - last > 0.1 { print \"\" } { print; n = 1; last = $3 }' '".branch."'" : '/dev/null'
btab = have_branch ? "< awk -F, '$1 ~ /^table-/' '".branch."'" : '/dev/null'
# The soft-neck family's 29 members (make robustness-branch), as thin lines through the
# table's points; /dev/null when absent.
if (!exists('family')) family = 'experiments/continuation/robustness-family-soft-neck.csv'
sfam = system("test -f '".family."' && echo 1 || echo 0") + 0 ? family : '/dev/null'

do for [fmt in 'pdf png'] {
    eval term_for(fmt, name, 18, 12)
    set multiplot layout 2,2 title 'Robustness against speed: largest disturbance survived, and the Floquet modulus' margins 0.09, 0.98, 0.15, 0.88 spacing 0.1, 0.18
    set grid lc rgb '#dddddd' lw 1 dt solid
    set xrange [4.8:8.0]
    set xlabel 'speed (m/s)'
    set key top right opaque box lc rgb '#cccccc' samplen 1.5 spacing 1.0
    set label 90 '{/*0.75 Each disturbance at the first moment after 5 s with every foot in the air. Push: velocity added to the whole horse (1 m/s = 135 N s).}' at screen 0.01, screen 0.05 left
    set label 91 '{/*0.75 Filled: a 20-cycle window with every cycle clean passes the stability test; open (cut): the trend test alone. |{/Symbol m}|: make reference (horse orbit).}' at screen 0.01, screen 0.015 left

    set title '(a) ground-stiffness cut'
    set ylabel 'largest cut (%)'
    set yrange [0:145]
    set ytics 0, 20, 100
    set key top left vertical maxrows 3 width -3 samplen 1.2 font ",12"
    plot 20 with lines lc rgb '#000000' dt (4,3) title 'paper: >= 20 %', \
         r using 'speed_m_s':'cut_pct' with linespoints pt 7 ps 1.2 lc rgb '#b2182b' title 'clean', \
         r using 'speed_m_s':'cut_paper_pct' with points pt 6 ps 1.5 lc rgb '#b2182b' title 'trends', \
         sfam using 3:5 with lines lw 1 lc rgb '#b2182b' title (sfam eq '/dev/null' ? '' : 'soft-neck family'), \
         bseg using 3:5 with lines lw 2 lc rgb '#4d9221' title 'paper-valued family', \
         btab using 3:5 with points pt 4 ps 1.2 lc rgb '#4d9221' title 'paper-valued table'
    unset label

    set key top left vertical maxrows 2 width -3 samplen 1.5 font ",12"
    set title '(b) horizontal push'
    set ylabel 'largest push (m/s)'
    set yrange [0:3.1]
    set ytics 0, 0.5, 2
    plot r using 'speed_m_s':'push_m_s' with linespoints pt 7 ps 1.2 lc rgb '#2166ac' title 'forward', \
         r using 'speed_m_s':'pull_m_s' with linespoints pt 5 ps 1.2 lc rgb '#ef8a62' title 'backward', \
         sfam using 3:7 with lines lw 1 lc rgb '#2166ac' notitle, \
         sfam using 3:8 with lines lw 1 lc rgb '#ef8a62' notitle, \
         bseg using 3:7 with lines lw 2 lc rgb '#2166ac' dt (6,3) title 'family, forward', \
         bseg using 3:8 with lines lw 2 lc rgb '#ef8a62' dt (6,3) title 'family, backward'

    set title '(c) step down'
    set ylabel 'largest step (cm)'
    set yrange [0:*]
    set ytics autofreq
    unset key
    plot r using 'speed_m_s':'step_cm' with linespoints pt 7 ps 1.2 lc rgb '#222222' notitle, \
         sfam using 3:9 with lines lw 1 lc rgb '#222222' notitle, \
         bseg using 3:9 with lines lw 2 lc rgb '#4d9221' notitle, \
         btab using 3:9 with points pt 4 ps 1.2 lc rgb '#4d9221' notitle
    set key opaque box

    set title '(d) largest Floquet multiplier'
    set ylabel '|{/Symbol m}|_{max}'
    set yrange [0:1.3]
    set ytics autofreq
    set key vertical maxrows auto font ""
    set key bottom right
    plot 1 with lines lc rgb '#000000' dt (4,3) title 'stability limit', \
         r using 'speed_m_s':'floquet_max_abs' with linespoints pt 7 ps 1.2 lc rgb '#b2182b' title 'period-1 cycle'
    unset multiplot
    unset output
}

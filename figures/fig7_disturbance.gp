# Fig. 7 of Herr & McMahon (2001): centre-of-mass height against time at 6.8 m/s with the
# ground stiffness cut from 964 to 698 kN/m at t = 3 s during an aerial phase, the cut and the
# cycle at which the stability test, on a window of cycles sliding from the cut on, first
# finds a new stable limit cycle. Data: horse disturb; reference: ref/fig7_disturbance.csv.
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
if (!exists("disturb_gait")) disturb_gait = 'gallop-6.8'
dir = data.'/disturb/'.disturb_gait
com = dir.'/disturb_com.csv'
cyc = dir.'/disturb_cycles.csv'
sum = dir.'/disturb_summary.csv'
paper = ref.'/fig7_disturbance.csv'
name = 'fig7_disturbance'

eval cell_cmd(sum, 0, 'cut_time_s');         t_cut = VALUE
eval cell_cmd(sum, 0, 'k_before_n_per_m');   k0 = VALUE
eval cell_cmd(sum, 0, 'k_after_n_per_m');    k1 = VALUE
eval cell_cmd(sum, 0, 'recovered');          recovered = VALUE
eval cell_cmd(sum, 0, 'recovery_cycle');     n_rec = VALUE
eval cell_cmd(sum, 0, 'recovery_time_s');    t_rec = VALUE
eval cell_cmd(sum, 0, 'recovered_paper');    recovered_p = VALUE
eval cell_cmd(sum, 0, 'recovery_cycle_paper'); n_rec_p = VALUE
eval cell_cmd(sum, 0, 'recovery_time_paper_s'); t_rec_p = VALUE
eval cell_cmd(sum, 0, 'frequency_before_hz'); f0 = VALUE
eval cell_cmd(sum, 0, 'frequency_after_hz');  f1 = VALUE
eval cell_cmd(sum, 0, 'fell');               fell = VALUE
eval cell_cmd(sum, 0, 'speed_m_s');          speed = VALUE
eval cell_cmd(paper, 0, 'recovery_time_s');  t_rec_paper = VALUE
eval cell_cmd(paper, 0, 'recovery_cycles');  n_rec_paper = VALUE
eval cell_cmd(paper, 0, 'cut_time_s');       t_cut_paper = VALUE

stats com using 1 nooutput
t_last = STATS_max
t_hi = recovered != 0 ? t_rec + 4 : (recovered_p != 0 ? t_rec_p + 4 : t_last)
t_hi = t_hi < 12 ? (t_last < 12 ? t_last : 12) : t_hi
t_hi = t_hi > t_last ? t_last : t_hi

set style textbox opaque noborder
minp(a, b, c) = (a < b ? (a < c ? a : c) : (b < c ? b : c))

do for [fmt in 'pdf png'] {
    eval term_for(fmt, name, 16, 12)
    set multiplot title sprintf('Fig. 7  Ground stiffness cut at %.1f m/s: %.0f {/Symbol \256} %.0f kN/m', speed, k0/1000, k1/1000)
    set lmargin at screen 0.11
    set rmargin at screen 0.89
    set xrange [0:t_hi]
    set grid xtics ytics lc rgb '#dddddd' lw 1 dt solid

    # Upper panel: the centre of mass.
    set tmargin at screen 0.79
    set bmargin at screen 0.42
    set format x ''
    unset xlabel
    set ylabel 'centre-of-mass height (m)'
    set key at screen 0.5, screen 0.95 center top vertical samplen 2 spacing 0.95
    set arrow 1 from t_cut, graph 0.98 to t_cut, graph 0.80 head filled size screen 0.015,20 lc rgb '#000000' lw 1.5 front
    set label 1 sprintf('cut at %.2f s', t_cut) at t_cut, graph 0.90 offset 1, 0 left front boxed
    if (recovered != 0) {
        set arrow 2 from t_rec, graph 0 to t_rec, graph 1 nohead lc rgb '#1a9850' lw 2 front
        set label 2 sprintf('new limit cycle: cycle %d after the cut, t = %.2f s', n_rec, t_rec) at t_rec, graph 0.06 offset 0.8, 0 left tc rgb '#1a9850' front boxed
    } else {
        set label 2 (fell != 0 ? 'the horse fell' : 'no window with every cycle clean and no trend') at graph 0.98, graph 0.06 right tc rgb '#d73027' front boxed
    }
    if (recovered_p != 0 && (recovered == 0 || t_rec_p < t_rec)) {
        set arrow 5 from t_rec_p, graph 0 to t_rec_p, graph 1 nohead lc rgb '#e08214' lw 2 dt (5,3) front
        set label 5 sprintf('trend test alone: cycle %d, t = %.2f s', n_rec_p, t_rec_p) at t_rec_p, graph 0.15 offset 0.8, 0 left tc rgb '#e08214' front boxed
    }
    set arrow 3 from t_rec_paper, graph 0 to t_rec_paper, graph 1 nohead lc rgb '#000000' lw 1.2 dt (2,3) front
    plot com using 't_s':'com_z_uncut_m' with lines lc rgb '#bbbbbb' lw 1.5 title 'without the cut', \
         com using 't_s':'com_z_m' with lines lc rgb '#222222' lw 1.5 title 'with the cut', \
         NaN with lines lc rgb '#1a9850' lw 2 title 'model: new limit cycle', \
         NaN with lines lc rgb '#e08214' lw 2 dt (5,3) title 'model: by the trend test alone', \
         NaN with lines lc rgb '#000000' lw 1.2 dt (2,3) title sprintf('paper: %.0f s, %.0f cycles later', t_rec_paper, n_rec_paper)
    unset arrow
    unset label

    # Lower panel: the stability test on the window starting at each cycle.
    set tmargin at screen 0.38
    set bmargin at screen 0.10
    set format x '%g'
    set xlabel 'time (s)'
    set logscale y
    set yrange [1e-4:2]
    set format y '10^{%L}'
    set ylabel 'smallest p of the window'
    set y2range [0:21]
    set y2tics 0, 5, 20
    set y2label 'clean cycles of 20'
    set key at graph 0.01, graph 0.05 left bottom horizontal samplen 1.5 opaque
    set arrow 4 from graph 0, first 0.05 to graph 1, first 0.05 nohead lc rgb '#d73027' lw 1 dt (6,3)
    set label 4 'p = 0.05' at graph 1, first 0.05 offset -0.5, 0.6 right tc rgb '#d73027'
    plot cyc using 't_start_s':(column('window_stable') >= 0 ? column('window_clean') : NaN) axes x1y2 with steps lc rgb '#9ecae1' lw 2 title 'clean cycles', \
         cyc using 't_start_s':(column('window_trends_pass') == 0 ? minp(column('window_p_apex'), column('window_p_pitch'), column('window_p_speed')) : NaN) with points pt 6 ps 0.8 lc rgb '#555555' title 'a trend (p < 0.05)', \
         cyc using 't_start_s':(column('window_trends_pass') == 1 && column('window_stable') == 0 ? minp(column('window_p_apex'), column('window_p_pitch'), column('window_p_speed')) : NaN) with points pt 7 ps 0.8 lc rgb '#e08214' title 'no trend, not all clean', \
         cyc using 't_start_s':(column('window_stable') == 1 ? minp(column('window_p_apex'), column('window_p_pitch'), column('window_p_speed')) : NaN) with points pt 7 ps 0.8 lc rgb '#1a9850' title 'stable (no trend, all clean)'
    unset arrow
    unset label
    unset logscale y
    unset y2tics
    unset y2label
    set format y '%g'
    set yrange [*:*]
    unset multiplot
    unset output
}

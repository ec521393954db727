# How the feet meet the ground (horse touchdown; docs/figures.md). The paper (sections
# 2.2.2 and 4.4) has every limb retract before touchdown so that the foot lands at zero
# velocity relative to the ground.
#   (a) the foot's velocity along the ground at touchdown against speed, per limb (mean,
#       bars from the smallest to the largest over the stances), with the paper's zero;
#   (b) the same normal to the ground;
#   (c), (d) the vertical and horizontal ground force of each limb over one stride of the
#       figures' gait (data/touchdown/stride.csv: 10 kHz samples, experiments/scripts/one_stride.awk),
#       in body weights.
# Published horse values (ref/touchdown_horses.csv) where they apply: hoof velocity at
# impact in (a) and (b), peak vertical force in (c).
# Open circles in (a) and (b): the friction table (ground.mu 0.8, tables/
# table_touchdown_friction.csv) when make figures has it.
# Data: tables/table_touchdown.csv (horse touchdown --csv) and data/touchdown/stride.csv.
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
name = 'fig_touchdown'
td = tables.'/table_touchdown.csv'
stride = data.'/touchdown/stride.csv'
horses = ref.'/touchdown_horses.csv'
tdf = tables.'/table_touchdown_friction.csv'
have_friction = system("test -f '".tdf."' && echo 1 || echo 0") + 0
# Appended to the plots of (a) and (b) as a macro: the friction table, if there is one.
friction_vx = !have_friction ? '' : \
    ", for [i = 1:4] tdf using (at_speed(i)):'td_vx_m_s_mean' with points lc rgb limb_color(i) pt 6 ps 1.1 notitle, NaN with points lc rgb '#000000' pt 6 ps 1.1 title 'friction table ({/Symbol m} 0.8), mean'"
friction_vz = !have_friction ? '' : \
    ", for [i = 1:4] tdf using (at_speed(i)):'td_vz_m_s_mean' with points lc rgb limb_color(i) pt 6 ps 1.1 notitle, NaN with points lc rgb '#000000' pt 6 ps 1.1 title 'friction table ({/Symbol m} 0.8), mean'"

# Body weight of the model (the same for every gait).
eval cell_cmd(td, 0, 'body_weight_n'); bw = VALUE

limb_is(i) = strcol('limb') eq limb_name(i)
# Each limb a little to the side of its gait's speed, so that the bars do not hide each other.
at_speed(i) = limb_is(i) ? column('speed_m_s') + 0.05 * (i - 2.5) : NaN
ref_is(q) = strcol('quantity') eq q

do for [fmt in 'pdf png'] {
    eval term_for(fmt, name, 18, 13)
    small = fmt eq 'pdf' ? ',5.5' : ',13'
    set multiplot layout 2,2 margins 0.08, 0.98, 0.08, 0.93 spacing 0.12, 0.16
    set grid lc rgb '#dddddd' lw 1 dt solid

    set title '(a) touchdown: foot velocity along the ground'
    set xlabel 'gait speed (m/s)'
    set ylabel 'v_x at touchdown (m/s, + forward)'
    set xrange [4.6:10.6]
    set yrange [-1:7]
    set label 3 'limbs coloured as in (c)' at graph 0.98, graph 0.06 right font small
    set key top left reverse Left opaque box lc rgb '#cccccc' samplen 1.5 spacing 0.9 font small width -6
    plot 0 with lines lt 7 dt (4,3) title 'the paper: zero', \
         for [i = 1:4] td using (at_speed(i)):'td_vx_m_s_mean':'td_vx_m_s_min':'td_vx_m_s_max' \
             with yerrorbars lc rgb limb_color(i) pt 7 ps 0.7 notitle, \
         horses using (ref_is('hoof_vx') ? column('speed_m_s') : NaN):'value':'sd' with yerrorbars \
             lt 7 pt 4 ps 1.2 title 'horses, treadmill, rel. to belt (Reiser et al.)' @friction_vx

    unset label 3
    set title '(b) touchdown: foot velocity normal to it'
    set ylabel 'v_z at touchdown (m/s, + up)'
    set yrange [-8:0.5]
    set key bottom left
    plot 0 with lines lt 7 dt (4,3) title 'the paper: zero', \
         for [i = 1:4] td using (at_speed(i)):'td_vz_m_s_mean':'td_vz_m_s_min':'td_vz_m_s_max' \
             with yerrorbars lc rgb limb_color(i) pt 7 ps 0.7 notitle, \
         horses using (ref_is('hoof_vz') ? column('speed_m_s') : NaN):'value':'sd' with yerrorbars \
             lt 7 pt 4 ps 1.2 title 'horses, treadmill (Reiser et al.)' @friction_vz

    set title sprintf('(c) one stride of %s: vertical ground force', gait)
    set xlabel 'time from the hind1 touchdown (ms)'
    set ylabel 'F_z (body weights)'
    set xrange [-10:460]
    set yrange [0:14]
    set key top right reverse Left width -13 noopaque
    # The horses' peak vertical force per limb (no impact spike in these numbers).
    set arrow 1 from graph 0, first 1.254 to graph 1, first 1.254 nohead lc rgb '#555555' dt (2,2)
    set arrow 2 from graph 0, first 1.427 to graph 1, first 1.427 nohead lc rgb '#555555' dt (2,2)
    set arrow 3 from graph 0, first 2.518 to graph 1, first 2.518 nohead lc rgb '#000000' dt (4,3)
    set arrow 4 from graph 0, first 1.560 to graph 1, first 1.560 nohead lc rgb '#000000' dt (4,3)
    plot for [i = 1:4] stride using 't_ms':(column(limb_name(i).'_fz_n') / bw) with lines lc rgb limb_color(i) lw 1.2 title limb_name(i), \
         NaN with lines lc rgb '#555555' dt (2,2) title 'horses, 11.4 m/s: 1.25-1.43 (Self Davies et al. 2019)', \
         NaN with lines lc rgb '#000000' dt (4,3) title 'horses, 17 m/s: hind 1.6, fore 2.5 (Witte et al. 2006)'
    unset arrow

    set title sprintf('(d) one stride of %s: horizontal force', gait)
    set ylabel 'F_x (body weights, + forward)'
    set yrange [*:*]
    set key bottom right reverse Left width 0
    plot 0 with lines lt 6 notitle, \
         for [i = 1:4] stride using 't_ms':(column(limb_name(i).'_fx_n') / bw) with lines lc rgb limb_color(i) lw 1.2 title limb_name(i)
    unset multiplot
    unset output
}

# Beyond the paper: where in (speed, stance neck spring) the period-1 gallop is stable, for
# the two tables (docs/orbit.md, "The stability map"). Each column is one gait (a speed):
# horse scan moves controller.k_neck over 300-1200 N m/rad and fits the leading multiplier
# to simulated strides twice (two disturbances); changes of verdict are bisected to
# +-25 N m/rad. The boundary marks show what the stable cycle turns into.
# Data: map_paper, map_soft (experiments/continuation/stability-map-*.csv, from make
# stability-map) and their boundaries (stability-map-*-boundary.csv).
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
if (!exists("map_paper")) map_paper = 'experiments/continuation/stability-map-paper.csv'
if (!exists("map_soft")) map_soft = 'experiments/continuation/stability-map-soft-neck.csv'
# The tables' speeds (experiments/gaits and experiments/gaits/soft-neck).
if (!exists("table_paper")) table_paper = '5.0 5.2 5.6 6.0 6.4 6.8 7.2 7.4 7.6'
if (!exists("table_soft")) table_soft = '5.0 5.2 5.6 6.0 6.4 6.8 7.2 7.4 7.6 7.8'
bnd(f) = f[1:strlen(f) - 4].'-boundary.csv'
name = 'fig_stability_map'

is(v) = strcol('verdict') eq v

do for [fmt in 'pdf png'] {
    eval term_for(fmt, name, 18, 8.5)
    keyfont = fmt eq 'pdf' ? ',6' : ',13'
    set multiplot layout 1,2 title 'Where the period-1 gallop is stable: speed against the stance neck spring' margins 0.07, 0.90, 0.30, 0.86 spacing 0.07
    set grid lc rgb '#dddddd' lw 1 dt solid
    set xlabel 'speed of the gait (nominal U, m/s)'
    set ylabel 'stance neck spring k_{neck} (N m/rad)'
    set xrange [4.85:7.95]
    set xtics 5.0, 0.5, 7.5 format '%.1f'
    set mxtics 5
    set yrange [250:1250]
    set ytics 300, 100, 1200
    set palette defined (0.5 '#08306b', 0.8 '#4292c6', 0.95 '#c6dbef', 1.0 '#f7fbff')
    set cbrange [0.5:1]
    set cbtics 0.5, 0.1, 1
    set key at screen 0.48, screen 0.13 center center horizontal maxcols 6 maxrows 1 samplen 1 width 0 font keyfont
    set label 90 '{/*0.75 Each point settled on its own cycle; its leading multiplier fitted twice to 16 simulated strides (two disturbances); stable: both below 1, within 0.02.}' at screen 0.01, screen 0.065 left
    set label 91 '{/*0.75 Bars: the boundary, bisected to {/Symbol \261}25 N m/rad. NS: a complex pair crosses |{/Symbol m}| = 1, F: -1, LP: +1; unmarked: falls or other footfalls.}' at screen 0.01, screen 0.02 left
    do for [panel = 1:2] {
        m = panel == 1 ? map_paper : map_soft
        b = bnd(m)
        k_table = panel == 1 ? 1000 : 500
        speeds = panel == 1 ? table_paper : table_soft
        nsp = words(speeds)
        set title panel == 1 ? "(a) the paper-valued table's family (k_{neck} 1000)" : '(b) the soft-neck table (k_{neck} 500)'
        if (panel == 2) { set colorbox user origin 0.915, 0.34 size 0.015, 0.48; set cblabel '|{/Symbol m}|_{max}'; unset ylabel; unset key } else { unset colorbox }
        plot m using 'speed_m_per_s':(is('stable') ? column('value') : NaN):(column('max_modulus_a')) with points pt 7 ps 2.0 lc palette notitle, \
             m using 'speed_m_per_s':(is('stable') ? column('value') : NaN) with points pt 6 ps 2.0 lc rgb '#08306b' lw 0.5 title 'stable', \
             m using 'speed_m_per_s':(is('unstable') ? column('value') : NaN) with points pt 5 ps 1.6 lc rgb '#b2182b' title 'unstable', \
             m using 'speed_m_per_s':(is('unverified') ? column('value') : NaN) with points pt 6 ps 1.6 lc rgb '#999999' title 'estimates disagree', \
             m using 'speed_m_per_s':(is('fell') ? column('value') : NaN) with points pt 2 ps 1.4 lc rgb '#000000' title 'falls', \
             m using 'speed_m_per_s':(is('failed') ? column('value') : NaN) with points pt 1 ps 1.4 lc rgb '#000000' title 'other footfalls', \
             b using 'speed_m_per_s':'value_mid':(abs(column('value_stable') - column('value_not')) / 2) with yerrorbars pt 0 lw 2 lc rgb '#000000' notitle, \
             b using 'speed_m_per_s':'value_mid':(strcol('type') eq 'Neimark-Sacker' ? 'NS' : strcol('type') eq 'flip' ? 'F' : strcol('type') eq 'fold' ? 'LP' : '') with labels offset 1.3, 0 left font keyfont notitle, \
             [i=1:nsp:1] '+' using (word(speeds, int(i)) + 0):(k_table) with points pt 12 ps 3.2 lc rgb '#ef8a62' lw 1.5 title "the table's gaits"
    }
    unset multiplot
    unset output
}

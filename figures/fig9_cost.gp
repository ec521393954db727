# Fig. 9 of Herr & McMahon (2001): the cost of transport against speed, the model by the
# Kram & Taylor (1990) rule C_o / (t_c u) with the C_o of the paper's Table 1, and a horse
# reference; and the cost coefficients: Table 1 (used by the paper), Table 2 (measured) and
# the C_o that would make our cost of transport equal the horse reference. Data: horse table
# (gaits.csv); references: ref/fig9_horse_cost.csv, ref/table1_co.csv, ref/table2_co.csv.
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
g = tables.'/gaits.csv'
name = 'fig9_cost'

do for [fmt in 'pdf png'] {
    eval term_for(fmt, name, 18, 10)
    set multiplot layout 1,2 title 'Fig. 9  Cost of transport and cost coefficient' margins 0.095, 0.98, 0.22, 0.85 spacing 0.09, 0.0
    set grid lc rgb '#dddddd' lw 1 dt solid
    set label 90 '{/*0.75 Model: C_o / (t_c u) (Kram and Taylor 1990; the paper'."'".'s eq. A2), t_c the mean contact time of a foot, C_o of Table 1 interpolated.}' at screen 0.01, screen 0.085 left
    set label 91 '{/*0.75 Horse: the incremental cost 0.53 M^{-0.316} ml O_2/(kg m) of Taylor et al. 1982 (quoted from memory), at 20.1 J/ml, over g, M = 135 kg:}' at screen 0.01, screen 0.050 left
    set label 92 '{/*0.75 0.23 J/(N m) at every speed; it leaves out the speed-independent cost. Tables 1 and 2: the paper (Table 2 from Kram and Taylor 1990).}' at screen 0.01, screen 0.015 left
    set xlabel 'speed (m/s)'
    set xrange [4.6:8.2]
    set key top left opaque box lc rgb '#cccccc' samplen 1.5 spacing 1.0 width -2

    set title '(a) cost of transport'
    set ylabel 'cost of transport (J / (N m))'
    set yrange [0:0.55]
    plot ref.'/fig9_horse_cost.csv' using 'speed_m_s':'cost_of_transport' with lines lc rgb '#000000' lw 1.5 dt (6,3) title 'horse (incremental cost)', \
         g using 'mean_speed_m_s':'cost_of_transport' with linespoints pt 7 ps 1.2 lc rgb '#b2182b' lw 1.5 title 'our model, C_o of Table 1'
    unset label

    set title '(b) cost coefficient C_o'
    set ylabel 'C_o (J/N)' offset 1, 0
    set yrange [0.10:0.32]
    plot ref.'/table2_co.csv' using 'speed_m_s':'co_j_per_n':'sem_j_per_n' with yerrorbars pt 9 ps 1.4 lw 1.5 lc rgb '#000000' title 'Table 2: horses ({/Symbol \261} s.e.m.)', \
         ref.'/table1_co.csv' using 'speed_m_s':'co_j_per_n' with points pt 4 ps 1.4 lw 1.5 lc rgb '#555555' title 'Table 1: the paper'."'".'s model', \
         g using 'mean_speed_m_s':'co_match_horse_j_per_n' with linespoints pt 7 ps 1.2 lc rgb '#b2182b' lw 1.5 title 'ours, to match the horse'
    unset multiplot
    unset output
}

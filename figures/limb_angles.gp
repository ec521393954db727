# Figs. 2-5: limb angles against percent of one interval of the stride, mean +- s.d. over
# consecutive clean cycles, with the onset of retraction of the figure's limb. Loaded by
# fig2_hind1_aerial.gp ... fig5_fore.gp, which set:
#   name     output name (figN_...)
#   csvname  the phases file (phases_aerial.csv, ...)
#   row      the figure's row in onsets.csv (0-3)
#   limbs    the limbs drawn, as indices 1-4 (hind1 hind2 fore1 fore2), e.g. "1 2"
#   xlab     the x-axis label
#   heading  the figure's title
phases = data.'/phases/'.gait
file = phases.'/'.csvname
onsets = phases.'/onsets.csv'

eval cell_cmd(onsets, row, 'onset_mean_pct');            on_ctrl = VALUE
eval cell_cmd(onsets, row, 'onset_sd_pct');              on_ctrl_sd = VALUE
eval cell_cmd(onsets, row, 'kinematic_onset_mean_pct');  on_kin = VALUE
eval cell_cmd(onsets, row, 'kinematic_onset_sd_pct');    on_kin_sd = VALUE
eval cell_cmd(onsets, row, 'horse_onset_pct');           on_horse = VALUE
eval cell_cmd(onsets, row, 'n_cycles');                  ncyc = VALUE
eval cell_cmd(onsets, row, 'interval_mean_s');           dur = VALUE
eval cell_cmd(onsets, row, 'limb');                      onset_limb = TEXT
onset_index = onset_limb eq 'hind1' ? 1 : onset_limb eq 'hind2' ? 2 : onset_limb eq 'fore1' ? 3 : 4

xmin = -25; xmax = 125
inrange(x) = (x == x) && x >= xmin && x <= xmax
li(k) = word(limbs, k) + 0

do for [fmt in 'pdf png'] {
    eval term_for(fmt, name, 16, 13)
    set multiplot title heading
    set lmargin at screen 0.11
    set rmargin at screen 0.97
    set xrange [xmin:xmax]
    set xtics 25
    set mxtics 5
    set grid xtics ytics lc rgb '#dddddd' lw 1 dt solid
    set key at screen 0.5, screen 0.95 center top vertical samplen 2.5 spacing 0.95
    set style fill transparent solid 0.22 noborder
    # The interval itself, 0-100 %, on a light background.
    set object 1 rectangle from 0, graph 0 to 100, graph 1 behind fc rgb '#f4f4f4' fs solid 1.0 noborder
    do for [panel = 1:2] {
        unset arrow
        unset label
        if (panel == 1) {
            set tmargin at screen 0.76
            set bmargin at screen 0.47
            set format x ''
            unset xlabel
            set ylabel 'angle to vertical (deg)'
            kind = 'vertical'
        } else {
            set tmargin at screen 0.43
            set bmargin at screen 0.10
            set format x '%g'
            set xlabel xlab
            set ylabel 'angle to the trunk (deg)'
            kind = 'trunk'
            set key off
        }
        # Onsets: the model's (controller, solid; kinematic, dashed) and the horse's.
        if (inrange(on_ctrl)) {
            set arrow 1 from on_ctrl, graph 0 to on_ctrl, graph 1 nohead lc rgb limb_color(onset_index) lw 1.5 dt solid front
        }
        if (inrange(on_kin)) {
            set arrow 2 from on_kin, graph 0 to on_kin, graph 1 nohead lc rgb limb_color(onset_index) lw 1.5 dt (6,4) front
        }
        set arrow 3 from on_horse, graph 0 to on_horse, graph 1 nohead lc rgb '#000000' lw 1.5 dt (2,3) front
        if (panel == 2) {
            set label 4 sprintf('%s, %d cycles, interval %.0f ms', gait, ncyc, 1000*dur) at graph 0.01, graph 0.06 left tc rgb '#555555'
        }
        t_ctrl = sprintf('model: controller retracts %s at %.0f %% (s.d. %.0f)', onset_limb, on_ctrl, on_ctrl_sd)
        t_kin = sprintf('model: %s angle to vertical starts falling at %.0f %% (s.d. %.0f)%s', onset_limb, on_kin, on_kin_sd, inrange(on_kin) ? '' : ', off the axis')
        t_horse = sprintf('horse: about %.0f %% (paper)', on_horse)
        plot for [k = 1:words(limbs)] file using 'percent':(column(limb_name(li(k)).'_'.kind.'_mean_deg') - column(limb_name(li(k)).'_'.kind.'_sd_deg')):(column(limb_name(li(k)).'_'.kind.'_mean_deg') + column(limb_name(li(k)).'_'.kind.'_sd_deg')) with filledcurves lc rgb limb_color(li(k)) notitle, \
             for [k = 1:words(limbs)] file using 'percent':(column(limb_name(li(k)).'_'.kind.'_mean_deg')) with lines lc rgb limb_color(li(k)) lw 2 title limb_name(li(k)).' (mean {/Symbol \261} s.d.)', \
             NaN with lines lc rgb limb_color(onset_index) lw 1.5 dt solid title t_ctrl, \
             NaN with lines lc rgb limb_color(onset_index) lw 1.5 dt (6,4) title t_kin, \
             NaN with lines lc rgb '#000000' lw 1.5 dt (2,3) title t_horse
    }
    unset multiplot
    unset output
    unset object 1
}

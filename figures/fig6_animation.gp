# One stride of the model as an animated GIF, for teaching: the stick figure of Fig. 6 at
# evenly spaced instants of one clean cycle (hind1 touchdown to the next), the camera
# following the horse (the ground's tick marks move). Data: horse sequence (animation.csv,
# animation_segments.csv). Played about 5 times slower than real time.
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
dir = data.'/sequence/'.gait
seg = dir.'/animation_segments.csv'
state = dir.'/animation.csv'
name = 'fig6_animation'

# Frames and their spacing.
set table $frames
plot state using (column('frame')):(column('t_rel_ms')) with table
unset table
stats $frames using 1 nooutput
nframes = int(STATS_max) + 1
eval cell_cmd(state, 1, 't_rel_ms')
dt_ms = VALUE
delay = int(dt_ms * 5 / 10.0 + 0.5)      # in 1/100 s: 5 x slower than real time
delay = delay < 2 ? 2 : delay

is(p, part) = (column('frame') == p && column('part') == part)
x1(p, part) = is(p, part) ? column('x1_m') : NaN

# Each frame's rows (the file holds them frame after frame): every plot of a frame
# reads only those, since gnuplot evaluates a using expression at a high fixed cost
# per row (a signal handler set and reset), and 45 frames of 6 plots over the whole
# file took 19 s.
array first_row[nframes]
array last_row[nframes]
do for [i = 1:nframes] { first_row[i] = -1; last_row[i] = -1 }
mark(f, r) = (first_row[f] = (first_row[f] < 0 ? r : first_row[f]), last_row[f] = r, 0)
stats seg using (mark(int(column('frame')) + 1, int(column(0)))) nooutput

# still=N: write frame N alone as a PNG instead (for checking the drawing).
if (exists("still")) {
    set terminal pngcairo size 640,400 font 'DejaVu Sans,11'
    set output sprintf('%s/%s_frame%d.png', out, name, still)
    first = still; last = still
} else {
    set terminal gif animate delay delay loop 0 optimize size 640,400 font 'DejaVu Sans,11'
    set output out.'/'.name.'.gif'
    first = 0; last = nframes - 1
}
unset key
unset tics
unset border
set size ratio -1
set xrange [-1.0:1.6]
set yrange [-0.08:1.45]
set lmargin 1
set rmargin 1
set bmargin 2.2
set tmargin 2.5
# The limbs' colours, with the side each stands for in a right-lead gallop (common.gp).
do for [i = 1:4] {
    set label 10 + i sprintf('%s (%s)', limb_name(i), limb_side(i)) at screen 0.02 + 0.15 * (i - 1), screen 0.03 left tc rgb limb_color(i)
}
set label 15 '(right lead)' at screen 0.62, screen 0.03 left tc rgb '#555555'
do for [p = first:last] {
    eval cell_cmd(state, p, 't_rel_ms')
    set title sprintf('%s, one stride: t = %+4.0f ms after hind1 lands (5x slower)', gait, VALUE)
    plot seg every ::first_row[p + 1]::last_row[p + 1] using (x1(p, 5)):'z1_m':(column('x2_m') - column('x1_m')):(column('z2_m') - column('z1_m')) with vectors nohead lc rgb '#999999' lw 1, \
         seg every ::first_row[p + 1]::last_row[p + 1] using (x1(p, 0)):'z1_m':(column('x2_m') - column('x1_m')):(column('z2_m') - column('z1_m')) with vectors nohead lc rgb '#222222' lw 2, \
         seg every ::first_row[p + 1]::last_row[p + 1] using (x1(p, 2)):'z1_m':(column('x2_m') - column('x1_m')):(column('z2_m') - column('z1_m')):(column('color')) with vectors nohead lc variable lw 2 dt (4,2), \
         seg every ::first_row[p + 1]::last_row[p + 1] using (x1(p, 1)):'z1_m':(column('x2_m') - column('x1_m')):(column('z2_m') - column('z1_m')):(column('color')) with vectors nohead lc variable lw 5, \
         seg every ::first_row[p + 1]::last_row[p + 1] using (x1(p, 3)):'z1_m':(column('x2_m') - column('x1_m')):(column('z2_m') - column('z1_m')):(column('color')) with vectors nohead lc variable lw 1.5, \
         seg every ::first_row[p + 1]::last_row[p + 1] using (x1(p, 4)):'z1_m':(column('x2_m') - column('x1_m')):(column('z2_m') - column('z1_m')):(column('color')) with vectors nohead lc variable lw 1.5
}
unset output

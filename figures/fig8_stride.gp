# Fig. 8 of Herr & McMahon (2001): (a) stride frequency against speed, the model and a horse
# reference; (b) stride length over leg length against the Froude number, log axes, the model
# and Alexander's relation. Data: horse table (gaits.csv); references in ref/ (fig8a_*.csv,
# fig8b_alexander.csv, paper_model.csv), each with its sources.
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
g = tables.'/gaits.csv'
name = 'fig8_stride'
eval cell_cmd(ref.'/paper_model.csv', 0, 'stride_frequency_hz'); f_paper = VALUE

do for [fmt in 'pdf png'] {
    eval term_for(fmt, name, 18, 10)
    set multiplot layout 1,2 title 'Fig. 8  Stride frequency and relative stride length' margins 0.095, 0.98, 0.22, 0.85 spacing 0.09, 0.0
    set grid lc rgb '#dddddd' lw 1 dt solid
    set label 90 '{/*0.75 Horse references (figures/ref/): trot-gallop transition of a 135 kg mammal (Heglund, Taylor and McMahon 1974, quoted from memory);}' at screen 0.01, screen 0.085 left
    set label 91 '{/*0.75 the band: < 10 % change while speed doubles (Heglund and Taylor 1988, as the paper quotes it), drawn from the transition;}' at screen 0.01, screen 0.050 left
    set label 92 '{/*0.75 Arabian horses: Wickler et al. 2002; Alexander 1976. Our model: 20 cycles after 5 s of each gait.}' at screen 0.01, screen 0.015 left

    set title '(a) stride frequency'
    set xlabel 'speed (m/s)'
    set ylabel 'stride frequency (Hz)'
    set xrange [4.6:8.4]
    set yrange [1.6:3.3]
    set key top left opaque box lc rgb '#cccccc' samplen 1.5 spacing 1.0 width -2
    set style fill transparent solid 0.25 noborder
    plot ref.'/fig8a_heglund.csv' using 'speed_m_s':'frequency_low_hz':'frequency_high_hz' with filledcurves lc rgb '#999999' title 'horse: < 10 % change', \
         ref.'/fig8a_heglund.csv' every ::0::0 using 'speed_m_s':'frequency_low_hz' with points pt 8 ps 1.5 lw 2 lc rgb '#000000' title 'trot-gallop transition', \
         ref.'/fig8a_wickler.csv' using 'speed_m_s':'frequency_hz' with points pt 10 ps 1.5 lw 2 lc rgb '#555555' title 'Arabian horses, canter', \
         f_paper with lines lc rgb '#000000' lw 1.2 dt (2,3) title 'paper model: 1/0.447 s', \
         g using 'mean_speed_m_s':'stride_frequency_hz':(column('stride_frequency_hz')**2 * column('stride_duration_sd_s')) with yerrorbars pt 7 ps 1.2 lc rgb '#b2182b' lw 1.5 title 'our model ({/Symbol \261} s.d.)'
    unset label

    set title '(b) relative stride length'
    set logscale xy
    set xlabel 'Froude number U = u / (g l_0)^{1/2}'
    set ylabel 'stride length / leg length'
    set xrange [1.5:3.5]
    set yrange [2:6]
    set xtics (1.5, 2, 2.5, 3, 3.5)
    set ytics (2, 3, 4, 5, 6)
    plot ref.'/fig8b_alexander.csv' using 'froude':'relative_stride_length' with lines lc rgb '#000000' lw 1.5 title 'Alexander: s/l_0 = 2.3 U^{0.6}', \
         ref.'/fig8b_alexander.csv' using 'froude':(0.8 * column('relative_stride_length')) with lines lc rgb '#888888' lw 1 dt (4,3) title '{/Symbol \261} 20 %', \
         ref.'/fig8b_alexander.csv' using 'froude':(1.2 * column('relative_stride_length')) with lines lc rgb '#888888' lw 1 dt (4,3) notitle, \
         g using 'froude':'relative_stride_length' with points pt 7 ps 1.2 lc rgb '#b2182b' title 'our model'
    unset logscale
    unset multiplot
    unset output
    set xtics autofreq
    set ytics autofreq
}

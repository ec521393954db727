# Fig. 2 of Herr & McMahon (2001): the first hind limb against percent aerial time, with the
# onset of its retraction (horse: about 80 %). Data: horse phases (phases_aerial.csv, onsets.csv).
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
name = 'fig2_hind1_aerial'
csvname = 'phases_aerial.csv'
row = 0
limbs = "1"
xlab = 'aerial time (%): 0 last foot leaves the ground, 100 hind1 lands'
heading = 'Fig. 2  First hind limb over the aerial phase'
load figdir.'/limb_angles.gp'

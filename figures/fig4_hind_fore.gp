# Fig. 4 of Herr & McMahon (2001): the first hind and first fore limb against percent time from
# the first hind to the first fore footfall, with the onset of the first fore limb's retraction
# (horse: about 70 %).
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
name = 'fig4_hind_fore'
csvname = 'phases_hind_fore.csv'
row = 2
limbs = "1 3"
xlab = 'time from the first hind to the first fore footfall (%): 0 hind1 lands, 100 fore1 lands'
heading = 'Fig. 4  First hind and first fore limb'
load figdir.'/limb_angles.gp'

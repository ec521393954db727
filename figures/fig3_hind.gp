# Fig. 3 of Herr & McMahon (2001): both hind limbs against percent time from the first to the
# second hind footfall, with the onset of the second hind limb's retraction (horse: about 60 %).
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
name = 'fig3_hind'
csvname = 'phases_hind.csv'
row = 1
limbs = "1 2"
xlab = 'time between the hind footfalls (%): 0 hind1 lands, 100 hind2 lands'
heading = 'Fig. 3  Hind limbs between the two hind footfalls'
load figdir.'/limb_angles.gp'

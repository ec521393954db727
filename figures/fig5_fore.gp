# Fig. 5 of Herr & McMahon (2001): both fore limbs against percent time between the fore
# footfalls, with the onset of the second fore limb's retraction (horse: about 70 %).
figdir = system("dirname '".ARG0."'")
load figdir.'/common.gp'
name = 'fig5_fore'
csvname = 'phases_fore.csv'
row = 3
limbs = "3 4"
xlab = 'time between the fore footfalls (%): 0 fore1 lands, 100 fore2 lands'
heading = 'Fig. 5  Fore limbs between the two fore footfalls'
load figdir.'/limb_angles.gp'

"""The learned and scripted goal controllers: the SB3 hybrid agent (``oripixel-train``), the scripted
and open-loop references, held-out evaluation (``oripixel-evaluate-goal``) and the validation curve."""

"""The learned and scripted goal controllers: the SB3 hybrid agent (``oripixel-train``, with its training
setting and its hyperparameters as data), the scripted and open-loop references, held-out evaluation
(``oripixel-evaluate-goal``: its episodes, summary, figures and the run on the virtual Ori-Pixel) and the
validation curve."""

"""The simulated surface in MuJoCo: the model, one trial (:mod:`.simulation`), the closed loop, the
cloth's simulator (:mod:`.deformables`), two objects on one surface (:mod:`.pair`), context randomisation,
simulation health, batch evaluation and rendering."""

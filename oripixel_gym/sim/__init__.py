"""The simulated surface in MuJoCo: the model, one trial (:mod:`.simulation`), the closed loop, the
cloth's simulator (:mod:`.deformables`), context randomisation, simulation health, batch evaluation and
rendering."""

"""The simulated surface in MuJoCo: the model, one trial (:mod:`.simulation`), the closed loop,
context randomisation, simulation health, batch evaluation and rendering."""

"""The virtual Ori-Pixel: 75 simulated XL-320s answering protocol 2.0 on a pseudo-terminal and driving
the MuJoCo model (:mod:`.robot`, :mod:`.servos`), and one goal episode in simulation and on it
(:mod:`.replay`)."""

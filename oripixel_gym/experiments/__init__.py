"""Applications built on the envs, each a command: the reproduction report, the Fig. 6 sweeps, the
fidelity gate, benchmarks, the published-set evaluation, the direction sweep of the goal env, servo
tracking per servo model, the end-to-end check of the calibration, the SB3 smoke run, behaviour
fingerprints, the generated reference of the docs and the README's picture. The library imports nothing
from here."""

"""Applications built on the envs, each a command: the reproduction report, the Fig. 6 sweeps, the
fidelity gate, benchmarks, the published-set evaluation, the direction sweep of the goal env, the SB3
smoke run and behaviour fingerprints. The library imports nothing from here."""

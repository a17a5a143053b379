"""CPG parameter search: the runner, journal, run settings and command line of ``oripixel-optimize``,
the search space, the optimisers behind one ask/tell interface (HEBO, CMA-ES, random search, and
``hebo-feasible`` and ``hebo-cmaes``, which keep to the IK workspace), warm-start sets, execution
backends, convergence plots, comparisons and the paper cases."""

"""CPG parameter search: the runner, journal and command line of ``oripixel-optimize``, the optimisers
(HEBO, CMA-ES, random search), execution backends, comparisons and the paper cases."""

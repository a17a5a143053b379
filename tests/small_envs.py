"""The small surfaces the tests run on, defined once.

A 200 mm plate (Table II object ii) on 3 x 3 modules: a trial of a few tenths of a second
costs well under a second, and the plate still covers four modules.
"""

SMALL_SURFACE = dict(rows=3, cols=3, obj="ii")


def cli_arguments(kwargs: dict) -> list[str]:
    """``kwargs`` as command-line options (``rows=3`` -> ``--rows 3``)."""
    args: list[str] = []
    for name, value in kwargs.items():
        args += ["--" + name.replace("_", "-"), str(value)]
    return args

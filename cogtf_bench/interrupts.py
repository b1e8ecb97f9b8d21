"""Old path of :mod:`cogtf_bench.execution.interrupts`: an alias that warns, for one release."""

from cogtf_bench import moved
from cogtf_bench.execution import interrupts as _new

moved.reexport(__name__, _new, globals())

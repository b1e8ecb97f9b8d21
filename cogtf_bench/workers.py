"""Moved to :mod:`cogtf_bench.execution.workers`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.execution import workers as _new

moved.reexport(__name__, _new, globals())

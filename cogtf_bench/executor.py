"""Moved to :mod:`cogtf_bench.execution.executor`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.execution import executor as _new

moved.reexport(__name__, _new, globals())

"""Moved to :mod:`cogtf_bench.driving.agent`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.driving import agent as _new

moved.reexport(__name__, _new, globals())

"""Moved to :mod:`cogtf_bench.driving.sb3`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.driving import sb3 as _new

moved.reexport(__name__, _new, globals())

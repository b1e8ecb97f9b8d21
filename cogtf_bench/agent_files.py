"""Moved to :mod:`cogtf_bench.driving.agent_files`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.driving import agent_files as _new

moved.reexport(__name__, _new, globals())

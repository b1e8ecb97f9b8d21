"""Moved to :mod:`cogtf_bench.leaderboard.scoring`: this alias warns and goes in the next release."""

from cogtf_bench import moved
from cogtf_bench.leaderboard import scoring as _new

moved.reexport(__name__, _new, globals())

"""Label vocabularies shared by the recorded data and the models that learn from it.

Both :mod:`cogtf_bench.data` (which writes and reads the labels) and :mod:`cogtf_bench.models`
(whose heads predict them) import these, so neither imports the other.
"""

from __future__ import annotations

# Traffic-light state classes of the TL head and the ``tl_state`` label, in index order: stop =
# red or yellow on the light governing the ego's lane within 30 m ahead (docs/conventions.md,
# "Traffic-light state"), proceed otherwise.
TL_STATES = ("stop", "proceed")

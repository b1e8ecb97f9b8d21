"""cogtf-bench: the Cognitive TransFuser study on SUMO-backed Gymnasium environments.

Importing the package registers the environments (``CogTF-Town05Short-v0``, ...), see
:mod:`cogtf_bench.environments.registration`. The modules that moved into sub-packages keep
their old import paths for one release, with a FutureWarning (:mod:`cogtf_bench.moved`).
"""

from cogtf_bench import moved
from cogtf_bench.environments.registration import env_id, register_environments

moved.install()  # the old import paths (cogtf_bench.env, ...) for one release, with a warning

__version__ = "0.1.0"

ENV_IDS = register_environments()

__all__ = ["ENV_IDS", "__version__", "env_id", "register_environments"]

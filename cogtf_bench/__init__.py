"""cogtf-bench: the Cognitive TransFuser study on SUMO-backed Gymnasium environments.

Importing the package registers the environments (``CogTF-Town05Short-v0``, ...), see
:mod:`cogtf_bench.environments.registration`.
"""

from cogtf_bench.environments.registration import env_id, register_environments

__version__ = "0.1.0"

ENV_IDS = register_environments()

__all__ = ["ENV_IDS", "__version__", "env_id", "register_environments"]

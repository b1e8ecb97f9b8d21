"""Training: `cogtf-bench train` (driving models) and `cogtf-bench train-aux` (the SS and TL
networks the Cognitive TransFuser variants fuse). One loop (:func:`loop.fit`) serves both."""

from cogtf_bench.training.aux_training import train_aux
from cogtf_bench.training.config import TrainingConfig, load_training_config
from cogtf_bench.training.loop import TrainResult
from cogtf_bench.training.trainer import train

__all__ = ["TrainResult", "TrainingConfig", "load_training_config", "train", "train_aux"]

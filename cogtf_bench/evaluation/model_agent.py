"""The driving agent around a trained model (TransFuser, the Cognitive TransFuser variants, AIM,
CILRS): the same preprocessing as training, the model every step, and TransFuser's PID controller
for the waypoint models (CILRS predicts the control itself).

It sees only the observation it declares — never ``info["privileged"]`` — and loads everything it
needs from the checkpoint (model config included), so any checkpoint written by
``cogtf-bench train`` drives the environment. A TL-feature row whose TL detector reads the TL view
(model config ``tl_input: tl_view``) declares the ``tl_view`` observation too, and ``tl_view``
(the Agent attribute) is the ``sensors.tl_view`` its detector was trained on, from the
checkpoint's metadata (``auxiliary_networks.tl``): the evaluation's environment renders that view
(driving/agent.py ``sensors_section``), and the agent refuses a view of another size.
"""

from __future__ import annotations

import inspect
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch

from cogtf_bench.configuration import ConfigError, from_mapping, to_mapping
from cogtf_bench.control.creep import CreepRule
from cogtf_bench.control.waypoint_pid import WaypointController, WaypointControllerConfig
from cogtf_bench.driving.agent import Agent
from cogtf_bench.driving.config import register_model_agent
from cogtf_bench.planning.dense_route import DenseRoute

WEIGHT_FILE_KEYS = ("imagenet_weights", "ss_net_weights", "tl_net_weights")


def resolve_agent_device(name: str) -> str:
    """``auto`` → ``cuda`` when torch sees a GPU, else ``cpu``; ``cpu`` / ``cuda`` stay."""
    if name not in ("auto", "cpu", "cuda"):
        raise ConfigError(f"device {name!r} is not one of 'auto', 'cpu', 'cuda'")
    if name == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    return name


def load_checkpoint(path: str | Path, device: str | torch.device = "cpu") -> dict[str, Any]:
    """A checkpoint written by the trainer; :class:`ConfigError` naming the file and the fix
    when it is missing, empty, truncated or not a trainer checkpoint."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"checkpoint {path} does not exist; train it with `cogtf-bench train`")
    if path.stat().st_size == 0:
        raise ConfigError(f"checkpoint {path} is empty; retrain it or pick another file")
    try:
        checkpoint = torch.load(path, map_location=device, weights_only=False)
    except Exception as error:
        raise ConfigError(
            f"checkpoint {path} is unreadable ({error}); retrain or pick another file"
        ) from error
    if (
        not isinstance(checkpoint, dict)
        or "model" not in checkpoint
        or "model_config" not in checkpoint
    ):
        raise ConfigError(f"{path} is not a cogtf-bench checkpoint (no model / model_config)")
    return checkpoint


# The knobs that make a model row what it is (sizes may differ between profiles).
ROW_KEYS = ("architecture", "ss_fusion", "tl_fusion", "aux_heads")


def checkpoint_row_problem(state: dict[str, Any], agent_config: str | Path) -> str:
    """How a loaded checkpoint's model differs from the model row of ``agent_config`` ("" when
    it is that row's): the architecture and Cognitive TransFuser knobs are compared."""
    from cogtf_bench.models.registry import DEFAULT_ARCHITECTURE, read_model_file

    _, data = read_model_file(agent_config)
    wanted = {"architecture": DEFAULT_ARCHITECTURE, **dict(data["model"])}
    found = state["model_config"]
    for key in ROW_KEYS:
        have = found.get(key, "none" if key != "architecture" else DEFAULT_ARCHITECTURE)
        want = wanted.get(key, "none" if key != "architecture" else DEFAULT_ARCHITECTURE)
        if have != want:
            return f"its {key} is {have!r}, the row's is {want!r}"
    return ""


def preprocess(
    observation: dict[str, Any],
    image_size: int,
    lidar_size: int | None,
    tl_view_size: tuple[int, int] | None = None,
) -> dict[str, torch.Tensor]:
    """Observation → batch-of-one model inputs, exactly as the training dataset prepares them;
    with ``tl_view_size`` (h, w) px also ``tl_view``, the observation's TL view as recorded
    (never resized: ValueError naming the sizes where it is not that size)."""
    rgb = observation["rgb"]
    if rgb.shape[0] != image_size:
        rgb = cv2.resize(rgb, (image_size, image_size), interpolation=cv2.INTER_AREA)
    inputs = {
        "image": torch.from_numpy(np.ascontiguousarray(rgb.transpose(2, 0, 1))).float()[None],
        "speed": torch.tensor([[float(observation["speed"][0])]], dtype=torch.float32),
        "target_point": torch.from_numpy(np.asarray(observation["target_point"], dtype=np.float32))[
            None
        ],
        "command": torch.tensor([int(observation["command"])], dtype=torch.int64),
    }
    if lidar_size is not None and "lidar" in observation:
        lidar = np.asarray(observation["lidar"], dtype=np.float32)
        if lidar.shape[1] != lidar_size:
            lidar = np.stack(
                [
                    cv2.resize(c, (lidar_size, lidar_size), interpolation=cv2.INTER_AREA)
                    for c in lidar
                ]
            )
        inputs["lidar"] = torch.from_numpy(np.ascontiguousarray(lidar))[None]
    if tl_view_size is not None:
        view = np.asarray(observation["tl_view"])
        if tuple(view.shape[:2]) != tuple(tl_view_size):
            raise ValueError(
                f"the observation's TL view is {view.shape[0]}x{view.shape[1]} px but the TL "
                f"detector was trained on {tl_view_size[0]}x{tl_view_size[1]}: render the "
                "checkpoint's view (ModelAgent.tl_view as sensors.tl_view)"
            )
        inputs["tl_view"] = torch.from_numpy(np.ascontiguousarray(view.transpose(2, 0, 1)))
        inputs["tl_view"] = inputs["tl_view"].float()[None]
    return inputs


def checkpoint_tl_view(
    state: dict[str, Any], model_config: Any, where: str
) -> tuple[dict[str, Any] | None, tuple[int, int] | None]:
    """(the ``sensors.tl_view`` mapping, its image size (h, w) px) a checkpoint's TL detector was
    trained on, from its metadata (``auxiliary_networks.tl``, trainer.resolve_aux_weights);
    (None, None) for a model that does not read the TL view. ConfigError where it reads the view
    but the metadata does not say which."""
    from cogtf_bench.sensors.tl_view import TLViewConfig

    if not getattr(model_config, "reads_tl_view", False):
        return None, None
    info = (state.get("metadata") or {}).get("auxiliary_networks", {}).get("tl") or {}
    if not info.get("tl_view") or not info.get("tl_view_size"):
        raise ConfigError(
            f"{where}: its TL detector reads the TL view, but the checkpoint's metadata does not "
            "record which (auxiliary_networks.tl.tl_view); train it again with `cogtf-bench train`"
        )
    view = from_mapping(TLViewConfig, info["tl_view"], where=f"{where}: metadata tl_view")
    h, w = info["tl_view_size"]
    return to_mapping(view), (int(h), int(w))


@register_model_agent  # drives the model rows of agents/ that name no class
class ModelAgent(Agent):
    """A trained model driving through :class:`WaypointController` (or its own control).

    Args:
        checkpoint: path of a trainer checkpoint (required).
        device: ``auto`` (default: CUDA when torch sees a GPU, else the CPU; the batch-1 network
            step then runs on the GPU), ``cpu`` or ``cuda``.
        threads: torch CPU threads (None: torch's default).
        optimize: run the traced, frozen inference graph (eager if tracing fails).
        inference_every: run the network every this many steps and repeat the last control in
            between (the released TransFuser agent: 2; the first step always runs it);
            ``last_step_inferred`` says which steps ran it (the recorded inference time is theirs).
        bf16: inference in bfloat16 (the model's weights cast; CPU AMX-BF16 or a GPU).
        skip_sensors: between network steps, tell the episode runner the camera and LiDAR will
            not be read, so the environment does not render them (``reads_next_observation``).
        creep: the released TransFuser agent's unblocking rule on every step's control
            (cogtf_bench/control/creep.py; a departure from the 2021 agent, on by default for
            every learned row); ``creeps`` counts the creeps of the current route.
        pid_every_step: between network steps, run the PID controller on the latest predicted
            waypoints and the current speed (the 2021 TransFuser agent: its PID ran every 20 Hz
            tick; on by default, docs/design.md §7); False repeats the whole last control, so
            the PID runs at the network's rate. CILRS, which predicts its control, always
            repeats it.
        controller: the waypoint controller's gains and windows, a
            :class:`WaypointControllerConfig` or its fields as a mapping (a row's ``params``;
            default: TransFuser's).
    """

    privileged = False

    def __init__(
        self,
        checkpoint: str | Path | None = None,
        device: str = "auto",
        threads: int | None = None,
        optimize: bool = True,
        inference_every: int = 2,
        bf16: bool = False,
        skip_sensors: bool = True,
        creep: bool = True,
        pid_every_step: bool = True,
        controller: WaypointControllerConfig | Mapping[str, Any] | None = None,
        **_: Any,
    ) -> None:
        if inference_every < 1:
            raise ConfigError(f"inference_every must be >= 1, got {inference_every}")
        self.inference_every = inference_every
        self.skip_sensors = skip_sensors
        self.pid_every_step = pid_every_step
        self._step = 0
        self._last_action: np.ndarray | None = None
        if isinstance(controller, Mapping):
            controller = from_mapping(WaypointControllerConfig, controller, where="controller")
        self.controller = WaypointController(controller)
        self.creep = CreepRule() if creep else None
        self.last_waypoints: np.ndarray | None = None
        self._load_model(checkpoint, device, threads, bf16)
        # Inference-only graph (traced, frozen, fused) on the first step: about 1.7× faster at
        # batch 1 on a CPU; the eager model is kept if tracing fails.
        self._optimize = optimize
        self._graph = None

    def _load_model(
        self, checkpoint: str | Path | None, device: str, threads: int | None, bf16: bool
    ) -> None:
        """The network, its config and the sensors it reads, from a trainer checkpoint."""
        from cogtf_bench.models.registry import (
            architecture_of,
            build_model,
            model_config_from_mapping,
        )

        if checkpoint is None:
            raise ConfigError(
                "a learned agent needs a checkpoint: pass --checkpoint (train one with `cogtf-bench train`)"
            )
        device = resolve_agent_device(device)
        if threads is not None:
            torch.set_num_threads(threads)
        self.device = torch.device(device)
        state = load_checkpoint(checkpoint, self.device)
        # Every weight (ImageNet backbone, frozen auxiliary networks) is in the state dict: the
        # files named at training time need not exist here.
        mapping = {k: v for k, v in state["model_config"].items() if k not in WEIGHT_FILE_KEYS}
        self.model_config = model_config_from_mapping(mapping, where=str(checkpoint))
        self.model = build_model(self.model_config).to(self.device)
        self.model.load_state_dict(state["model"])
        self.model.eval()
        self.dtype = torch.bfloat16 if bf16 else torch.float32
        if bf16:
            self.model = self.model.to(torch.bfloat16)
        self.architecture = self.model_config.architecture
        self.sensors = architecture_of(self.model_config).sensors
        self.tl_view, self.tl_view_size = checkpoint_tl_view(
            state, self.model_config, str(checkpoint)
        )
        if self.tl_view is not None:  # its TL detector reads the TL view: render it too
            self.sensors = (*self.sensors, "tl_view")
        self.output = architecture_of(self.model_config).output
        parameters = inspect.signature(self.model.forward).parameters
        self._accepts = {
            name
            for name in ("image", "lidar", "speed", "target_point", "command", "tl_view")
            if name in parameters
        }

    def setup(self, route: DenseRoute) -> None:
        self.controller.reset()
        if self.creep is not None:
            self.creep.reset()
        self._step = 0
        self._last_action = None
        self.last_waypoints = None

    def _forward(self, inputs: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        names = sorted(inputs)
        key = self.output
        if self._optimize and self._graph is None:
            try:
                wrapper = _SingleOutput(self.model, names, key).eval()
                traced = torch.jit.trace(
                    wrapper, tuple(inputs[n] for n in names), check_trace=False
                )
                self._graph = torch.jit.optimize_for_inference(torch.jit.freeze(traced.eval()))
            except Exception:  # an op the tracer cannot freeze: stay eager
                self._optimize = False
        if self._graph is not None:
            return {key: self._graph(*(inputs[n] for n in names))}
        return self.model(**inputs)

    @torch.no_grad()
    def run_step(
        self, observation: dict[str, Any], privileged: dict[str, Any] | None = None
    ) -> np.ndarray:
        step, self._step = self._step, self._step + 1
        self.last_step_inferred = self._last_action is None or not step % self.inference_every
        if self.last_step_inferred:
            self._last_action = self._act(observation)
        elif self.pid_every_step and self.last_waypoints is not None:  # the latest waypoints
            speed = float(observation["speed"][0])
            self._last_action = np.array(self.controller.step(self.last_waypoints, speed))
        # else the last control again, between network steps
        if self.creep is None:
            return self._last_action.copy()
        lidar = observation.get("lidar") if "lidar" in self.sensors else None
        return self.creep.apply(self._last_action, float(observation["speed"][0]), lidar)

    @property
    def creeps(self) -> int:
        """Creeps started on the current route (0 with the rule off)."""
        return 0 if self.creep is None else self.creep.creeps

    def reads_next_observation(self) -> bool:
        """False for the steps between network steps (they repeat the last control)."""
        if not self.skip_sensors or self._last_action is None:
            return True
        return not self._step % self.inference_every

    def _act(self, observation: dict[str, Any]) -> np.ndarray:
        cfg = self.model_config
        lidar_size = getattr(cfg, "lidar_size", None) if "lidar" in self.sensors else None
        inputs = {
            k: v.to(self.device, self.dtype if v.is_floating_point() else v.dtype)
            for k, v in preprocess(
                observation, cfg.image_size, lidar_size, self.tl_view_size
            ).items()
            if k in self._accepts
        }
        outputs = self._forward(inputs)
        if "control" in outputs:  # CILRS
            steer, throttle, brake = outputs["control"][0].float().cpu().numpy().tolist()
            return np.array(
                [np.clip(steer, -1, 1), np.clip(throttle, 0, 1), 1.0 if brake > 0.5 else 0.0]
            )
        waypoints = outputs["waypoints"][0].float().cpu().numpy()
        self.last_waypoints = waypoints
        speed = float(observation["speed"][0])
        return np.array(self.controller.step(waypoints, speed))


class _SingleOutput(torch.nn.Module):
    """The model with positional inputs (in ``names`` order) returning one output tensor."""

    def __init__(self, model: torch.nn.Module, names: list[str], key: str) -> None:
        super().__init__()
        self.model = model
        self.names = names
        self.key = key

    def forward(self, *tensors: torch.Tensor) -> torch.Tensor:
        return self.model(**dict(zip(self.names, tensors, strict=True)))[self.key]

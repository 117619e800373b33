"""Checkpoints as data: a resume builds its envs and model again from the run's config, so
the classes of the wrapper stack may be renamed in between; the run's policy zip is plain
SB3's; a checkpoint of another format is refused by name."""

from __future__ import annotations

import json
import os
import random
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
import torch
from gymnasium import spaces

from run_folders import seed_columns, train_killed_writing
from taskdecomp.train.checkpoint import FORMAT, CheckpointError, read_pointer
from taskdecomp.train.config import TrainConfig
from taskdecomp.train.plain import from_plain, to_plain

#: loads a policy zip with SB3 alone (any import of taskdecomp fails), then writes its
#: parameters and its greedy actions on the observations given
PLAIN_SB3 = """
import sys
import numpy as np
import torch

class NoTaskdecomp:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] == "taskdecomp":
            raise ModuleNotFoundError(f"{name} is not to be imported")

sys.meta_path.insert(0, NoTaskdecomp())
from sb3_contrib import RecurrentPPO

zip_path, observations, out = sys.argv[1:]
model = RecurrentPPO.load(zip_path, device="cpu")
images = np.load(observations)
actions, _ = model.predict({"image": images}, episode_start=np.ones(len(images)), deterministic=True)
torch.save({"policy": model.policy.state_dict(), "actions": torch.from_numpy(actions)}, out)
assert not [name for name in sys.modules if name.split(".")[0] == "taskdecomp"]
"""


class ObservationOfThePolicy(gym.ObservationWrapper):
    """PolicyObservation as a later taskdecomp might write it: another class, in another
    module, its attribute renamed. An unpickled stack of the old one would be broken."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        space = env.observation_space
        assert isinstance(space, spaces.Dict)
        self.kept = [
            k for k in ("image", "subtask", "target", "kind", "route") if k in space.spaces
        ]
        self.observation_space = spaces.Dict({k: space[k] for k in self.kept})

    def observation(self, observation: dict) -> dict:
        return {k: observation[k] for k in self.kept}


@pytest.mark.slow
def test_a_run_resumes_exactly_after_a_wrapper_class_is_renamed_and_its_zip_is_plain_sb3(
    tmp_path, monkeypatch
):
    import taskdecomp.train.envs as envs
    from taskdecomp.train.trainer import load_model, train

    config = TrainConfig(preset="paper", scene="medium", seed=5, n_envs=4, n_steps=64, batch_size=64,
                         frames=6 * 256, max_steps=150, save_interval=2, eval_episodes=0)  # fmt: skip
    train(config, tmp_path / "whole", progress=False)
    train_killed_writing(config, tmp_path / "killed", "update00004", monkeypatch)
    run = tmp_path / "killed"
    pointer = read_pointer(run)
    assert pointer is not None and pointer["update"] == 2 and pointer["format"] == FORMAT
    # the checkpoint is data: JSON and tensors that torch reads with weights_only
    state = json.loads((run / "checkpoints" / "update00002.json").read_text())
    assert state["format"] == FORMAT and state["config"] == config.to_dict()
    assert state["update"] == 2 and len(state["envs"]) == config.n_envs
    tensors = torch.load(run / "checkpoints" / "update00002.pt", weights_only=True)
    assert tensors and all(isinstance(t, torch.Tensor) for t in tensors.values())
    assert {p.suffix for p in (run / "checkpoints").iterdir()} == {".json", ".pt"}  # no pickle

    monkeypatch.undo()
    monkeypatch.delattr(envs.PolicyObservation, "observation")  # the old class is unusable
    monkeypatch.setattr(envs, "PolicyObservation", ObservationOfThePolicy)
    train(config, run, resume=True, progress=False)
    assert seed_columns(run / "log.csv") == seed_columns(tmp_path / "whole" / "log.csv")

    # model.zip in a Python that cannot import taskdecomp: the same network, the same actions
    _, model = load_model(run)
    images, env, walk = [], model.get_env(), np.random.default_rng(0)
    obs = env.reset()
    for _ in range(6):
        images.append(obs["image"][0])  # channels first, as SB3 hands it to the policy
        obs, *_ = env.step(walk.integers(env.action_space.n, size=env.num_envs))
    np.save(tmp_path / "images.npy", np.stack(images))
    done = subprocess.run(
        [sys.executable, "-c", PLAIN_SB3, str(run / "model.zip"), str(tmp_path / "images.npy"),
         str(tmp_path / "plain.pt")],
        capture_output=True, text=True, env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"},
    )  # fmt: skip
    assert done.returncode == 0 and "deserialize" not in done.stderr, done.stderr
    plain = torch.load(tmp_path / "plain.pt", weights_only=True)
    ours = model.policy.state_dict()
    assert plain["policy"].keys() == ours.keys()
    assert all(torch.equal(plain["policy"][k], ours[k]) for k in ours)
    actions, _ = model.predict(
        {"image": np.stack(images)}, episode_start=np.ones(len(images)), deterministic=True
    )
    assert plain["actions"].tolist() == actions.tolist()


def test_a_checkpoint_of_another_format_is_refused_naming_the_file_and_what_to_do(tmp_path):
    (tmp_path / "checkpoint.json").write_text(json.dumps({"stem": "update00002", "update": 2}))
    with pytest.raises(CheckpointError, match="written by an older taskdecomp") as refused:
        read_pointer(tmp_path)
    assert str(tmp_path / "checkpoint.json") in str(refused.value)
    assert "start the run again with --force" in str(refused.value)
    pointer = {"format": FORMAT + 1, "stem": "update00002", "update": 2}
    (tmp_path / "checkpoint.json").write_text(json.dumps(pointer))
    with pytest.raises(CheckpointError, match=f"of format {FORMAT + 1}, which this") as refused:
        read_pointer(tmp_path)
    assert "resume it with the taskdecomp that wrote it, or start" in str(refused.value)
    (tmp_path / "checkpoint.json").write_text(json.dumps({**pointer, "format": FORMAT}))
    with pytest.raises(CheckpointError, match=r"not there \(update00002.json, update00002.pt\)"):
        read_pointer(tmp_path)


def test_the_state_round_trips_through_json_and_tensors_in_its_memory_layout_and_holds_no_object(
    tmp_path,
):
    image = np.arange(2 * 7 * 7 * 3, dtype=np.uint8).reshape(2, 7, 7, 3).transpose(0, 3, 1, 2)
    state = {"obs": {"image": image}, "starts": np.array([True, False]), "rng": np.random.get_state(),
             "python": (3, (1, 2), None), "optimizer": {0: {"step": torch.tensor(4.0)}},
             "mean": np.float32(0.5)}  # fmt: skip
    tensors: dict[str, torch.Tensor] = {}
    document = json.loads(json.dumps(to_plain(state, tensors)))
    torch.save(tensors, tmp_path / "state.pt")
    back = from_plain(document, torch.load(tmp_path / "state.pt", weights_only=True))
    assert back["obs"]["image"].strides == image.strides  # SB3's transposed view, as it was
    assert np.array_equal(back["obs"]["image"], image) and back["starts"].dtype == bool
    assert back["rng"][0] == "MT19937" and np.array_equal(back["rng"][1], state["rng"][1])
    assert back["python"] == (3, (1, 2), None) and back["mean"] == 0.5
    assert back["optimizer"][0]["step"].item() == 4.0
    with pytest.raises(TypeError, match="a checkpoint holds no Random"):
        to_plain({"rng": random.Random(1)}, {})  # an object: its class's name would be kept

"""Rebuild what git does not keep of a committed training run (``make rl-baselines``).

A run folder of ``baselines/rl`` keeps ``train_config.yaml`` and ``logs/`` in git, ``model.zip``
only for the best seed of a method, and never ``checkpoints/``. :func:`rebuild` trains the run
again from its own ``train_config.yaml`` when the files an evaluation needs are missing:

- in a scratch folder (``<parent>/.reproduce/<run>``, ignored by git), so that the committed
  record is never overwritten, then copies the missing ``model.zip`` and ``checkpoints/`` in;
- when ``model.zip`` is committed, it compares the rebuilt weights with it and says whether
  they are the same bit for bit (torch's sums depend on the thread count, so
  ``OMP_NUM_THREADS=1`` as the runs were trained);
- ``start_from``: a checkpoint of another run to resume from (a run that continued an earlier
  one, such as ``ppo_mc5km`` from ``ppo_mc5km_2m`` or the 4 M geodesic runs from the 2 M ones);
- a run that started from another model's weights (``apf-marl train --init-from``) starts from
  the file its ``init_from.json`` names again, and says whether its weights are the recorded ones.

A scratch folder that already holds a checkpoint is resumed, so a killed rebuild continues (one
killed before its first checkpoint starts again).

    python -m apf_marl.training.reproduce baselines/rl/ppo_mc5km_rays_geodesic_seed1 --checkpoints
"""

from __future__ import annotations

import argparse
import io
import shutil
import sys
import zipfile
from collections.abc import Callable
from pathlib import Path

from apf_marl.training.config import TrainConfig, TrainConfigError, init_from_record

__all__ = ["needs_rebuild", "rebuild", "same_weights", "scratch_folder"]

SCRATCH = ".reproduce"


def scratch_folder(run: Path) -> Path:
    """Where ``run`` is trained again: ``<parent>/.reproduce/<name>``."""
    return run.parent / SCRATCH / run.name


def _has_last_checkpoint(folder: Path, config: TrainConfig) -> bool:
    """Whether ``folder`` holds the run's last checkpoint (within ``checkpoint_every`` of the end:
    SB3 saves every ``checkpoint_every // slots`` vector steps, so the step counts need not be round)."""
    from apf_marl.training.trainer import CHECKPOINT, latest_checkpoint

    last = latest_checkpoint(folder)
    return last is not None and int(CHECKPOINT.search(last.name).group(1)) + config.checkpoint_every > config.timesteps


def needs_rebuild(run: Path, config: TrainConfig, checkpoints: bool = False) -> bool:
    """True if ``run`` lacks ``model.zip``, or (``checkpoints``) the checkpoint of its last step."""
    return not (run / "model.zip").is_file() or (checkpoints and not _has_last_checkpoint(run, config))


def _weights(model_zip: Path) -> dict:
    import torch

    with zipfile.ZipFile(model_zip) as z:
        return torch.load(io.BytesIO(z.read("policy.pth")), map_location="cpu", weights_only=True)


def same_weights(a: Path, b: Path) -> tuple[bool, float]:
    """Whether two SB3 ``model.zip`` files hold the same policy weights, and the largest |Δ|."""
    wa, wb = _weights(a), _weights(b)
    if wa.keys() != wb.keys():
        return False, float("inf")
    worst = max(((wa[k].double() - wb[k].double()).abs().max().item() if wa[k].shape == wb[k].shape
                 else float("inf")) for k in wa)
    return worst == 0.0, worst


REBUILT = ("model.zip", "checkpoints", "train_config.yaml")
"""What a rebuild copies into a run folder that lacks it: the weights git does not keep, and the
settings ``eval`` reads beside them (for a run given its config), with ``logs/`` too when the
folder has none.  Nothing else: a file the committed record never had (``policy_inputs.json`` of
a run trained before it existed) and the rebuilt curve of a run with committed ``logs/`` stay in
the scratch folder, so a rebuild leaves git's files as they were."""


def _copy_missing(src: Path, dst: Path) -> list[str]:
    """Copy the :data:`REBUILT` files of ``src`` that ``dst`` lacks (and ``logs/`` when it has none),
    never overwriting one; return their names."""
    copied = []
    wanted = REBUILT if (dst / "logs").is_dir() else (*REBUILT, "logs")
    for f in sorted(p for p in src.rglob("*") if p.is_file()):
        if f.relative_to(src).parts[0] not in wanted:
            continue
        target = dst / f.relative_to(src)
        if not target.exists():
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(f, target)
            copied.append(str(f.relative_to(src)))
    return copied


def rebuild(run: str | Path, config: TrainConfig | None = None, checkpoints: bool = False,
            start_from: str | Path | None = None, trainer: Callable[..., Path] | None = None,
            say: Callable[[str], None] = print) -> str:
    """Make ``run`` hold ``model.zip`` (and, with ``checkpoints``, its checkpoints) by training it
    again if they are missing; return what was done.  ``config``: the run's settings when it has
    no ``train_config.yaml`` of its own."""
    run = Path(run)
    saved = run / "train_config.yaml"
    if saved.is_file():
        if config is not None and config.model_dump() != TrainConfig.from_file(saved).model_dump():
            raise TrainConfigError(f"{saved}: the run's saved settings differ from the config given")
        config = TrainConfig.from_file(saved)
    elif config is None:
        raise TrainConfigError(f"{run}: no train_config.yaml; give the run's config")
    if not needs_rebuild(run, config, checkpoints):
        say(f"{run}: kept (model.zip{' and checkpoints' if checkpoints else ''} present)")
        return "kept"
    if trainer is None:
        from apf_marl.training.trainer import train as trainer
    from apf_marl.training.trainer import latest_checkpoint, policy_sha256

    scratch = scratch_folder(run)
    resume = latest_checkpoint(scratch) is not None
    if not resume and scratch.exists():  # a rebuild killed before its first checkpoint: start it again
        shutil.rmtree(scratch)
    if not resume and start_from is not None:
        start_from = Path(start_from)
        if not start_from.is_file():
            raise FileNotFoundError(f"start_from: no checkpoint {start_from} (rebuild that run first)")
        (scratch / "checkpoints").mkdir(parents=True, exist_ok=True)
        shutil.copy2(start_from, scratch / "checkpoints" / start_from.name)
        resume = True
    if resume and not (scratch / "train_config.yaml").is_file():
        scratch.mkdir(parents=True, exist_ok=True)
        config.dump(scratch / "train_config.yaml")
    start: dict = {}
    record = init_from_record(run)
    if record is not None and not resume:
        source = Path(record["init_from"])
        if not source.is_file():
            raise FileNotFoundError(f"init_from.json: no model {source} to start from (rebuild that run first)")
        if policy_sha256(source) != record.get("policy_sha256"):
            say(f"{run}: {source} does not hold the weights the run started from; starting from it all the same")
        start = {"init_from": source}
    if needs_rebuild(scratch, config, checkpoints=True):
        say(f"{run}: training {config.timesteps:,} agent-steps (seed {config.seed}) in {scratch}"
            + (" (resumed)" if resume else "") + (f" from the weights of {start['init_from']}" if start else ""))
        trainer(config, scratch, resume=resume, **start)
    status = "trained"
    committed = run / "model.zip"
    if committed.is_file():
        same, worst = same_weights(committed, scratch / "model.zip")
        status = ("trained: the same weights as the committed model.zip" if same else
                  f"trained: weights differ from the committed model.zip (largest |Δ| {worst:.3g}); "
                  f"the committed one is kept, the rebuilt one is {scratch / 'model.zip'}")
    copied = _copy_missing(scratch, run)
    say(f"{run}: {status}; copied {len(copied)} files in")
    return status


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m apf_marl.training.reproduce", description=__doc__.split("\n")[0])
    p.add_argument("run", help="a run folder, e.g. baselines/rl/ppo_mc5km_rays_geodesic_seed1")
    p.add_argument("--checkpoints", action="store_true", help="also need the run's checkpoints")
    p.add_argument("--start-from", default=None, help="a checkpoint of another run to resume from")
    p.add_argument("--config", default=None, help="the run's config file, when the folder has no train_config.yaml")
    p.add_argument("--seed", type=int, default=None, help="with --config: the training seed")
    args = p.parse_args(argv)
    config = None
    try:
        if args.config is not None:
            config = TrainConfig.from_file(args.config)
            if args.seed is not None:
                config = config.model_copy(update={"seed": args.seed})
        rebuild(args.run, config, checkpoints=args.checkpoints, start_from=args.start_from)
    except (TrainConfigError, FileNotFoundError) as e:
        print(f"reproduce: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

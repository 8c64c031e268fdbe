"""Frozen-input identity check and timing of the joint fusion (run on demand, not a test).

Speed work on ``kb/fusion`` must leave ``FusionResult`` identical. This script replays pickled
fusion INPUTS (cameras, config, ``n_attr`` and every frame's stacked (objects, agents) batches),
so later changes to the simulator do not move the reference::

    python bench/bench_fusion_frozen.py capture DIR            # synthetic bench inputs + sim scenes
    python bench/bench_fusion_frozen.py run ROOT DIR OUT       # fuse each DIR/*.pkl with the code at ROOT
    python bench/bench_fusion_frozen.py cmp OUT_A OUT_B        # exact comparison (dtype, shape, NaN == NaN)
    python bench/bench_fusion_frozen.py time ROOT DIR NAME [N] # CPU seconds of the fusion loop, N runs

``run`` / ``time`` use :meth:`JointFusion.run` when ``FUSE_RUN=1`` is set, else ``step_batch``
frame by frame. ``ROOT`` is a source tree (e.g. ``git archive`` of an older commit) put first on
``sys.path``. Compared: every ``FusionResult`` field, ``confirmed()`` and every entity array of
objects and agents. Used for the speed commits of 13 Dec (docs/performance.md, fusion section).
"""

import glob
import os
import pickle
import sys
import time
from pathlib import Path

IN = Path(".")
STATE = ("pos", "feat", "attr", "holder", "missing", "hits", "alive", "taker", "origin", "clear_miss",
         "alias", "born", "votes", "rest", "pick", "seen_at", "first")


def load(name):
    with open(IN / f"{name}.pkl", "rb") as f:
        return pickle.load(f)


def names():
    return sorted(Path(p).stem for p in glob.glob(str(IN / "*.pkl")))


def fuse(d):
    from kb.fusion.joint import JointFusion
    fusion = JointFusion(d["cams"], d["cfg"], d["n_attr"])
    t0 = time.process_time()
    if os.environ.get("FUSE_RUN") and hasattr(fusion, "run"):
        fusion.run(d["batches"])
    else:
        for t, (o, a) in enumerate(d["batches"]):
            fusion.step_batch(t, o, a)
    cpu = time.process_time() - t0
    return fusion, cpu


def snapshot(fusion):
    import dataclasses
    res = fusion.result()
    out = {"result." + f.name: getattr(res, f.name) for f in dataclasses.fields(res)}
    out["confirmed"] = fusion.confirmed()
    for kind in ("objects", "agents"):
        ents = getattr(fusion, kind)
        for k in STATE:
            out[f"{kind}.{k}"] = getattr(ents, k)
    return out


def equal(a, b):
    import numpy as np
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        if not (isinstance(a, np.ndarray) and isinstance(b, np.ndarray)):
            return False
        if a.dtype != b.dtype or a.shape != b.shape:
            return False
        if a.dtype.kind == "f":
            return bool(np.array_equal(a, b, equal_nan=True))
        return bool(np.array_equal(a, b))
    return a == b


def capture(out: Path) -> None:
    """Pickle the inputs: the bench's synthetic scenes and simulator dataset seed 2 scenes 0-1."""
    from dataclasses import replace

    from kb.fusion.batch import stack_views
    from kb.fusion.config import FusionConfig
    from perception.sim.dataset import DatasetSpec, iter_scenes
    from queries.bench_fusion import TABLE_Z, synthetic_views
    from queries.exp1 import _empty, hiding_of
    from queries.fusion_sim import scene_batches, surfaces_of

    out.mkdir(parents=True, exist_ok=True)

    def save(name, cams, cfg, n_attr, batches):  # type: ignore[no-untyped-def]
        with open(out / f"{name}.pkl", "wb") as f:
            pickle.dump({"cams": cams, "cfg": cfg, "n_attr": n_attr, "batches": batches}, f)
        print(name, len(batches), "frames", flush=True)

    for v, o, a, n in [(4, 16, 3, 2000), (4, 64, 3, 200), (4, 256, 3, 200), (1, 16, 3, 200), (16, 16, 3, 200), (2, 16, 0, 200)]:
        cams, frames, _ = synthetic_views(v, o, a, n, 0)
        save(f"syn_{v}x{o}x{a}_{n}", cams, FusionConfig(object_z=TABLE_Z), 1, [(stack_views(f, 0), stack_views(f, 1)) for f in frames])
    for i, scene in enumerate(iter_scenes(DatasetSpec(scenes=2, seed=2))):
        cfg = replace(FusionConfig(), surfaces=surfaces_of(scene.world), hiding=hiding_of(scene.world))
        b = scene_batches(scene)
        save(f"sim2_{i}", scene.world.cameras, cfg, 2, b)
        if i == 0:
            save("sim2_0_nohumans", scene.world.cameras, cfg, 2, [(o, _empty(a)) for o, a in b])


def main():
    global IN
    cmd = sys.argv[1]
    if cmd == "capture":
        capture(Path(sys.argv[2]))
    elif cmd == "run":
        root, IN, outdir = sys.argv[2], Path(sys.argv[3]), Path(sys.argv[4])
        sys.argv = sys.argv[:2] + sys.argv[4:]
        sys.path.insert(0, root)
        import kb.fusion.joint as J
        if not J.__file__.startswith(root):
            raise SystemExit(f"kb.fusion.joint imported from {J.__file__}; expected under {root}")
        outdir.mkdir(parents=True, exist_ok=True)
        for n in sys.argv[3:] or names():
            fusion, cpu = fuse(load(n))
            with open(outdir / f"{n}.pkl", "wb") as f:
                pickle.dump(snapshot(fusion), f)
            print(f"{n}: {cpu:.2f} CPU-s", flush=True)
    elif cmd == "cmp":
        a_dir, b_dir = Path(sys.argv[2]), Path(sys.argv[3])
        bad = 0
        for p in sorted(b_dir.glob("*.pkl")):
            with open(a_dir / p.name, "rb") as fa, open(p, "rb") as fb:
                a, b = pickle.load(fa), pickle.load(fb)
            diff = [k for k in a if k not in b or not equal(a[k], b[k])]
            bad += bool(diff)
            print(f"{p.stem}: {'IDENTICAL' if not diff else 'DIFF ' + ', '.join(diff)}")
        sys.exit(1 if bad else 0)
    elif cmd == "time":
        root, IN, name = sys.argv[2], Path(sys.argv[3]), sys.argv[4]
        reps = int(sys.argv[5]) if len(sys.argv) > 5 else 1
        sys.path.insert(0, root)
        import kb.fusion.joint as J
        if not J.__file__.startswith(root):
            raise SystemExit(f"kb.fusion.joint imported from {J.__file__}; expected under {root}")
        d = load(name)
        import importlib
        importlib.import_module("scipy.optimize")
        importlib.import_module("scipy.sparse.csgraph")
        fuse({**d, "batches": d["batches"][:1]})
        for _ in range(reps):
            _, cpu = fuse(d)
            print(f"{name} {root}: {cpu:.3f} CPU-s, {len(d['cams']) * len(d['batches']) / cpu:.0f} view-frames/CPU-s", flush=True)


if __name__ == "__main__":
    main()

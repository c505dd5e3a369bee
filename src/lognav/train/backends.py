"""Where rollout workers run: in the learner process, in local processes, or as Ray actors.

Every backend has `collect(state_dict, n_per_worker) -> list[batch]`, `set_worlds(assignments)`,
`get_state() -> list[bytes]` / `set_state(states)` (the workers' worlds and random streams, for an exact
resume) and `close()`. The local backend starts `spawn` processes (one torch thread each) talking over pipes; the Ray
backend starts the same `RolloutWorker` class as actors on a Ray cluster (`address`, or a local one).
"""

from __future__ import annotations

import multiprocessing as mp
import traceback

from lognav.train.rollout import RolloutWorker


def _worker_main(conn, cfg, wid, scenarios, seed):
    try:
        worker = RolloutWorker(cfg, wid, scenarios, seed)
        conn.send(("ready", None))
        while True:
            cmd, arg = conn.recv()
            if cmd == "collect":
                conn.send(("ok", worker.collect(*arg)))
            elif cmd == "set_worlds":
                worker.set_worlds(arg)
                conn.send(("ok", None))
            elif cmd == "get_state":
                conn.send(("ok", worker.get_state()))
            elif cmd == "set_state":
                worker.set_state(arg)
                conn.send(("ok", None))
            else:
                break
    except (EOFError, KeyboardInterrupt):
        pass
    except Exception:
        conn.send(("error", traceback.format_exc()))


class WorkerError(RuntimeError):
    """A rollout worker failed; the message carries its traceback."""


class InProcessBackend:
    def __init__(self, cfg: dict, assignments: list[list[str]], seeds: list[int]):
        self.workers = [
            RolloutWorker(cfg, i, s, seed) for i, (s, seed) in enumerate(zip(assignments, seeds, strict=True))
        ]

    def collect(self, state_dict, n):
        return [w.collect(state_dict, n) for w in self.workers]

    def set_worlds(self, assignments):
        for w, s in zip(self.workers, assignments, strict=True):
            w.set_worlds(s)

    def get_state(self):
        return [w.get_state() for w in self.workers]

    def set_state(self, states):
        for w, s in zip(self.workers, states, strict=True):
            w.set_state(s)

    def close(self):
        pass


class LocalBackend:
    def __init__(self, cfg: dict, assignments: list[list[str]], seeds: list[int]):
        ctx = mp.get_context("spawn")
        self.conns, self.procs = [], []
        for i, (s, seed) in enumerate(zip(assignments, seeds, strict=True)):
            parent, child = ctx.Pipe()
            p = ctx.Process(target=_worker_main, args=(child, cfg, i, s, seed), daemon=True)
            p.start()
            self.conns.append(parent)
            self.procs.append(p)
        for c in self.conns:
            self._recv(c)

    def _recv(self, conn):
        try:
            status, payload = conn.recv()
        except EOFError:
            raise WorkerError("a rollout worker process died (see its stderr)") from None
        if status == "error":
            raise WorkerError(f"rollout worker failed:\n{payload}")
        return payload

    def collect(self, state_dict, n):
        for c in self.conns:
            c.send(("collect", (state_dict, n)))
        return [self._recv(c) for c in self.conns]

    def set_worlds(self, assignments):
        self._each("set_worlds", assignments)

    def get_state(self):
        return self._each("get_state", [None] * len(self.conns))

    def set_state(self, states):
        self._each("set_state", states)

    def _each(self, cmd, args):
        for c, a in zip(self.conns, args, strict=True):
            c.send((cmd, a))
        return [self._recv(c) for c in self.conns]

    def close(self):
        for c in self.conns:
            try:
                c.send(("stop", None))
            except (BrokenPipeError, OSError):
                pass
        for p in self.procs:
            p.join(timeout=5)
            if p.is_alive():
                p.terminate()


class RayBackend:
    def __init__(self, cfg: dict, assignments: list[list[str]], seeds: list[int], address: str | None = None):
        try:
            import ray
        except ImportError:
            raise ImportError("the Ray backend needs Ray: pip install 'lognav[ray]'") from None
        self.ray = ray
        if not ray.is_initialized():
            ray.init(
                address=address, include_dashboard=False, log_to_driver=False, configure_logging=False
            ) if address else ray.init(include_dashboard=False, log_to_driver=False)
        actor = ray.remote(num_cpus=1)(RolloutWorker)
        self.workers = [
            actor.remote(cfg, i, s, seed) for i, (s, seed) in enumerate(zip(assignments, seeds, strict=True))
        ]

    def collect(self, state_dict, n):
        ref = self.ray.put(state_dict)
        return self.ray.get([w.collect.remote(ref, n) for w in self.workers])

    def set_worlds(self, assignments):
        self.ray.get([w.set_worlds.remote(s) for w, s in zip(self.workers, assignments, strict=True)])

    def get_state(self):
        return self.ray.get([w.get_state.remote() for w in self.workers])

    def set_state(self, states):
        self.ray.get([w.set_state.remote(s) for w, s in zip(self.workers, states, strict=True)])

    def close(self):
        for w in self.workers:
            self.ray.kill(w)


def make_backend(cfg, assignments, seeds):
    d = cfg.model_dump(mode="json")
    if cfg.backend == "ray":
        return RayBackend(d, assignments, seeds, cfg.address)
    if cfg.workers == 0:
        return InProcessBackend(d, assignments, seeds)
    return LocalBackend(d, assignments, seeds)

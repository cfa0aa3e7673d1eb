"""A recording stand-in for NAOqi, in both module layouts: `naoqi.ALProxy` (the Python SDK of
NAOqi 2.1 to 2.8) and `qi.Session` (NAOqi 2.9). The tests write two one-line modules,
naoqi.py (`from nao_standin import ALProxy`) and qi.py (`from nao_standin import Session`),
and put one of them on PYTHONPATH with this file.

Every call is appended to $FAKE_LOG as a JSON line {"t": time.time(), "call": "Module.method",
"args": [...]}; polls (isRunning, isFinished) are logged too. Behaviour, by environment:

  FAKE_PROTECTION  on (default), off (enabled when asked), stuck (cannot be enabled)
  FAKE_ANGLES      JSON list of the eight arm angles getAngles returns (default: StandInit's)
  FAKE_SPEED       a posted motion lasts its last time times this many seconds (default 0:
                   done at the second poll)
  FAKE_FAIL_AT     the motion posted N-th (from 1) fails while it plays
  FAKE_POSTURE_OK  0: goToPosture returns False

A blocking wait (ALProxy.wait(task, timeout_ms), future.wait(timeout_ms) and future.value())
holds the signals back until it returns, as NAOqi's own calls into C++ do: a player that waits
that way notices Ctrl-C only when the wait ends.
"""
import json
import math
import os
import signal
import time

STANDINIT = [x * math.pi / 180 for x in (80, 20, -80, -60, 80, -20, 80, 60)]
_state = {"protection": os.environ.get("FAKE_PROTECTION", "on"), "posted": 0, "next_id": 100}


def log(call, *args):
    with open(os.environ["FAKE_LOG"], "a") as f:
        f.write(json.dumps({"t": time.time(), "call": call, "args": list(args)}) + "\n")


class _Task(object):
    """A posted motion: running until its duration has passed (and for one poll at least)."""

    def __init__(self, times):
        _state["posted"] += 1
        _state["next_id"] += 1
        self.id = _state["next_id"]
        self.number = _state["posted"]
        last = max(t[-1] for t in times)
        self.end = time.time() + last * float(os.environ.get("FAKE_SPEED", "0"))
        self.polls = 0
        self.stopped = False

    def running(self):
        self.polls += 1
        if self.stopped:
            return False
        if str(self.number) == os.environ.get("FAKE_FAIL_AT") and self.polls > 1:
            raise RuntimeError("ALMotion: the stand-in broke off motion %d" % self.number)
        return self.polls < 2 or time.time() < self.end


_tasks = {}


def _block(task, timeout_ms):
    """Waits for the task (at most timeout_ms, 0: no limit) with SIGINT and SIGTERM held."""
    held = {signal.SIGINT, signal.SIGTERM}
    signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        end = time.time() + timeout_ms / 1000.0 if timeout_ms else None
        while task.running() and (end is None or time.time() < end):
            time.sleep(0.001)
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, held)


def _reply(module, name, args):
    if name == "getCollisionProtectionEnabled":
        return _state["protection"] == "on"
    if name == "setCollisionProtectionEnabled":
        if _state["protection"] == "stuck":
            return False
        _state["protection"] = "on" if args[1] else "off"
        return True
    if name == "goToPosture":
        return os.environ.get("FAKE_POSTURE_OK", "1") != "0"
    if name == "getAngles":
        return json.loads(os.environ["FAKE_ANGLES"]) if "FAKE_ANGLES" in os.environ else list(STANDINIT)
    if name == "isRunning":
        task = _tasks.get(args[0])
        return task.running() if task else False
    if name == "wait":
        task = _tasks.get(args[0])
        if task:
            _block(task, args[1])
        return True
    if name == "stop":
        task = _tasks.get(args[0])
        if task:
            task.stopped = True
    if name == "killTasksUsingResources":
        for task in _tasks.values():
            task.stopped = True
    return None


def _played(call, args):
    times = args[1] if "Bezier" in call else args[2]
    floats = all(isinstance(x, float) for t in times for x in t)
    log(call, *(list(args) + [floats]))
    return _Task(times)


class _Post(object):
    def __init__(self, module):
        self._module = module

    def __getattr__(self, name):
        def call(*args):
            task = _played(self._module + ".post." + name, args)
            _tasks[task.id] = task
            return task.id
        return call


class ALProxy(object):
    """naoqi.ALProxy(module[, ip, port]): every method logged; .post.METHOD returns a task id."""

    def __init__(self, module, ip=None, port=None):
        log("ALProxy", module, *([] if ip is None else [ip, port]))  # a Choregraphe box gives none
        self._module = module
        self.post = _Post(module)

    def __getattr__(self, name):
        def call(*args):
            log(self._module + "." + name, *args)
            return _reply(self._module, name, args)
        return call


class _Future(object):
    def __init__(self, task):
        self._task = task

    def isFinished(self):
        log("future.isFinished", self._task.id)
        try:
            return not self._task.running()
        except RuntimeError as e:
            self._error = str(e)
            return True

    def hasError(self):
        log("future.hasError", self._task.id)
        return hasattr(self, "_error")

    def error(self):
        return getattr(self, "_error", "")

    def wait(self, timeout_ms=0):
        log("future.wait", self._task.id, timeout_ms)
        _block(self._task, timeout_ms)

    def value(self, timeout_ms=0):
        log("future.value", self._task.id)
        _block(self._task, timeout_ms)

    def cancel(self):
        log("future.cancel", self._task.id)
        self._task.stopped = True


class _Service(object):
    def __init__(self, module):
        self._module = module

    def __getattr__(self, name):
        def call(*args, **kwargs):
            if kwargs.get("_async"):
                task = _played(self._module + ".async." + name, args)
                _tasks[task.id] = task
                return _Future(task)
            assert not kwargs, kwargs
            log(self._module + "." + name, *args)
            return _reply(self._module, name, args)
        return call


class Session(object):
    """qi.Session(): connect(url), service(name); a call with _async=True returns a future."""

    def connect(self, url):
        log("connect", url)

    def service(self, name):
        return _Service(name)

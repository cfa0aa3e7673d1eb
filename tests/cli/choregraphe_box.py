"""keyframes.py pasted into a Choregraphe Python box, as its docstring says:

    choregraphe_box.py KEYFRAMES_PY BOX_PY play|stop

writes BOX_PY, the box's script (the whole of keyframes.py, then `class MyClass(GeneratedClass):`
with the lines its docstring gives), and runs it the way the box framework does, with
nao_standin.py's ALProxy as the box's ALProxy and __name__ "__main__" (so that keyframes.py's
own main must stay out of the way): onLoad, then onInput_onStart on a thread of its own. With
`stop`, onInput_onStop comes 0.3 s after the motion was posted, and the time from it to the
stand-in's killTasksUsingResources call is printed; it must be under 0.1 s. Either way the
box must call onStopped. Exit 1 on a failure.
"""
import json
import os
import sys
import threading
import time

import nao_standin


def box_script(text):
    doc = text.split('"""')[1]
    lines = doc.split("above `class MyClass(GeneratedClass):`, and give the class\n")[1]
    return text + "\n\nclass MyClass(GeneratedClass):\n" + lines + "\n"


class GeneratedClass(object):
    """What Choregraphe gives a box's class (the outputs it calls)."""

    def __init__(self):
        self.stopped_calls = 0

    def onStopped(self):
        self.stopped_calls += 1


def main(argv):
    source, target, mode = argv
    script = box_script(open(source).read())
    with open(target, "w") as f:
        f.write(script)
    ns = {"__name__": "__main__", "GeneratedClass": GeneratedClass, "ALProxy": nao_standin.ALProxy}
    exec(compile(script, target, "exec"), ns)
    if read(os.environ["FAKE_LOG"]):
        print("the script made calls when it was loaded")
        return 1
    box = ns["MyClass"]()
    box.onLoad()
    thread = threading.Thread(target=box.onInput_onStart)
    thread.start()
    failures = []
    if mode == "stop":
        deadline = time.time() + 10
        while not any("angleInterpolationBezier" in c["call"] for c in read(os.environ["FAKE_LOG"])):
            if time.time() > deadline:
                failures.append("no motion was posted")
                break
            time.sleep(0.005)
        time.sleep(0.3)
        sent = time.time()
        box.onInput_onStop()
        thread.join(10)
        kills = [c["t"] for c in read(os.environ["FAKE_LOG"])
                 if c["call"] == "ALMotion.killTasksUsingResources" and c["t"] >= sent]
        if not kills:
            failures.append("no killTasksUsingResources after onInput_onStop")
        else:
            print("onInput_onStop to killTasksUsingResources: %.1f ms" % (1000 * (kills[0] - sent)))
            if kills[0] - sent >= 0.1:
                failures.append("the stop took 0.1 s or more")
    else:
        thread.join(30)
    if thread.is_alive():
        failures.append("onInput_onStart did not return")
    if box.stopped_calls != 1:
        failures.append("onStopped was called %d times" % box.stopped_calls)
    for f in failures:
        print(f)
    return 1 if failures else 0


def read(log):
    if not os.path.exists(log):
        return []
    with open(log) as f:
        return [json.loads(line) for line in f if line.endswith("\n")]


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

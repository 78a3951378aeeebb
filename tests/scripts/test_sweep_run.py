#!/usr/bin/python3
"""tools/sweep's run(): a grit that cannot be started for a moment (as while a rebuild relinks it) is
tried again instead of ending the sweep, and one that never becomes startable is an error in the end."""
import os
import sys
import tempfile
import threading

tools = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
sys.path.insert(0, tools)
import study_tools  # noqa: E402

sweep = study_tools.tool_module("sweep")

failed = 0


def check(ok, what):
    global failed
    print(("ok   " if ok else "FAIL ") + what)
    failed += not ok


with tempfile.TemporaryDirectory() as d:
    exe = os.path.join(d, "fake_grit")
    with open(exe, "w") as f:
        f.write("#!/bin/sh\necho started\nexit 7\n")
    os.chmod(exe, 0o644)  # not executable yet: starting it fails with EACCES
    log = os.path.join(d, "log.txt")
    # It becomes executable after about 0.5 s, while run() waits between its tries.
    timer = threading.Timer(0.5, lambda: os.chmod(exe, 0o755))
    timer.start()
    rc = sweep.run([exe], log, tries=10, wait_s=0.2)
    timer.join()
    text = open(log).read()
    check(rc == 7, "the command's own exit status comes back once it starts (got %r)" % rc)
    check("trying again" in text and "started" in text, "the log says it was tried again, then the output")
    os.chmod(exe, 0o644)
    try:
        sweep.run([exe], log, tries=3, wait_s=0.05)
        check(False, "a command that never starts raises after its tries")
    except OSError:
        check(True, "a command that never starts raises after its tries")
sys.exit(1 if failed else 0)

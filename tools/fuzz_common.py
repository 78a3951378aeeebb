"""What tools/fuzz_scenes and tools/fuzz_h5 share: starting grit under a time limit from their own
copy of it, and judging what it answered.

own_grit(grit, scratch): a copy of the grit binary in the scratch folder, so that a rebuild while a
    fuzzer runs cannot pull the binary from under it.
call(cmd, cwd=None): (exit status, stderr), or ("timeout", "") past TIME_LIMIT_S.
judge(rc, err, allowed, named, running_ok=False): None when the outcome passes, else why it fails.
"""
import os
import shutil
import subprocess

TIME_LIMIT_S = 30


def own_grit(grit, scratch):
    return shutil.copy2(os.path.abspath(grit), os.path.join(scratch, "grit"))


def call(cmd, cwd=None, time_limit_s=TIME_LIMIT_S):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=time_limit_s, cwd=cwd)
        return r.returncode, r.stderr
    except subprocess.TimeoutExpired:
        return "timeout", ""


def judge(rc, err, allowed, named, running_ok=False, time_limit_s=TIME_LIMIT_S):
    """Passes an exit status in `allowed`; an input error (exit 3) or a failed run (exit 4, a state
    blown up by the mutated values) must also name one of `named` (a file, or the --set it came
    from). A run still going at the limit passes only with running_ok."""
    if rc == "timeout":
        return None if running_ok else "no answer in %d s" % time_limit_s
    if rc < 0:
        return "killed by signal %d" % -rc
    if rc not in allowed:
        return "exit %d" % rc
    if rc in (3, 4) and not any(n in err for n in named):
        return ("input error" if rc == 3 else "failed run") + " naming none of: " + ", ".join(named)
    return None
